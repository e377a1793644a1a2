// The GLSL grader's child process: draws programs made of a submission's shader files on an
// exercise's scenes, in headless-gl, and sends the pictures back. It judges nothing (the parent
// grades with src/grade, the pure core) and reads no submission from disk: the files arrive in
// the job. One worker serves many jobs; the parent kills it when a job runs past its time limit
// (a student's loop can hang the draw itself) and starts another.
//
// Pictures are drawn into a float render target, so a colour that is NaN or infinite before it
// becomes 8 bits can be seen and named; the 8-bit picture is made from it the way the GPU
// converts to a normalized format (clamp, round to nearest).
//
// Protocol (process.send, 'advanced' serialization): in { id, files, scenes: [{ scene, width,
// height, mode, pitfalls, coverage }] }; out { id, images: [{ width, height, data, nonFinite,
// firstNonFinite, coverage? }] } or { id, error: { kind: 'compile' | 'preprocess' | 'draw', ... } }.
import { createHeadlessContext } from './headless.js';
import { createRenderer } from '../renderer.js';
import { SHADER_FILES } from '../shaders.js';
import { loadMesh } from '../mesh/load.js';
import { withNormals } from '../mesh/prepare.js';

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
const targets = new Map(); // "w x h" -> framebuffer
const uploader = createRenderer(gl);

function target(width, height) {
  const key = `${width}x${height}`;
  let t = targets.get(key);
  if (!t) {
    const tex = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, width, height, 0, gl.RGBA, gl.FLOAT, null);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    const depth = gl.createRenderbuffer();
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, width, height);
    const fb = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`grade worker: a ${key} float render target is not complete`);
    t = { fb, pixels: new Float32Array(width * height * 4) };
    targets.set(key, t);
  }
  gl.bindFramebuffer(gl.FRAMEBUFFER, t.fb);
  return t;
}

async function meshFor(scene) {
  const key = JSON.stringify([scene.mesh, scene.normals]);
  let gpu = meshes.get(key);
  if (!gpu) {
    gpu = uploader.upload(withNormals(await loadMesh(scene.mesh), scene.normals));
    meshes.set(key, gpu);
  }
  return gpu;
}

// Float RGBA (row 0 at the bottom) -> 8-bit RGBA (row 0 at the top), counting non-finite pixels.
function toImage(px, width, height) {
  const data = new Uint8Array(width * height * 4);
  let nonFinite = 0, first = null;
  for (let y = 0; y < height; y++) {
    const src = (height - 1 - y) * width * 4, dst = y * width * 4;
    for (let x = 0; x < width; x++) {
      const s = src + x * 4, d = dst + x * 4;
      let bad = false;
      for (let c = 0; c < 3; c++) {
        const v = px[s + c];
        if (!Number.isFinite(v)) bad = true;
        data[d + c] = Math.round((v > 1 ? 1 : v > 0 ? v : 0) * 255);
      }
      data[d + 3] = 255;
      if (bad) { nonFinite++; if (!first) first = [x, y]; }
    }
  }
  return { width, height, data, nonFinite, firstNonFinite: first };
}

function draw(renderer, gpu, scene, { width, height, mode, pitfalls }) {
  const t = target(width, height);
  renderer.draw(gpu, scene, { width, height, mode, pitfalls });
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, t.pixels);
  return toImage(t.pixels, width, height);
}

// A second background that differs from the first in every channel: where a pixel changes with
// the background, nothing was drawn there.
const otherBackground = (bg) => bg.map((c) => (c < 0.5 ? c + 0.4 : c - 0.4));

async function run(job) {
  const t0 = performance.now();
  const renderer = createRenderer(gl, { files: { ...SHADER_FILES, ...job.files } });
  try {
    const images = [];
    for (const s of job.scenes) {
      const t = performance.now();
      const gpu = await meshFor(s.scene);
      const mode = s.mode ?? s.scene.shading;
      const image = draw(renderer, gpu, s.scene, { ...s, mode });
      if (s.coverage) {
        const other = draw(renderer, gpu, { ...s.scene, background: otherBackground(s.scene.background) }, { ...s, mode });
        const coverage = new Uint8Array(s.width * s.height);
        for (let k = 0; k < coverage.length; k++) {
          const o = k * 4;
          coverage[k] = image.data[o] === other.data[o] && image.data[o + 1] === other.data[o + 1] && image.data[o + 2] === other.data[o + 2] ? 1 : 0;
        }
        image.coverage = coverage;
        image.background = s.scene.background.map((c) => Math.round(Math.min(Math.max(c, 0), 1) * 255));
      }
      image.ms = performance.now() - t; // the first scene's includes compiling the program
      images.push(image);
    }
    return { images, ms: performance.now() - t0 };
  } catch (err) {
    if (err.name === 'ShaderError') return { error: { kind: 'compile', stage: err.stage, file: err.file, log: err.log ?? '', source: err.source ?? '', lineOffset: err.stage === 'link' ? 0 : lineOffset(err.source ?? '') } };
    if (/^shader /.test(err.message)) return { error: { kind: 'preprocess', message: err.message } };
    return { error: { kind: 'draw', message: err.message } };
  } finally {
    renderer.dispose();
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }
}

process.on('message', async (job) => {
  const result = await run(job);
  process.send({ id: job.id, ...result });
});
process.send({ ready: true, gl: `${gl.getParameter(gl.VERSION)} | ${gl.getParameter(gl.RENDERER)}` });
