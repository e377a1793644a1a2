#!/usr/bin/env node
// npm run render -- --scene FILE.json --out FILE.png [--mode flat|gouraud|phong] [--width W] [--height H] [--pitfall NAME]...
// Renders a scene file with the same renderer the browser uses, through headless-gl.
// Without a display it re-runs itself under `xvfb-run -a`.
import { register } from 'node:module';
import { spawnSync } from 'node:child_process';
import { writeFile } from 'node:fs/promises';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { PITFALL_NAMES } from '../src/shading/program-features.js';

const USAGE = 'usage: npm run render -- --scene FILE.json --out FILE.png [--mode flat|gouraud|phong] [--width W] [--height H] [--pitfall NAME]...\n' +
  '       npm run render -- --scene FILE.json --print-glsl [--mode flat|gouraud|phong] [--pitfall NAME]...\n' +
  `       --pitfall (repeatable) turns on one of the lecture's mistakes on top of the scene's own: ${PITFALL_NAMES.join(', ')}`;

function fail(message, code = 2) {
  process.stderr.write(`render: ${message}\n`);
  process.exit(code);
}

let args;
try {
  args = parseArgs({
    options: {
      scene: { type: 'string' }, out: { type: 'string' }, mode: { type: 'string' },
      width: { type: 'string', default: '512' }, height: { type: 'string', default: '512' },
      'print-glsl': { type: 'boolean' },
      pitfall: { type: 'string', multiple: true, default: [] },
      help: { type: 'boolean', short: 'h' },
    },
  }).values;
} catch (err) {
  fail(`${err.message}\n${USAGE}`);
}
if (args.help) { process.stdout.write(`${USAGE}\n`); process.exit(0); }
if (!args.scene) fail(`--scene is required\n${USAGE}`);
if (!args.out && !args['print-glsl']) fail(`--out is required\n${USAGE}`);
const size = (name) => {
  const v = Number(args[name]);
  if (!Number.isInteger(v) || v < 1 || v > 8192) fail(`--${name} must be an integer from 1 to 8192, got "${args[name]}"`);
  return v;
};
const width = size('width');
const height = size('height');
if (args.mode !== undefined && !['flat', 'gouraud', 'phong'].includes(args.mode)) fail(`--mode must be flat, gouraud or phong, got "${args.mode}"`);
for (const name of args.pitfall) if (!PITFALL_NAMES.includes(name)) fail(`--pitfall must be one of ${PITFALL_NAMES.join(', ')}, got "${name}"`);
// The scene file's pitfalls, and those named on the command line on top.
const withPitfalls = (scene) => ({ ...scene.pitfalls, ...Object.fromEntries(args.pitfall.map((name) => [name, true])) });

if (args['print-glsl']) {
  // The generated program needs no GPU: print both stages and stop.
  register('./raw-hooks.mjs', import.meta.url);
  const { readSceneFile } = await import('../src/headless/render-figure.js');
  const { programSource } = await import('../src/gpu/shaders.js');
  const { sceneDefines } = await import('../src/shading/program-features.js');
  const { litScene } = await import('../src/scene/scene.js');
  try {
    // As drawn: without the lights the scene's view switches off.
    const scene = litScene(await readSceneFile(args.scene));
    const mode = args.mode ?? scene.shading;
    const src = programSource(mode, sceneDefines(scene, mode, false, withPitfalls(scene)));
    process.stdout.write(`// ======== ${mode}: vertex shader (${src.vertexFile})\n${src.vertex}\n// ======== ${mode}: fragment shader (${src.fragmentFile})\n${src.fragment}`);
    process.exit(0);
  } catch (err) {
    fail(err.message, 1);
  }
}

if (!process.env.DISPLAY && !process.env.SHADING_LAB_UNDER_XVFB) {
  const r = spawnSync('xvfb-run', ['-a', process.execPath, ...process.execArgv, ...process.argv.slice(1)], {
    stdio: 'inherit', env: { ...process.env, SHADING_LAB_UNDER_XVFB: '1' },
  });
  if (r.error) fail(`no display, and xvfb-run could not be started (${r.error.code}): apt-get install -y xvfb`, 1);
  process.exit(r.status ?? 1);
}

register('./raw-hooks.mjs', import.meta.url);
const { readSceneFile, renderScene, loadSceneMesh } = await import('../src/headless/render-figure.js');
const { encodePNG } = await import('../src/headless/headless-gl.js');

// The mesh's warnings (the OBJ reader's, an inside-out mesh turned, file normals that could not
// be used) on stderr: the picture is made anyway, and the exit status stays 0.
function printWarnings(scene, mesh) {
  const source = scene.mesh.obj ?? `mesh "${scene.mesh.shape}"`;
  const warnings = mesh.warnings ?? [];
  for (const w of warnings) process.stderr.write(`render: warning: ${source}: ${w.line != null ? `line ${w.line}: ` : ''}${w.reason}\n`);
  const more = (mesh.warningCount ?? warnings.length) - warnings.length;
  if (more > 0) process.stderr.write(`render: warning: ${source}: ${more} more warning${more === 1 ? '' : 's'} not shown\n`);
}

try {
  const scene = await readSceneFile(args.scene);
  const baseDir = path.dirname(path.resolve(args.scene));
  const mesh = await loadSceneMesh(scene, baseDir);
  printWarnings(scene, mesh);
  const pitfalls = withPitfalls(scene);
  const image = await renderScene(scene, { width, height, mode: args.mode ?? scene.shading, baseDir, mesh, pitfalls });
  await writeFile(args.out, encodePNG(image));
  const on = Object.keys(pitfalls).filter((k) => pitfalls[k]);
  process.stdout.write(`${args.out}: ${width}x${height}, ${args.mode ?? scene.shading}${on.length ? `, pitfalls: ${on.join(', ')}` : ''}\n`);
} catch (err) {
  fail(err.message, 1);
}
