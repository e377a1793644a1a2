// npm run bench -- accuracy [--quick]
// The speed/accuracy trade: for every shading mode (flat, Gouraud, Phong, Blinn-Phong), mesh
// tessellation (the sphere from 8 to 256 segments; the teapot), shininess (8, 32, 128, 512) and
// resolution (256^2, 1024^2), the frame time on the GPU (headless-gl) and how far the frame is
// from the exact image (src/reference: the ray-cast sphere; for the teapot, the mesh lit per
// pixel in float64). Then the analytic Gouraud bound, measured against predicted, and what the
// precision of the evaluation costs (the reference in float32, mediump and fp16 against float64).
//
// Timing: the 16 (mode, shininess) candidates of one mesh and resolution alternate frame by
// frame (lib.mjs compareMs), each frame closed by a one-pixel readPixels, median of FRAMES; the
// machine is shared and noisy, and alternating spreads its noise over all of them alike.
// Errors: full frames read back once per candidate, measured by src/reference/errors.js; the
// specular peak ratio on the same scene lit by its specular term alone (ka = kd = 0).
// Output: results/accuracy/ (accuracy.json, accuracy.md, accuracy.svg and accuracy-p99.svg, heat-*.png).
import { mkdirSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createHeadlessContext, resizeHeadless, destroyHeadless, readImage, encodePNG } from '../src/headless/headless-gl.js';
import { createRenderer } from '../src/gpu/renderer.js';
import { sphere } from '../src/mesh/sphere.js';
import { loadMesh } from '../src/mesh/load.js';
import { readScene, DEFAULT_SCENE } from '../src/scene/scene.js';
import { referenceImage } from '../src/reference/reference.js';
import { errorMeasures, heatMap } from '../src/reference/errors.js';
import { gouraudBoundScene, gouraudPeakBound } from '../src/reference/gouraud-bound.js';
import { ROOT, RESULTS, compareMs, versionOf, table } from './lib.mjs';

const quick = process.argv.includes('--quick');
const FRAMES = quick ? 7 : 31;
const SIZES = quick ? [256] : [256, 1024];
const SEGMENTS = quick ? [8, 32, 128] : [8, 16, 32, 64, 128, 256];
const ALPHAS = quick ? [32, 128] : [8, 32, 128, 512];
const MODES = ['flat', 'gouraud', 'phong', 'blinn-phong'];
const BOUND_SIZE = 257; // odd: the bound scene's vertex 0 falls on the centre pixel
const OUT = path.join(RESULTS, 'accuracy');

// ---------------------------------------------------------------------------------- progress
const started = performance.now();
let done = 0, total = 1, lastLine = -1;
function progress(label) {
  done++;
  const f = Math.min(done / total, 1);
  const elapsed = (performance.now() - started) / 1000;
  const eta = f > 0 ? (elapsed / f) * (1 - f) : 0;
  const text = `${(100 * f).toFixed(0).padStart(3)}% ${done}/${total}  ${elapsed.toFixed(0)} s, ~${eta.toFixed(0)} s left  ${label}`;
  if (process.stderr.isTTY) {
    const width = 30, fill = Math.round(width * f);
    process.stderr.write(`\r[${'#'.repeat(fill)}${' '.repeat(width - fill)}] ${text}`.slice(0, (process.stderr.columns || 120) - 1).padEnd((process.stderr.columns || 120) - 1));
    if (done >= total) process.stderr.write('\n');
  } else if (Math.floor(f * 10) !== lastLine) {
    lastLine = Math.floor(f * 10);
    process.stderr.write(`${text}\n`);
  }
}

// ---------------------------------------------------------------------------------- scenes
// The sphere: unit, at the origin, 3 away, one point light up and to the right, so the
// highlight falls wherever it falls on the mesh (the bound below places it on purpose).
const sphereBase = {
  camera: { eye: [0, 0, 3], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'perspective', fovy: 45, near: 0.1, far: 100 } },
  lights: [{ type: 'point', position: [2, 2, 3], Ia: [0.1, 0.1, 0.1], Id: [0.7, 0.7, 0.7], Is: [0.8, 0.8, 0.8], attenuation: [1, 0, 0] }],
  material: { ka: [0.3, 0.3, 0.3], kd: [0.6, 0.55, 0.5], ks: [0.6, 0.6, 0.6] },
  background: [0, 0, 0],
};
// The teapot: the lecture's scene (docs/lecture.md), its light close in front of the body.
const teapotBase = { ...structuredClone(DEFAULT_SCENE) };

function sceneFor(family, mesh, alpha, specular, { specularOnly = false } = {}) {
  const base = family === 'sphere' ? sphereBase : teapotBase;
  const material = { ...base.material, alpha, specular };
  if (specularOnly) { material.ka = [0, 0, 0]; material.kd = [0, 0, 0]; }
  return readScene({ ...structuredClone(base), mesh, material });
}
const specularOf = (mode) => (mode === 'blinn-phong' ? 'blinn-phong' : 'phong');
const gpuMode = (mode) => (mode === 'blinn-phong' ? 'phong' : mode);

// The teapot at several tessellations, if src/mesh/ has teapotFromPatches; the npm teapot
// (992 triangles, one level) otherwise.
async function teapots() {
  let fromPatches = null;
  for (const file of ['../src/mesh/teapot.js', '../src/mesh/models.js']) {
    try {
      const m = await import(file);
      if (typeof m.teapotFromPatches === 'function') { fromPatches = m.teapotFromPatches; break; }
    } catch { /* not there */ }
  }
  if (fromPatches) {
    const levels = quick ? [2, 8] : [2, 4, 8, 16];
    // Every level fitted into the unit sphere by the same map, the finest level's (fitUnitSphere
    // per level would move and scale a coarse pot differently from the reference).
    const fine = await fromPatches({ tessellation: 32 });
    const fit = fitOf(fine.positions);
    const levelMeshes = [];
    for (const t of levels) {
      const m = await fromPatches({ tessellation: t });
      levelMeshes.push({ label: `teapot t${t}`, tess: t, mesh: { positions: fit(m.positions), cells: m.cells } });
    }
    return { note: `teapotFromPatches at tessellation ${levels.join(', ')} (grid squares per patch side); reference: tessellation 32 (${fine.cells.length / 3} triangles) lit per pixel in float64`, levels: levelMeshes, referenceMesh: { positions: fit(fine.positions), cells: fine.cells } };
  }
  const mesh = await loadMesh({ shape: 'teapot', fit: true });
  return { note: 'the npm teapot at its one level (992 triangles): teapotFromPatches was not available; reference: the same mesh lit per pixel in float64, so its errors are the shading\'s alone', levels: [{ label: 'teapot (npm)', tess: 'npm', mesh }], referenceMesh: mesh };
}

// The map fitUnitSphere (src/mesh/fit.js) would apply to `positions`: bounding-box centre to
// the origin, the farthest vertex to distance 1.
function fitOf(positions) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], positions[i + k]); hi[k] = Math.max(hi[k], positions[i + k]); }
  const c = [0, 1, 2].map((k) => (lo[k] + hi[k]) / 2);
  let r2 = 0;
  for (let i = 0; i < positions.length; i += 3) r2 = Math.max(r2, (positions[i] - c[0]) ** 2 + (positions[i + 1] - c[1]) ** 2 + (positions[i + 2] - c[2]) ** 2);
  const s = 1 / Math.sqrt(r2);
  return (P) => Float32Array.from(P, (x, i) => (x - c[i % 3]) * s);
}

// ---------------------------------------------------------------------------------- references
const references = new Map();
function reference(family, refMesh, alpha, specular, size, specularOnly) {
  const key = [family, alpha, specular, size, specularOnly].join('|');
  if (!references.has(key)) {
    const meshEntry = family === 'sphere' ? { shape: 'sphere' } : { shape: 'teapot' };
    const scene = sceneFor(family, meshEntry, alpha, specular, { specularOnly });
    references.set(key, referenceImage(scene, family === 'sphere' ? null : refMesh, { width: size, height: size }));
    progress(`reference ${family} alpha ${alpha} ${specular}${specularOnly ? ' (specular only)' : ''} ${size}^2`);
  }
  return references.get(key);
}

// ---------------------------------------------------------------------------------- the sweep
const round = (x, d = 2) => Number(x.toFixed(d));

function sweepGroup(gl, renderer, { family, label, tess, mesh, meshEntry, refMesh, size }) {
  resizeHeadless(gl, size, size);
  const gpu = renderer.upload(mesh);
  const px = new Uint8Array(4);
  const candidates = {};
  const scenes = {};
  for (const mode of MODES) {
    for (const alpha of ALPHAS) {
      const name = `${mode}|${alpha}`;
      scenes[name] = sceneFor(family, meshEntry, alpha, specularOf(mode));
      candidates[name] = () => {
        renderer.draw(gpu, scenes[name], { width: size, height: size, mode: gpuMode(mode) });
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      };
    }
  }
  const times = compareMs(candidates, { runs: FRAMES, warmup: 2 });
  const rows = [];
  for (const mode of MODES) {
    for (const alpha of ALPHAS) {
      const name = `${mode}|${alpha}`;
      renderer.draw(gpu, scenes[name], { width: size, height: size, mode: gpuMode(mode) });
      const image = readImage(gl, size, size);
      const ref = reference(family, refMesh, alpha, specularOf(mode), size, false);
      const e = errorMeasures(image, ref);
      const specScene = sceneFor(family, meshEntry, alpha, specularOf(mode), { specularOnly: true });
      renderer.draw(gpu, specScene, { width: size, height: size, mode: gpuMode(mode) });
      const specImage = readImage(gl, size, size);
      const peak = errorMeasures(specImage, reference(family, refMesh, alpha, specularOf(mode), size, true)).peak;
      rows.push({
        mesh: family, tess, label, triangles: mesh.cells.length / 3, size, alpha, mode,
        ms: round(times[name], 3),
        interior: { max: e.interior.max, mean: round(e.interior.mean, 4), p99: e.interior.p99, pixels: e.interior.pixels },
        silhouette: { max: e.silhouette.max, mean: round(e.silhouette.mean, 3), pixels: e.silhouette.pixels },
        peakRatio: round(peak.ratio, 4),
      });
      if (size === 256 && family === 'sphere' && tess === 16 && alpha === 32) {
        const h = heatMap(image, ref, { scale: 32 });
        writeFileSync(path.join(OUT, `heat-sphere16-alpha32-${mode}.png`), encodePNG(h));
      }
      progress(`${label} ${size}^2 alpha ${alpha} ${mode}: ${times[name].toFixed(2)} ms, p99 ${e.interior.p99}`);
    }
  }
  renderer.release(gpu);
  return rows;
}

// ---------------------------------------------------------------------------------- the bound
function boundTable(gl, renderer) {
  resizeHeadless(gl, BOUND_SIZE, BOUND_SIZE);
  const rows = [];
  for (const segments of SEGMENTS) {
    const mesh = sphere({ segments, rings: segments / 2 });
    const gpu = renderer.upload(mesh);
    for (const alpha of ALPHAS) {
      const scene = gouraudBoundScene(segments, alpha);
      renderer.draw(gpu, scene, { width: BOUND_SIZE, height: BOUND_SIZE, mode: 'gouraud' });
      const image = readImage(gl, BOUND_SIZE, BOUND_SIZE);
      const ref = referenceImage(scene, null, { width: BOUND_SIZE, height: BOUND_SIZE });
      const { peak } = errorMeasures(image, ref);
      const predicted = gouraudPeakBound(segments, alpha);
      rows.push({ segments, alpha, 'Δθ (deg)': round(360 / segments, 3), predicted: round(predicted, 4), measured: round(peak.ratio, 4), 'measured - predicted': round(peak.ratio - predicted, 4) });
      progress(`bound ${segments} segments alpha ${alpha}`);
    }
    renderer.release(gpu);
  }
  return rows;
}

// ---------------------------------------------------------------------------------- precision
function precisionTable() {
  const rows = [];
  for (const size of SIZES) {
    for (const alpha of ALPHAS) {
      const scene = sceneFor('sphere', { shape: 'sphere' }, alpha, 'phong');
      const exact = reference('sphere', null, alpha, 'phong', size, false);
      for (const precision of ['float32', 'mediump', 'fp16']) {
        const t0 = performance.now();
        const img = referenceImage(scene, null, { width: size, height: size, precision });
        const ms = performance.now() - t0;
        const e = errorMeasures(img, exact);
        rows.push({ size, alpha, precision, max: e.interior.max, mean: round(e.interior.mean, 4), p99: e.interior.p99, 'peak ratio': round(e.peak.ratio, 4), 'JS ms': round(ms, 0) });
        if (size === 256 && alpha === 512 && precision === 'mediump') writeFileSync(path.join(OUT, 'heat-mediump-alpha512.png'), encodePNG(heatMap(img, exact, { scale: 32 })));
        progress(`precision ${precision} alpha ${alpha} ${size}^2`);
      }
    }
  }
  return rows;
}

// ---------------------------------------------------------------------------------- plot
// Error (the interior's max or p99, 8-bit) against frame time, one panel per (resolution,
// shininess), the sphere's modes and tessellations as points, the Pareto front (no other point
// is both faster and more accurate) as a line through ringed points. The max is the one to read
// for sharp highlights: at alpha = 512 the highlight covers under 1% of the sphere, and the
// p99 never sees what Gouraud loses there.
const COLORS = { flat: '#d62728', gouraud: '#ff7f0e', phong: '#1f77b4', 'blinn-phong': '#2ca02c' };
function paretoFront(points) {
  const sorted = [...points].sort((a, b) => a.x - b.x || a.y - b.y);
  const front = [];
  let best = Infinity;
  for (const p of sorted) if (p.y < best) { front.push(p); best = p.y; }
  return front;
}

function svgPlot(rows, measure) {
  const W = 300, H = 220, M = { l: 46, r: 10, t: 24, b: 34 };
  const panels = [];
  const sphereRows = rows.filter((r) => r.mesh === 'sphere');
  const ys = (d) => Math.log10(1 + d);
  const yMax = ys(Math.max(1, ...sphereRows.map((r) => r.interior[measure])));
  SIZES.forEach((size, i) => {
    const inSize = sphereRows.filter((r) => r.size === size);
    const xMin = Math.log10(Math.min(...inSize.map((r) => r.ms))) - 0.1, xMax = Math.log10(Math.max(...inSize.map((r) => r.ms))) + 0.1;
    ALPHAS.forEach((alpha, j) => {
      const pts = inSize.filter((r) => r.alpha === alpha).map((r) => ({ r, x: Math.log10(r.ms), y: ys(r.interior[measure]) }));
      const X = (x) => M.l + ((x - xMin) / (xMax - xMin)) * (W - M.l - M.r);
      const Y = (y) => H - M.b - (y / (yMax || 1)) * (H - M.t - M.b);
      const g = [`<g transform="translate(${j * W},${i * H})">`, `<rect x="${M.l}" y="${M.t}" width="${W - M.l - M.r}" height="${H - M.t - M.b}" fill="none" stroke="#999"/>`,
        `<text x="${W / 2}" y="16" text-anchor="middle" font-size="12">${size}² · α = ${alpha}</text>`];
      for (let e = Math.floor(xMin); e <= Math.floor(xMax); e++) for (const m of [1, 2, 5]) {
        const x = Math.log10(m) + e;
        if (x < xMin || x > xMax) continue;
        g.push(`<line x1="${X(x)}" x2="${X(x)}" y1="${H - M.b}" y2="${H - M.b + 4}" stroke="#999"/><text x="${X(x)}" y="${H - M.b + 14}" text-anchor="middle" font-size="9">${m * 10 ** e}</text>`);
      }
      for (const d of [0, 1, 3, 10, 30, 100, 255]) {
        if (ys(d) > yMax + 1e-9) continue;
        g.push(`<line x1="${M.l - 4}" x2="${M.l}" y1="${Y(ys(d))}" y2="${Y(ys(d))}" stroke="#999"/><text x="${M.l - 6}" y="${Y(ys(d)) + 3}" text-anchor="end" font-size="9">${d}</text>`);
      }
      g.push(`<text x="${W / 2}" y="${H - 6}" text-anchor="middle" font-size="10">frame ms (log)</text>`);
      if (j === 0) g.push(`<text transform="translate(11,${H / 2}) rotate(-90)" text-anchor="middle" font-size="10">${measure} |Δ|, interior (8-bit)</text>`);
      const front = paretoFront(pts);
      g.push(`<polyline fill="none" stroke="#000" stroke-width="1.2" stroke-dasharray="4 2" points="${front.map((p) => `${X(p.x).toFixed(1)},${Y(p.y).toFixed(1)}`).join(' ')}"/>`);
      for (const p of pts) {
        g.push(`<circle cx="${X(p.x).toFixed(1)}" cy="${Y(p.y).toFixed(1)}" r="3" fill="${COLORS[p.r.mode]}"><title>${p.r.mode}, ${p.r.tess} segments: ${p.r.ms} ms, ${measure} ${p.r.interior[measure]}</title></circle>`);
        g.push(`<text x="${(X(p.x) + 4).toFixed(1)}" y="${(Y(p.y) - 3).toFixed(1)}" font-size="7" fill="${COLORS[p.r.mode]}">${p.r.tess}</text>`);
      }
      for (const p of front) g.push(`<circle cx="${X(p.x).toFixed(1)}" cy="${Y(p.y).toFixed(1)}" r="6" fill="none" stroke="#000"/>`);
      g.push('</g>');
      panels.push(g.join('\n'));
    });
  });
  const legend = MODES.map((m, k) => `<circle cx="${20 + k * 110}" cy="${SIZES.length * H + 14}" r="4" fill="${COLORS[m]}"/><text x="${28 + k * 110}" y="${SIZES.length * H + 18}" font-size="11">${m}</text>`).join('\n');
  const note = `<text x="${20 + MODES.length * 110}" y="${SIZES.length * H + 18}" font-size="11">numbers: sphere segments · ringed, dashed: the Pareto front</text>`;
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${ALPHAS.length * W}" height="${SIZES.length * H + 30}" font-family="sans-serif">\n<rect width="100%" height="100%" fill="#fff"/>\n${panels.join('\n')}\n${legend}\n${note}\n</svg>\n`;
}

// ---------------------------------------------------------------------------------- main
mkdirSync(OUT, { recursive: true });
const tea = await teapots();
const groups = [];
for (const size of SIZES) {
  for (const segments of SEGMENTS) groups.push({ family: 'sphere', label: `sphere ${segments}`, tess: segments, mesh: sphere({ segments, rings: segments / 2 }), meshEntry: { shape: 'sphere', segments, rings: segments / 2 }, refMesh: null, size });
  for (const t of tea.levels) groups.push({ family: 'teapot', label: t.label, tess: t.tess, mesh: t.mesh, meshEntry: { shape: 'teapot' }, refMesh: tea.referenceMesh, size });
}
const refCount = SIZES.length * ALPHAS.length * 2 * 2 * 2; // families x specular models x (full, specular only)
total = groups.length * MODES.length * ALPHAS.length + refCount + SEGMENTS.length * ALPHAS.length + SIZES.length * ALPHAS.length * 3;

const gl = createHeadlessContext(Math.max(...SIZES), Math.max(...SIZES));
const renderer = createRenderer(gl);
const rendererName = gl.getParameter(gl.RENDERER);
const rows = [];
for (const g of groups) rows.push(...sweepGroup(gl, renderer, g));
const bound = boundTable(gl, renderer);
renderer.dispose();
destroyHeadless(gl);
const precision = precisionTable();
const seconds = (performance.now() - started) / 1000;

// The report.
const flatRows = rows.map((r) => ({
  mesh: r.label, triangles: r.triangles, size: `${r.size}²`, α: r.alpha, mode: r.mode, 'frame ms': r.ms,
  'max': r.interior.max, 'mean': r.interior.mean, 'p99': r.interior.p99, 'silh. max': r.silhouette.max, 'silh. mean': r.silhouette.mean, 'peak ratio': r.peakRatio,
}));
const frontsOf = (measure) => {
  const out = [];
  for (const size of SIZES) {
    for (const alpha of ALPHAS) {
      const pts = rows.filter((r) => r.mesh === 'sphere' && r.size === size && r.alpha === alpha).map((r) => ({ r, x: r.ms, y: r.interior[measure] }));
      out.push({ size: `${size}²`, α: alpha, [`Pareto front (fastest first): mode segments (ms, ${measure})`]: paretoFront(pts).map((p) => `${p.r.mode} ${p.r.tess} (${p.r.ms}, ${p.r.interior[measure]})`).join(' → ') });
    }
  }
  return out;
};
const fronts = frontsOf('max'), frontsP99 = frontsOf('p99');
// Timing noise: the four shininess values of one mode, mesh and size draw the same work (alpha
// is a uniform), so the spread of their medians is the measurement's own.
const spreads = [];
for (const g of new Set(rows.map((r) => `${r.label}|${r.size}|${r.mode}`))) {
  const t = rows.filter((r) => `${r.label}|${r.size}|${r.mode}` === g).map((r) => r.ms);
  spreads.push(Math.max(...t) / Math.min(...t) - 1);
}
spreads.sort((a, b) => a - b);
const noise = { median: round(spreads[Math.floor(spreads.length / 2)] * 100, 1), p90: round(spreads[Math.floor(spreads.length * 0.9)] * 100, 1) };
const meta = {
  quick, frames: FRAMES, sizes: SIZES, segments: SEGMENTS, alphas: ALPHAS, modes: MODES, teapot: tea.note,
  gl: `headless-gl ${versionOf('gl')} (${rendererName})`, cpus: `${os.cpus().length} x ${os.cpus()[0]?.model ?? '?'}`, seconds: round(seconds, 0),
};
const md = [
  '# Speed against accuracy (npm run bench -- accuracy' + (quick ? ' --quick' : '') + ')', '',
  `${new Date().toISOString()}, Node ${process.version}, ${meta.gl}, ${meta.cpus}; ${round(seconds, 0)} s.`,
  `Frame time: median of ${FRAMES} frames, the 16 (mode, α) candidates of a mesh and size alternating frame by frame, each frame closed by a one-pixel readPixels.`,
  'Errors in 8-bit units over the reference\'s covered pixels (silhouette apart): the sphere against the ray-cast sphere, the teapot against ' + (tea.levels.length > 1 ? 'its finest tessellation' : 'its own mesh') + ' lit per pixel in float64. Peak ratio: the brightest pixel of the scene lit by its specular term alone, against the reference\'s.',
  `Teapot: ${tea.note}.`, '',
  '## Gouraud\'s peak against the bound cos(Δθ/2)^α', '',
  `Blinn-Phong highlight midway between two equator vertices Δθ = 360°/segments apart (src/reference/gouraud-bound.js), ${BOUND_SIZE}², GPU Gouraud against the ray-cast sphere.`, '',
  table(bound, Object.keys(bound[0])), '',
  `Timing noise: the four α of one mode, mesh and size draw the same work; their medians differ by ${noise.median}% (median over the groups), ${noise.p90}% (90th percentile): differences smaller than that are not differences.`, '',
  '## Pareto fronts (sphere): the largest interior error against frame time', '', table(fronts, Object.keys(fronts[0])), '',
  '## Pareto fronts (sphere): the 99th percentile against frame time', '', table(frontsP99, Object.keys(frontsP99[0])), '',
  '## What the precision of the evaluation costs (ray-cast sphere, Phong specular, against float64)', '',
  table(precision, Object.keys(precision[0])), '',
  '## Every configuration', '', table(flatRows, Object.keys(flatRows[0])), '',
  'Plots: accuracy.svg (max), accuracy-p99.svg (p99). Heat maps (Δ, black 0 to white 32): heat-sphere16-alpha32-*.png, heat-mediump-alpha512.png.', '',
].join('\n');
writeFileSync(path.join(OUT, 'accuracy.md'), md);
writeFileSync(path.join(OUT, 'accuracy.svg'), svgPlot(rows, 'max'));
writeFileSync(path.join(OUT, 'accuracy-p99.svg'), svgPlot(rows, 'p99'));
writeFileSync(path.join(OUT, 'accuracy.json'), `${JSON.stringify({ date: new Date().toISOString(), node: process.version, ...meta, timingNoisePercent: noise, bound, precision, rows }, null, 2)}\n`);

process.stdout.write(`\nGouraud's peak against the analytic bound cos(Δθ/2)^α (${BOUND_SIZE}², Blinn-Phong, highlight midway between two vertices):\n${table(bound, Object.keys(bound[0]))}\n`);
process.stdout.write(`\nPareto fronts, sphere (largest interior |Δ| against frame time):\n${table(fronts, Object.keys(fronts[0]))}\n`);
process.stdout.write(`\nTiming noise (same work, four alphas): ${noise.median}% median spread, ${noise.p90}% at the 90th percentile\n`);
process.stdout.write(`\nPrecision of the evaluation (ray-cast sphere against float64):\n${table(precision, Object.keys(precision[0]))}\n`);
const shown = ALPHAS.includes(32) ? 32 : ALPHAS[0];
const highlight = flatRows.filter((r) => r.size === `${SIZES[0]}²` && r.α === shown && (r.mesh === 'sphere 16' || r.mesh === 'sphere 32' || r.mesh === 'sphere 128' || r.mesh.startsWith('teapot')));
process.stdout.write(`\nAt ${SIZES[0]}², α = ${shown} (some spheres and the teapot; everything: results/accuracy/accuracy.md):\n${table(highlight, Object.keys(highlight[0]))}\n`);
process.stdout.write(`\nresults: ${path.relative(ROOT, OUT)}/ (accuracy.json, accuracy.md, accuracy.svg, accuracy-p99.svg, heat-*.png), ${round(seconds, 0)} s\n`);
