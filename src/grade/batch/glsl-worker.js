// The GLSL grader's child process: draws programs made of a submission's shader files on an
// exercise's scenes in headless-gl, into a float target so NaN output can be named, and sends
// the pictures back; it judges nothing (the parent grades with the pure core). The files arrive
// in the job as the student wrote them and are made plain, checked and tagged here, under the
// job's time limit and the worker's memory cap (src/grade/batch/process-pool.js), not in the grader.
import { createHeadlessContext } from '../../headless/headless-gl.js';
import { createRenderer } from '../../gpu/renderer.js';
import { SHADER_FILES } from '../../gpu/shaders.js';
import { runJob } from '../core/glsl-text.js';
import { loadMesh } from '../../mesh/load.js';
import { withNormals } from '../../mesh/prepare.js';
import { floatTargets, floatToImage, otherBackground, addCoverage } from '../../gpu/float-target.js';

const gl = createHeadlessContext(16, 16);
if (!gl.getExtension('OES_texture_float')) throw new Error('grade worker: this GL has no OES_texture_float: NaN output could not be seen');
// headless-gl puts a line or two before every shader's source (a #define of its own, and an
// #undef where the source tests GL_OES_standard_derivatives), so the info log's line numbers run
// ahead of the source's. Measured once here on a shader with an error on its third line.
const LINE_OFFSET = (() => {
  const s = gl.createShader(gl.FRAGMENT_SHADER);
  gl.shaderSource(s, 'precision mediump float;\nvoid main() {\n  grade_probe_undeclared;\n}\n');
  gl.compileShader(s);
  const m = /0:(\d+):/.exec(gl.getShaderInfoLog(s) ?? '');
  gl.deleteShader(s);
  return m ? Number(m[1]) - 3 : 0;
})();
const lineOffset = (source) => LINE_OFFSET + (/#ifdef\s+GL_OES_standard_derivatives/.test(source) ? 1 : 0);
const meshes = new Map(); // scene mesh + normals (JSON) -> uploaded buffers
const target = floatTargets(gl, 'grade worker: ');
const uploader = createRenderer(gl);

async function meshFor(scene) {
  const key = JSON.stringify([scene.mesh, scene.normals]);
  let gpu = meshes.get(key);
  if (!gpu) {
    gpu = uploader.upload(withNormals(await loadMesh(scene.mesh), scene.normals));
    meshes.set(key, gpu);
  }
  return gpu;
}

function draw(renderer, gpu, scene, { width, height, mode, pitfalls }) {
  const t = target(width, height);
  renderer.draw(gpu, scene, { width, height, mode, pitfalls });
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, t.pixels);
  return floatToImage(t.pixels, width, height);
}

// One scene of a job, drawn (twice on two backgrounds where its coverage is asked for).
async function drawScene(renderer, s) {
  const t = performance.now();
  const gpu = await meshFor(s.scene);
  const mode = s.mode ?? s.scene.shading;
  const image = draw(renderer, gpu, s.scene, { ...s, mode });
  if (s.coverage) {
    // Where a pixel changes with the background, nothing was drawn there.
    const other = draw(renderer, gpu, { ...s.scene, background: otherBackground(s.scene.background) }, { ...s, mode });
    addCoverage(image, other, s.scene.background);
  }
  image.ms = performance.now() - t; // the first scene's includes compiling the program
  return image;
}

async function run(job) {
  try {
    return await runJob(job, SHADER_FILES, {
      makeRenderer: (files) => createRenderer(gl, { files }),
      drawScene,
      offsetOf: (err) => (err.stage === 'link' ? 0 : lineOffset(err.source ?? '')),
    });
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }
}

// Protocol (process.send, 'advanced' serialization): in { id, files, scenes: [{ scene, width,
// height, mode, pitfalls, coverage }] }; out { id, images: [{ width, height, data, nonFinite,
// firstNonFinite, coverage? }] } or { id, error: { kind: 'rejected' (file, line, message) |
// 'compile' (stage, file, log, source, lineOffset, names) | 'preprocess' | 'draw', ... } }; on start { ready: true, gl }.
process.on('message', async (job) => {
  const result = await run(job);
  process.send({ id: job.id, ...result });
});
process.send({ ready: true, gl: `${gl.getParameter(gl.VERSION)} | ${gl.getParameter(gl.RENDERER)}` });
