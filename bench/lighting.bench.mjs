// npm run bench -- lighting
// 1. What generating a program per scene buys: frame time of the specialized program against
//    the one generic program (every light type, branching on uniforms), same scene, same run,
//    interleaved frame by frame, headless-gl. For 1, 4 and 8 lights; on a 1M-triangle sphere
//    in Gouraud (lighting per vertex: vertex-bound) and on a full-screen quad at 1024^2 in
//    Phong (lighting per pixel: fragment-bound).
// 2. The lab's Phong frame against three.js MeshPhongMaterial in headless Chromium: same mesh,
//    same light, same canvas. Each frame is closed by a one-pixel readPixels (gl.finish does
//    not block in Chromium), and the two renderers alternate frame by frame.
import { createServer } from 'vite';
import path from 'node:path';
import { createHeadlessContext, resizeHeadless, destroyHeadless } from '../src/headless/headless-gl.js';
import { createRenderer } from '../src/gpu/renderer.js';
import { sphere } from '../src/mesh/sphere.js';
import { readScene } from '../src/scene/scene.js';
import { ROOT, compareMs, versionOf, writeResult, table } from './lib.mjs';
import { launchBrowser } from '../tests/helpers/browser.js';

const quick = process.argv.includes('--quick');
const FRAMES = quick ? 3 : 9;

function lightsOf(n) {
  const kinds = [
    { type: 'point', position: [2, 2, 3], Id: [0.5, 0.5, 0.5], Is: [0.5, 0.5, 0.5], attenuation: [1, 0, 0.05] },
    { type: 'directional', direction: [-1, -1, -1], Id: [0.2, 0.2, 0.2], Is: [0.2, 0.2, 0.2] },
    { type: 'spot', position: [-2, 1, 3], direction: [1, -0.3, -1], exponent: 8, cutoff: 30, Id: [0.4, 0.4, 0.4], Is: [0.4, 0.4, 0.4], attenuation: [1, 0.1, 0] },
    { type: 'point', position: [-2, -2, 2], Id: [0.3, 0.1, 0.1], Is: [0.2, 0.2, 0.2], attenuation: [1, 0, 0.1] },
  ];
  return Array.from({ length: n }, (_, k) => kinds[k % kinds.length]);
}

function part1() {
  const rows = [];
  const big = sphere({ segments: 1000, rings: 501 }); // 1,000,000 triangles
  const quad = { positions: new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]), cells: new Uint32Array([0, 1, 2, 0, 2, 3]) };
  const workloads = [
    { name: `1M-triangle sphere, Gouraud, 256x256 (vertex-bound)`, mesh: big, mode: 'gouraud', size: 256, scene: {} },
    { name: 'full-screen quad, Phong, 1024x1024 (fragment-bound)', mesh: quad, mode: 'phong', size: 1024, scene: { camera: { eye: [0, 0, 1], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'orthographic', left: -1, right: 1, bottom: -1, top: 1, near: 0.1, far: 10 } } } },
  ];
  const gl = createHeadlessContext(256, 256);
  const px = new Uint8Array(4);
  for (const w of workloads) {
    resizeHeadless(gl, w.size, w.size);
    const renderer = createRenderer(gl);
    const gpu = renderer.upload(w.mesh);
    for (const n of [1, 4, 8]) {
      const scene = readScene({ ...w.scene, mesh: { shape: 'cube' }, lights: lightsOf(n), material: { ka: [0.2, 0.2, 0.2], kd: [0.6, 0.6, 0.6], ks: [0.5, 0.5, 0.5], alpha: 20 } });
      const frame = (generic) => () => {
        renderer.draw(gpu, scene, { width: w.size, height: w.size, mode: w.mode, generic });
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      };
      const t = compareMs({ specialized: frame(false), generic: frame(true) }, { runs: FRAMES, warmup: 2 });
      rows.push({ workload: w.name, lights: n, 'specialized ms': t.specialized.toFixed(1), 'generic ms': t.generic.toFixed(1), 'specialized / generic': (t.specialized / t.generic).toFixed(2) });
      process.stdout.write(`  ${w.name}, ${n} light(s): specialized ${t.specialized.toFixed(1)} ms, generic ${t.generic.toFixed(1)} ms\n`);
    }
    renderer.release(gpu);
    renderer.dispose();
  }
  destroyHeadless(gl);
  return rows;
}

async function part2() {
  const server = await createServer({ root: ROOT, configFile: path.join(ROOT, 'vite.config.js'), logLevel: 'error', server: { port: 0, strictPort: false, host: '127.0.0.1', hmr: false } });
  await server.listen();
  const { browser, close } = await launchBrowser();
  const out = [];
  try {
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    // Two meshes: one where shading dominates the frame, one where rasterizing triangles does
    // (a cost both renderers pay alike); and the lab's own Gouraud frame as the floor.
    const configs = [
      { width: 1024, height: 768, segments: 64, rings: 32 },
      { width: 1024, height: 768, segments: 256, rings: 128 },
      { width: 1024, height: 768, segments: 256, rings: 128, shading: 'gouraud' },
    ];
    for (const config of configs) {
      await page.goto(new URL('bench/three.html', server.resolvedUrls.local[0]).href, { waitUntil: 'load' });
      await page.waitForFunction(() => typeof window.benchSetup === 'function');
      const info = await page.evaluate((c) => window.benchSetup(c), config);
      const t = await page.evaluate((frames) => window.benchRun(frames), quick ? 5 : 21);
      if (errors.length) throw new Error(errors.join('\n'));
      out.push({ config, info, t, ratio: t.lab / t.three });
    }
  } finally {
    await close();
    await server.close();
  }
  return out;
}

const rows = part1();
process.stdout.write(`\nSpecialized against generic program (headless-gl ${versionOf('gl')}, medians of ${FRAMES} interleaved frames):\n${table(rows, Object.keys(rows[0]))}\n`);
const three = await part2();
const threeRows = three.map(({ config, info, t, ratio }) => ({
  mesh: `sphere ${config.segments}x${config.rings} (${info.triangles} triangles)`,
  lab: `${config.shading === 'gouraud' ? 'Gouraud (floor: no per-pixel lighting)' : 'Phong shading, Blinn-Phong'}`,
  'lab ms': t.lab.toFixed(2),
  'three ms': t.three.toFixed(2),
  'lab / three': ratio.toFixed(2),
}));
process.stdout.write(`\nOne frame in headless Chromium (SwiftShader), 1024x768, one point light, medians of ${quick ? 5 : 21} alternating frames;\n` +
  `three.js ${versionOf('three')} MeshPhongMaterial (WebGL 2) against the lab (WebGL 1). Goal: lab / three at most 0.80 for Phong.\n${table(threeRows, Object.keys(threeRows[0]))}\n`);
const file = writeResult('lighting', { specializedVsGeneric: rows, three: { runs: three, threeVersion: versionOf('three') } });
process.stdout.write(`results: ${path.relative(ROOT, file)}\n`);
