#!/usr/bin/env node
// node scripts/textbook-compare.mjs --demos DIR [--out DIR] [--only NAME[,NAME...]] [--scenes DIR]
//
// How close the textbook presets (scenes/textbook/*.json) come to the companion demos they
// reproduce: Angel & Shreiner's WebGL examples, Chap6 shadedSphere1-4 and shadedCube.
// DIR is a checkout of github.com/esangel/WebGL (it must hold Chap6/ and Common/); nothing of
// it is copied into this repository, it is only served to the browser.
//
// For each demo:
//  1. its page is served on 127.0.0.1 and opened in Debian's Chromium (puppeteer-core, the
//     flags of tests/helpers/browser.js). A script run before the page's own forces
//     antialias: false (and preserveDrawingBuffer, so the pixels can be read after the frame)
//     on every WebGL context, and holds requestAnimationFrame: the demo draws its first frame
//     from init() and asks for the next, which never comes. The sphere demos redraw the same
//     picture every frame until a button is pressed; shadedCube turns 2 degrees a frame, so
//     its first frame (2 degrees about x) is the one the preset reproduces.
//  2. the canvas is read with gl.readPixels (512 x 512, the demos' canvas);
//  3. the matching preset is rendered with `npm run render` (headless-gl) at the same size;
//  4. the two are compared on the interior pixels: inside the mesh (the JS reference's
//     coverage of the preset's scene) and not on its silhouette (silhouetteMask: no pixel
//     within one of a pixel the mesh does not cover). Reported: the interior count, the share
//     within 1/255 and 2/255 (largest channel difference), the mean and the max.
//  5. the JS reference (src/reference, float32) of the preset is compared with the demo the
//     same way, with vertices snapped to 1/16 of a pixel as Chromium's SwiftShader snaps them
//     (headless-gl snaps to 1/256, the reference's default): where two faces of different
//     colours meet, a pixel centre within a snapping step of their edge goes to either face,
//     and the faceted demos (shadedSphere3, 4) differ from headless-gl there and only there.
// Two demos have quirks the presets explain rather than copy (docs/lecture.md). They are also
// served a second time with the one expression fixed in the served text (FIXES below), to show
// that the quirk is the whole difference.
//
// Exit status 1 when the issue's goal is not met: shadedSphere1-3 within 2/255 on at least
// 99.5% of the interior pixels.
import { spawnSync } from 'node:child_process';
import { createServer } from 'node:http';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { PNG } from 'pngjs';
import { readScene } from '../src/scene/scene.js';
import { loadMesh } from '../src/mesh/load.js';
import { withNormals } from '../src/mesh/prepare.js';
import { referenceImage } from '../src/reference/reference.js';
import { pixelDelta, silhouetteMask, heatMap } from '../src/reference/errors.js';
import { flipRows } from '../src/gpu/pixels.js';
import { launchBrowser } from '../tests/helpers/browser.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const SIZE = 512; // the demos' canvas
const DEMO_SUBPIXEL_BITS = 4; // Chromium's SwiftShader: vertices on a 1/16-pixel grid (measured: see docs/lecture.md)
const GOAL = { demos: ['shadedSphere1', 'shadedSphere2', 'shadedSphere3'], within: 2, share: 0.995 };
const DEMOS = ['shadedSphere1', 'shadedSphere2', 'shadedSphere3', 'shadedSphere4', 'shadedCube'];

// The one expression each quirky demo gets wrong, and what it means: replaced in the served
// page only (the checkout is not touched). Each must occur exactly once, or the companion code
// has changed and the explanation in docs/lecture.md needs another look.
const FIXES = {
  shadedSphere4: { from: 'if(lightPosition.z == 0.0)', to: 'if(lightPosition.w == 0.0)', why: 'test w (a direction), not z, as shadedSphere1-3 do' },
  shadedCube: { from: 'vec3 pos = -(modelViewMatrix * vPosition).xyz;', to: 'vec3 pos = (modelViewMatrix * vPosition).xyz;', why: 'the eye-space position is MV v, not -MV v' },
};

const USAGE = 'usage: node scripts/textbook-compare.mjs --demos DIR [--out DIR] [--only NAME[,NAME...]] [--scenes DIR]\n' +
  '       --demos: a checkout of github.com/esangel/WebGL (with Chap6/ and Common/)\n' +
  '       --out: where to write each demo\'s frame, the preset\'s render and their difference (PNG)\n' +
  '       --scenes: the presets NAME.json (default scenes/textbook; another folder to measure edited copies)';

function fail(message) {
  process.stderr.write(`textbook-compare: ${message}\n`);
  process.exit(2);
}

// Serve DIR read-only on 127.0.0.1. /asis/<path> is the file as it is; /fixed/<path> is the
// same file with its demo's FIXES entry applied (a page with no entry is served as it is).
function serve(dir) {
  const types = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8' };
  const server = createServer(async (req, res) => {
    let pathname;
    try {
      pathname = decodeURIComponent(new URL(req.url, 'http://127.0.0.1').pathname);
    } catch {
      res.writeHead(400).end();
      return;
    }
    const m = /^\/(asis|fixed)\/(.+)$/.exec(pathname);
    const file = m ? path.resolve(dir, m[2]) : null;
    if (!file || !file.startsWith(dir + path.sep) || !types[path.extname(file)]) {
      res.writeHead(404).end();
      return;
    }
    let text;
    try {
      text = await readFile(file, 'utf8');
    } catch {
      res.writeHead(404).end();
      return;
    }
    const fix = m[1] === 'fixed' && path.extname(file) === '.html' ? FIXES[path.basename(file, '.html')] : null;
    if (fix) text = text.replace(fix.from, fix.to);
    res.writeHead(200, { 'content-type': types[path.extname(file)], 'cache-control': 'no-store' }).end(text);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

// Run in the page before its own scripts: every WebGL context without antialiasing and with a
// kept drawing buffer; requestAnimationFrame counts the frames asked for and runs none.
function beforePage() {
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, attribs) {
    if (/webgl/.test(String(type))) {
      const gl = getContext.call(this, type, { ...(attribs || {}), antialias: false, preserveDrawingBuffer: true });
      if (gl) window.__textbookGL = gl;
      return gl;
    }
    return getContext.call(this, type, attribs);
  };
  window.__textbookFrames = 0;
  window.requestAnimationFrame = () => { window.__textbookFrames++; return 0; };
  window.alert = (msg) => { window.__textbookAlert = String(msg); };
}

// The demo's first frame as an image { width, height, data } with row 0 at the top.
async function captureDemo(browser, url) {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (err) => errors.push(err.message));
  try {
    await page.evaluateOnNewDocument(beforePage);
    await page.goto(url, { waitUntil: 'load' });
    // render() ends by asking for the next frame: once it has, the first frame is drawn.
    await page.waitForFunction(() => window.__textbookFrames > 0 || window.__textbookAlert, { timeout: 30000 });
    const got = await page.evaluate(() => {
      if (window.__textbookAlert) return { alert: window.__textbookAlert };
      const gl = window.__textbookGL;
      const attrs = gl.getContextAttributes();
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
      const px = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
      let s = '';
      for (let k = 0; k < px.length; k += 0x8000) s += String.fromCharCode.apply(null, px.subarray(k, k + 0x8000));
      return { w, h, antialias: attrs.antialias, renderer: gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER), frames: window.__textbookFrames, data: btoa(s) };
    });
    if (got.alert) throw new Error(`the demo says: ${got.alert}`);
    if (errors.length) throw new Error(`the demo threw: ${errors.join('; ')}`);
    if (got.antialias) throw new Error('the demo\'s context has antialiasing on: the getContext wrapper did not take');
    const raw = Buffer.from(got.data, 'base64');
    return { width: got.w, height: got.h, data: flipRows(raw, got.w, got.h), renderer: got.renderer };
  } finally {
    await page.close();
  }
}

// The preset through `npm run render`, as an instructor would make it.
function renderPreset(file, outFile) {
  const r = spawnSync('npm', ['run', '-s', 'render', '--', '--scene', file, '--out', outFile, '--width', String(SIZE), '--height', String(SIZE)], { cwd: root, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`npm run render of ${path.relative(root, file)} failed (${r.status}): ${r.stderr || r.stdout}`);
  const png = PNG.sync.read(readFileSync(outFile));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data.buffer, png.data.byteOffset, png.data.length) };
}

/**
 * The interior mask of a preset (covered by its mesh and not on the silhouette), and its JS
 * reference image drawn with the demo's vertex snapping.
 */
async function interiorOf(scene, baseDir, width, height) {
  const readText = (p) => readFile(path.resolve(baseDir, p), 'utf8'); // an OBJ path is relative to the scene file
  const mesh = withNormals(await loadMesh(scene.mesh, { readText }), scene.normals);
  const ref = referenceImage(scene, mesh, { width, height, mode: scene.shading, precision: 'float32' });
  const edge = silhouetteMask(ref.coverage, width, height);
  const interior = new Uint8Array(width * height);
  for (let k = 0; k < interior.length; k++) interior[k] = ref.coverage[k] && !edge[k] ? 1 : 0;
  const reference = referenceImage(scene, mesh, { width, height, mode: scene.shading, precision: 'float32', subpixelBits: DEMO_SUBPIXEL_BITS });
  return { interior, reference };
}

/** Agreement of two images on the masked pixels: { interior, within1, within2, mean, max } (in 1/255). */
function agreement(a, b, mask) {
  const delta = pixelDelta(a, b);
  let n = 0, w1 = 0, w2 = 0, sum = 0, max = 0;
  for (let k = 0; k < delta.length; k++) {
    if (!mask[k]) continue;
    n++;
    const d = delta[k];
    if (d <= 1) w1++;
    if (d <= 2) w2++;
    sum += d;
    if (d > max) max = d;
  }
  return { interior: n, within1: n ? w1 / n : 0, within2: n ? w2 / n : 0, mean: n ? sum / n : 0, max };
}

function writePNG(file, image) {
  const png = new PNG({ width: image.width, height: image.height });
  png.data.set(image.data);
  writeFileSync(file, PNG.sync.write(png));
}

async function main() {
  let args;
  try {
    args = parseArgs({ options: { demos: { type: 'string' }, out: { type: 'string' }, only: { type: 'string' }, scenes: { type: 'string' }, help: { type: 'boolean', short: 'h' } } }).values;
  } catch (err) {
    fail(`${err.message}\n${USAGE}`);
  }
  if (args.help) { process.stdout.write(`${USAGE}\n`); return 0; }
  if (!args.demos) fail(`--demos is required\n${USAGE}`);
  const dir = path.resolve(args.demos);
  for (const f of ['Chap6/shadedSphere1.html', 'Common/MV.js']) if (!existsSync(path.join(dir, f))) fail(`${dir} has no ${f}: is it a checkout of esangel/WebGL?`);
  const scenesDir = path.resolve(args.scenes ?? path.join(root, 'scenes', 'textbook'));
  const names = args.only ? args.only.split(',') : DEMOS;
  for (const n of names) if (!DEMOS.includes(n)) fail(`--only: no demo "${n}"; one of ${DEMOS.join(', ')}`);
  for (const n of names) {
    const fix = FIXES[n];
    if (!fix) continue;
    const count = readFileSync(path.join(dir, 'Chap6', `${n}.html`), 'utf8').split(fix.from).length - 1;
    if (count !== 1) fail(`Chap6/${n}.html has ${count} copies of "${fix.from}" (expected 1): the companion code changed`);
  }
  if (args.out) mkdirSync(args.out, { recursive: true });

  const tmp = mkdtempSync(path.join(tmpdir(), 'textbook-compare-'));
  const server = await serve(dir);
  const base = `http://127.0.0.1:${server.address().port}`;
  const { browser, close } = await launchBrowser();
  const rows = [];
  try {
    for (const name of names) {
      const file = path.join(scenesDir, `${name}.json`);
      const scene = readScene(readFileSync(file, 'utf8'), { source: file });
      const lab = renderPreset(file, path.join(tmp, `${name}.png`));
      const { interior, reference } = await interiorOf(scene, path.dirname(file), SIZE, SIZE);
      for (const variant of FIXES[name] ? ['asis', 'fixed'] : ['asis']) {
        const demo = await captureDemo(browser, `${base}/${variant}/Chap6/${name}.html`);
        if (demo.width !== SIZE || demo.height !== SIZE) throw new Error(`${name}: the demo's canvas is ${demo.width}x${demo.height}, not ${SIZE}x${SIZE}`);
        const tag = variant === 'fixed' ? `${name} (fixed: ${FIXES[name].why})` : name;
        rows.push({ demo: tag, name, variant, renderer: demo.renderer, lab: agreement(lab, demo, interior), reference: agreement(reference, demo, interior) });
        if (args.out) {
          const stem = variant === 'fixed' ? `${name}-fixed` : name;
          writePNG(path.join(args.out, `demo-${stem}.png`), demo);
          writePNG(path.join(args.out, `lab-${name}.png`), lab);
          writePNG(path.join(args.out, `diff-${stem}.png`), heatMap(lab, demo));
        }
      }
    }
  } finally {
    await close();
    server.close();
    rmSync(tmp, { recursive: true, force: true });
  }

  const pct = (x) => `${(100 * x).toFixed(2)}%`;
  const commit = spawnSync('git', ['-C', dir, 'rev-parse', 'HEAD'], { encoding: 'utf8' });
  process.stdout.write(`companion code: ${dir}${commit.status === 0 ? ` at ${commit.stdout.trim()}` : ''}\n`);
  process.stdout.write(`browser: ${rows[0]?.renderer ?? '?'}; ${SIZE}x${SIZE}, antialias off\n\n`);
  process.stdout.write('| demo | interior px | npm run render: within 1/255 | within 2/255 | mean | max | JS reference (1/16-px snapping): within 2/255 | max |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n');
  for (const r of rows) {
    process.stdout.write(`| ${r.demo} | ${r.lab.interior} | ${pct(r.lab.within1)} | ${pct(r.lab.within2)} | ${r.lab.mean.toFixed(3)} | ${r.lab.max} | ${pct(r.reference.within2)} | ${r.reference.max} |\n`);
  }
  const missed = rows.filter((r) => r.variant === 'asis' && GOAL.demos.includes(r.name) && r.lab.within2 < GOAL.share);
  process.stdout.write(`\ngoal (${GOAL.demos.join(', ')} within ${GOAL.within}/255 on >= ${pct(GOAL.share)} of interior pixels): ${missed.length ? `NOT met by ${missed.map((r) => r.name).join(', ')}` : 'met'}\n`);
  return missed.length ? 1 : 0;
}

process.exitCode = await main();
