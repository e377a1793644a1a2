// The Practice page's GPU worker: draws programs made of shader files (a student's, the lab's, a
// known mistake's) on an exercise's scenes in a WebGL context of its own (OffscreenCanvas), into
// float targets so NaN output can be named, and sends the pictures back; the page grades them
// with the pure core, as the batch does with src/grade/batch/glsl-worker.js. A WebGL draw cannot
// be interrupted, so each scene is drawn first in growing pieces and whole only while the time
// so far says it fits the limit (docs/exercises.md, "What a student sees").
import { createRenderer } from '../../gpu/renderer.js';
import { SHADER_FILES } from '../../gpu/shaders.js';
import { runJob } from '../core/glsl-text.js';
import { loadMesh } from '../../mesh/load.js';
import { withNormals } from '../../mesh/prepare.js';
import { floatTargets, floatToImage, otherBackground, addCoverage } from '../../gpu/float-target.js';

const canvas = new OffscreenCanvas(16, 16);
const gl = canvas.getContext('webgl', { antialias: false, depth: true, preserveDrawingBuffer: false, powerPreference: 'low-power' });
const problem = !gl ? 'this browser gives a worker no WebGL context (OffscreenCanvas WebGL)'
  : !gl.getExtension('OES_texture_float') ? 'this WebGL has no OES_texture_float: NaN output could not be seen' : null;
const uploader = problem ? null : createRenderer(gl);
const meshes = new Map(); // scene mesh + normals (JSON) -> { full, pieces: [gpu...], vertexCount }
const target = floatTargets(gl); // each target is made at its first draw

// The scene's mesh, uploaded once, with the pieces the cost is measured on: its first triangle
// and its first 32 (all of the mesh's vertices stay in the buffers; a draw transforms only the
// vertices its triangles use).
async function meshFor(scene) {
  const key = JSON.stringify([scene.mesh, scene.normals]);
  let m = meshes.get(key);
  if (!m) {
    const mesh = withNormals(await loadMesh(scene.mesh), scene.normals);
    const piece = (n) => uploader.upload({ positions: mesh.positions, normals: mesh.normals, cells: mesh.cells.subarray(0, Math.min(mesh.cells.length, 3 * n)), closed: false });
    m = { full: uploader.upload(mesh), pieces: [piece(1), piece(32)], triangles: mesh.cells.length / 3 };
    meshes.set(key, m);
  }
  return m;
}

// One draw, read back: readPixels waits until the GPU has finished it. Returns its time in ms.
function timedDraw(renderer, gpu, scene, opts) {
  const t = target(opts.width, opts.height);
  const t0 = performance.now();
  renderer.draw(gpu, scene, opts);
  gl.readPixels(0, 0, opts.width, opts.height, gl.RGBA, gl.FLOAT, t.pixels);
  return { ms: performance.now() - t0, pixels: t.pixels };
}

class TimeLimit extends Error {}

/**
 * Draw `scene` at full size only when the pieces say it fits in the time left. Each piece (one
 * triangle on one pixel, a few triangles, the whole mesh on 2x2, 6x6, 16x16 pixels) is read back,
 * which waits for it, and the next is drawn only while the last one's time, scaled by how much
 * more work the next is, fits: terminating a worker does not stop a draw already submitted, so
 * none is submitted blind. The page still terminates a worker that does not answer in time (a
 * compile that hangs, or a cost the pieces misjudge, slow only where gl_FragCoord is large).
 * `budget` is { deadline } (performance.now() ms), shared by a job's scenes.
 */
function guardedDraw(renderer, m, scene, opts, budget) {
  const full = opts.width * opts.height;
  const steps = [
    { gpu: m.pieces[0], w: 1, h: 1, work: 3 },        // warm-up: the driver compiles the shader on its first draw
    { gpu: m.pieces[0], w: 1, h: 1, work: 3 },
    { gpu: m.pieces[1], w: 1, h: 1, work: 3 * Math.min(32, m.triangles) },
    { gpu: m.full, w: 2, h: 2, work: Math.max(3 * m.triangles, 4) },
    { gpu: m.full, w: 6, h: 6, work: Math.max(3 * m.triangles, 36) },
    { gpu: m.full, w: 16, h: 16, work: Math.max(3 * m.triangles, 256) },
  ].filter((s) => s.w * s.h < full);
  let last = null;
  for (const s of [...steps, { gpu: m.full, w: opts.width, h: opts.height, work: Math.max(3 * m.triangles, full), final: true }]) {
    const left = budget.deadline - performance.now();
    // How much more work this piece is than the last: by its vertices and by its pixels.
    if (last) {
      const growth = Math.max(s.work / last.work, (s.w * s.h) / (last.w * last.h), 1);
      if (last.ms * growth > left) {
        const whole = last.ms * Math.max(Math.max(3 * m.triangles, full) / last.work, full / (last.w * last.h), 1);
        throw new TimeLimit(`a part of the picture (${last.w * last.h} pixel${last.w * last.h === 1 ? '' : 's'}, ${last.work} vertices) took ${last.ms.toFixed(0)} ms, so the whole ${opts.width}x${opts.height} would take about ${whole >= 10_000 ? Math.round(whole / 1000) : (whole / 1000).toFixed(1)} s`);
      }
    } else if (left <= 0) throw new TimeLimit('no time left');
    const r = timedDraw(renderer, s.gpu, scene, { ...opts, width: s.w, height: s.h });
    if (s.final) return r;
    last = { ...s, ms: r.ms };
  }
  throw new Error('unreachable');
}

// One scene of a job, drawn within the job's time `budget` (twice on two backgrounds where its
// coverage is asked for).
async function drawScene(renderer, s, budget) {
  const m = await meshFor(s.scene);
  const opts = { width: s.width, height: s.height, mode: s.mode ?? s.scene.shading, pitfalls: s.pitfalls };
  const image = floatToImage(guardedDraw(renderer, m, s.scene, opts, budget).pixels, s.width, s.height);
  if (s.coverage) {
    // Where a pixel changes with the background, nothing was drawn there.
    const other = floatToImage(guardedDraw(renderer, m, { ...s.scene, background: otherBackground(s.scene.background) }, opts, budget).pixels, s.width, s.height);
    addCoverage(image, other, s.scene.background);
  }
  return image;
}

async function run(job) {
  const budget = { deadline: performance.now() + job.limitMs };
  try {
    const r = await runJob(job, SHADER_FILES, {
      makeRenderer: (files) => createRenderer(gl, { files }),
      drawScene: (renderer, s) => drawScene(renderer, s, budget),
      failed: (err) => (err instanceof TimeLimit ? { kind: 'timeout', message: `drawing would take longer than ${(job.limitMs / 1000).toFixed(1)} s and was stopped: ${err.message}` } : null),
    });
    // A lost context draws nothing and may throw nothing: say so rather than grade a blank.
    if (gl.isContextLost() && (r.images || r.error.kind === 'draw')) return { error: { kind: 'context', message: r.error?.message ?? 'the WebGL context was lost while drawing' } };
    return r;
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }
}

// In { id, files (as the student wrote them: made plain, checked and tagged here by prepareFiles),
// scenes: [{ scene, width, height, mode, pitfalls, coverage }], limitMs }; out { id, images:
// [{ width, height, data, nonFinite, firstNonFinite, coverage?, background? }], ms } or { id,
// error: { kind: 'rejected' | 'compile' | 'preprocess' | 'timeout' | 'draw' | 'context', ... } }.
// On start: { ready: true } or { ready: false, error }.
self.onmessage = async ({ data: job }) => {
  const result = await run(job);
  const transfer = result.images ? result.images.flatMap((i) => [i.data.buffer, ...(i.coverage ? [i.coverage.buffer] : [])]) : [];
  self.postMessage({ id: job.id, ...result }, transfer);
};

self.postMessage(problem ? { ready: false, error: problem } : { ready: true });
