// The renderer: one WebGLRenderingContext (a browser canvas or headless-gl), buffers uploaded
// once per mesh, programs generated per (mode, scene features) and cached, and a draw that
// uploads one frame (src/shading/frame.js) and makes the draw call, so the app, the CLI and
// the tests make the same call:
//
//   const renderer = createRenderer(gl);
//   const gpuMesh = renderer.upload(mesh);          // { positions, cells } (+ normals)
//   renderer.draw(gpuMesh, scene, { width, height });
//
// draw() = frameOf (every value the draw needs, in pure code) -> applyFrame (uniform uploads
// only) -> the draw call. It allocates nothing: the frame is scratch storage made here, the
// program is found by the frame's integer signature, and uniform locations are looked up when a
// program is linked, not per frame.
import { faceNormals, vertexNormals, flatAttributes } from '../mesh/normals.js';
import { isClosed } from '../mesh/closed.js';
import { SHADER_FILES, programSource } from './shaders.js';
import { MAX_LIGHTS, NO_PITFALLS, sceneFeatures, programOf } from '../shading/program-features.js';
import { frameOf, createFrame } from '../shading/frame.js';
import { compileProgram, ATTRIBUTES } from './program.js';

const GENERIC_TYPE = Object.freeze({ ambient: 0, point: 1, spot: 2, directional: 3 });

function makeBuffer(gl, target, data) {
  const buffer = gl.createBuffer();
  gl.bindBuffer(target, buffer);
  gl.bufferData(target, data, gl.STATIC_DRAW);
  return buffer;
}

// Uniform locations of one program, looked up once when it is linked (null where absent).
function locations(gl, program) {
  const loc = (name) => gl.getUniformLocation(program, name);
  const fields = (prefix, names) => Array.from({ length: MAX_LIGHTS }, (_, k) => Object.fromEntries(names.map((f) => [f, loc(`${prefix}[${k}].${f}`)])));
  return {
    modelView: loc('u_modelView'),
    projection: loc('u_projection'),
    normalMatrix: loc('u_normalMatrix'),
    ka: loc('u_material.ka'), kd: loc('u_material.kd'), ks: loc('u_material.ks'), alpha: loc('u_material.alpha'),
    point: fields('u_pointLights', ['position', 'Ia', 'Id', 'Is', 'attenuation']),
    spot: fields('u_spotLights', ['position', 'direction', 'exponent', 'cosCutoff', 'Ia', 'Id', 'Is', 'attenuation']),
    directional: fields('u_directionalLights', ['direction', 'Id', 'Is']),
    generic: fields('u_lights', ['type', 'position', 'direction', 'exponent', 'cosCutoff', 'Ia', 'Id', 'Is', 'attenuation']),
    halfway: Array.from({ length: MAX_LIGHTS }, (_, k) => loc(`u_halfwayLights[${k}]`)),
    lightDir: Array.from({ length: MAX_LIGHTS }, (_, k) => loc(`u_lightDirSources[${k}]`)),
    ambient: loc('u_ambient'),
    lightCount: loc('u_lightCount'),
    blinnPhong: loc('u_blinnPhong'),
  };
}

const set3 = (gl, location, a) => gl.uniform3f(location, a[0], a[1], a[2]);

// The uniforms of one light, by the names its struct has (a uniform the program lacks has a
// null location, which WebGL ignores).
function setLight(gl, u, L) {
  if (u.type) gl.uniform1i(u.type, GENERIC_TYPE[L.type]);
  if (u.position) set3(gl, u.position, L.position);
  if (u.direction) set3(gl, u.direction, L.direction);
  if (u.exponent) gl.uniform1f(u.exponent, L.exponent);
  if (u.cosCutoff) gl.uniform1f(u.cosCutoff, L.cosCutoff);
  if (u.Ia) set3(gl, u.Ia, L.Ia);
  if (u.Id) set3(gl, u.Id, L.Id);
  if (u.Is) set3(gl, u.Is, L.Is);
  if (u.attenuation) set3(gl, u.attenuation, L.attenuation);
}

/**
 * Upload a frame's values to the program `p` (in use): uniform calls only, every value read
 * from the frame, nothing computed here.
 */
function applyFrame(gl, p, frame) {
  const U = p.u;
  gl.uniformMatrix4fv(U.modelView, false, frame.modelView);
  gl.uniformMatrix4fv(U.projection, false, frame.projection);
  gl.uniformMatrix3fv(U.normalMatrix, false, frame.normalMatrix);
  const m = frame.material;
  set3(gl, U.ka, m.ka);
  set3(gl, U.kd, m.kd);
  set3(gl, U.ks, m.ks);
  gl.uniform1f(U.alpha, m.alpha);
  const Ls = frame.lights;
  if (frame.program.generic) {
    gl.uniform1i(U.lightCount, Ls.list.length);
    gl.uniform1i(U.blinnPhong, m.specular === 'blinn-phong' ? 1 : 0);
    for (let k = 0; k < Ls.list.length; k++) setLight(gl, U.generic[k], Ls.list[k]);
    return;
  }
  if (U.ambient) set3(gl, U.ambient, Ls.ambient);
  for (let k = 0; k < Ls.point.length; k++) setLight(gl, U.point[k], Ls.point[k]);
  for (let k = 0; k < Ls.spot.length; k++) setLight(gl, U.spot[k], Ls.spot[k]);
  for (let k = 0; k < Ls.directional.length; k++) setLight(gl, U.directional[k], Ls.directional[k]);
  const d = frame.program.defines;
  const S = Ls.sources;
  for (let k = 0; k < d.HALFWAY_VARYINGS; k++) gl.uniform4f(U.halfway[k], S[4 * k], S[4 * k + 1], S[4 * k + 2], S[4 * k + 3]);
  for (let k = 0; k < d.LIGHT_DIR_VARYINGS; k++) gl.uniform4f(U.lightDir[k], S[4 * k], S[4 * k + 1], S[4 * k + 2], S[4 * k + 3]);
}

/**
 * The program cache: one compiled program per frame signature, built from `files` on first
 * use. Programs of the previous shader files are kept as a fallback while their replacements
 * are tried, so a shader that fails to compile leaves the last good program drawing.
 */
function createProgramCache(gl, initialFiles) {
  let files = initialFiles;
  const programs = new Map(); // signature -> program
  const fallback = new Map(); // signature -> program of the previous files

  /**
   * The cached program for `program` (a frame's program: programOf's output), generated,
   * compiled and linked on first use.
   */
  function compiled(program) {
    const { signature } = program;
    let p = programs.get(signature);
    if (!p) {
      const src = programSource(program.mode, program.defines, files);
      try {
        p = compileProgram(gl, src);
      } catch (err) {
        const old = fallback.get(signature);
        if (old) { err.fallback = old; }
        throw err;
      }
      const old = fallback.get(signature);
      if (old) { gl.deleteProgram(old.program); fallback.delete(signature); }
      p.mode = program.mode;
      p.signature = signature;
      p.generic = program.generic;
      p.defines = program.defines;
      p.u = locations(gl, p.program);
      programs.set(signature, p);
    }
    return p;
  }

  /**
   * Replace the shader files (an edited shader, a changed define). Programs are rebuilt from the
   * new files on their next use; until one compiles, the old program keeps drawing and draw()
   * throws the ShaderError (info log and numbered source) after drawing with it.
   */
  function setShaderFiles(next) {
    for (const [signature, p] of programs) {
      if (fallback.has(signature)) gl.deleteProgram(p.program); else fallback.set(signature, p);
    }
    programs.clear();
    files = next;
  }

  function dispose() {
    for (const p of programs.values()) gl.deleteProgram(p.program);
    for (const p of fallback.values()) gl.deleteProgram(p.program);
    programs.clear();
    fallback.clear();
  }

  return {
    compiled,
    setShaderFiles,
    dispose,
    get files() { return files; },
    /** The programs compiled so far: key, mode, defines, compile and link times, source. */
    list: () => [...programs.values()].map(({ key, mode, defines, compileMs, linkMs, source }) => ({ key, mode, defines, compileMs, linkMs, source })),
  };
}

// Index data as the context can draw it: 16-bit when the mesh has at most 65536 vertices
// (half the index memory and bandwidth of 32-bit), 32-bit where the context has it (core in
// WebGL 2, OES_element_index_uint in WebGL 1), otherwise no index at all (unrolled triangles).
function indexFor(gl, uint32, mesh) {
  const vertexCount = mesh.positions.length / 3;
  if (vertexCount <= 65536) return { data: Uint16Array.from(mesh.cells), type: gl.UNSIGNED_SHORT };
  if (uint32) return { data: mesh.cells, type: gl.UNSIGNED_INT };
  return null;
}

// The smooth modes' buffers: the indexed mesh, or its triangles unrolled where the context
// cannot index it, each corner carrying its vertex's normal.
function smoothBuffers(gl, mesh, normals, index) {
  if (index) {
    return {
      position: makeBuffer(gl, gl.ARRAY_BUFFER, mesh.positions),
      normal: makeBuffer(gl, gl.ARRAY_BUFFER, normals),
      index: makeBuffer(gl, gl.ELEMENT_ARRAY_BUFFER, index.data),
      indexType: index.type,
      count: mesh.cells.length,
    };
  }
  const flat = flatAttributes(mesh.positions, mesh.cells, faceNormals(mesh.positions, mesh.cells));
  const unrolledNormals = new Float32Array(flat.positions.length);
  for (let c = 0; c < mesh.cells.length; c++) unrolledNormals.set(normals.subarray(mesh.cells[c] * 3, mesh.cells[c] * 3 + 3), c * 3);
  return {
    position: makeBuffer(gl, gl.ARRAY_BUFFER, flat.positions),
    normal: makeBuffer(gl, gl.ARRAY_BUFFER, unrolledNormals),
    index: null, indexType: 0, count: flat.count,
  };
}

/**
 * Upload a mesh once. Smooth modes (Gouraud, Phong) use the indexed, welded mesh with vertex
 * normals (mesh.normals if given, else the lecture's average); flat shading's unshared
 * vertices are built the first time flat is drawn. The handle holds GPU buffers and counts
 * only: the CPU mesh stays with whoever loaded it.
 */
function uploadMesh(gl, uint32, mesh) {
  const normals = mesh.normals ?? vertexNormals(mesh.positions, mesh.cells);
  const gpu = {
    vertexCount: mesh.positions.length / 3,
    triangleCount: mesh.cells.length / 3,
    // A closed mesh never shows its back faces: cull them (frame.cull).
    closed: mesh.closed ?? isClosed(mesh),
    smooth: smoothBuffers(gl, mesh, normals, indexFor(gl, uint32, mesh)),
    flat: null,
  };
  // Flat shading's buffers, made on its first draw: until then (and only until then) this
  // closure keeps the mesh; the handle itself has no CPU data to read back.
  let pending = mesh;
  gpu.buildFlat = () => {
    const flat = flatAttributes(pending.positions, pending.cells, faceNormals(pending.positions, pending.cells));
    pending = null;
    gpu.flat = {
      position: makeBuffer(gl, gl.ARRAY_BUFFER, flat.positions),
      normal: makeBuffer(gl, gl.ARRAY_BUFFER, flat.normals),
      centroid: makeBuffer(gl, gl.ARRAY_BUFFER, flat.centroids),
      index: null, indexType: 0, count: flat.count,
    };
  };
  return gpu;
}

function releaseMesh(gl, gpu) {
  for (const part of [gpu.smooth, gpu.flat]) {
    if (!part) continue;
    for (const b of [part.position, part.normal, part.centroid, part.index]) if (b) gl.deleteBuffer(b);
  }
  gpu.smooth = gpu.flat = null;
}

// Viewport, scissor, depth and clear for one frame at (x, y).
function clearTarget(gl, frame, x, y) {
  const { width, height } = frame;
  gl.viewport(x, y, width, height);
  // A sub-viewport's clear must stay inside it; a full-buffer draw needs no scissor test.
  const full = x === 0 && y === 0 && width === gl.drawingBufferWidth && height === gl.drawingBufferHeight;
  if (full) {
    gl.disable(gl.SCISSOR_TEST);
  } else {
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(x, y, width, height);
  }
  const bg = frame.background;
  gl.clearColor(bg[0], bg[1], bg[2], 1);
  gl.clearDepth(1);
  gl.enable(gl.DEPTH_TEST);
  gl.depthFunc(gl.LESS);
  // WebGL dithers by default: the 8-bit output would carry noise the equation did not make
  // (and dithering costs time per fragment in software rasterizers).
  gl.disable(gl.DITHER);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
}

function bindAttribute(gl, buffer, slot) {
  gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
  gl.enableVertexAttribArray(slot);
  gl.vertexAttribPointer(slot, 3, gl.FLOAT, false, 0, 0);
}

// Culling, the program and its uniforms, the mode's buffers, and the draw call.
function drawMesh(gl, p, gpu, frame) {
  // Back faces of a closed mesh are hidden behind its front faces: culling them saves their
  // vertices' rasterization and fragments. Open models (the teapot, an OBJ sheet or box)
  // show their inside, so both sides are drawn.
  if (frame.cull) {
    gl.enable(gl.CULL_FACE);
    gl.cullFace(gl.BACK);
    gl.frontFace(frame.frontFace === 'cw' ? gl.CW : gl.CCW);
  } else {
    gl.disable(gl.CULL_FACE);
  }
  gl.useProgram(p.program);
  applyFrame(gl, p, frame);

  let part = gpu.smooth;
  const flat = frame.mode === 'flat';
  if (flat) {
    if (!gpu.flat) gpu.buildFlat();
    part = gpu.flat;
  }
  bindAttribute(gl, part.position, ATTRIBUTES.a_position);
  bindAttribute(gl, part.normal, ATTRIBUTES.a_normal);
  if (flat) bindAttribute(gl, part.centroid, ATTRIBUTES.a_centroid);
  else gl.disableVertexAttribArray(ATTRIBUTES.a_centroid);
  if (part.index) {
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, part.index);
    gl.drawElements(gl.TRIANGLES, part.count, part.indexType, 0);
  } else {
    gl.drawArrays(gl.TRIANGLES, 0, part.count);
  }
}

export function createRenderer(gl, { files = SHADER_FILES } = {}) {
  if (!gl) throw new Error('createRenderer: no WebGL context');
  const cache = createProgramCache(gl, files);
  // 32-bit indices: core in WebGL 2, an extension (almost always present) in WebGL 1.
  const uint32 = (typeof WebGL2RenderingContext !== 'undefined' && gl instanceof WebGL2RenderingContext) || gl.getExtension('OES_element_index_uint');
  const scratchFrame = createFrame();

  /** The program a mode and scene need (compiled on first use): for tools and tests. */
  function programFor(mode, scene, { generic = false, pitfalls = scene.pitfalls ?? NO_PITFALLS } = {}) {
    return cache.compiled(programOf(sceneFeatures(scene), mode, generic, pitfalls));
  }

  /**
   * Draw `gpu` (from upload) as `scene` describes, into the viewport width x height at (x, y)
   * (pixels from the bottom left; a split screen draws several). options.mode overrides
   * scene.shading; options.generic uses the generic light program; options.pitfalls turns on
   * the lecture's mistakes on purpose (src/shading/program-features.js: NO_PITFALLS). The
   * frame is src/shading/frame.js's, computed into scratch storage: drawing allocates nothing.
   */
  function draw(gpu, scene, { x = 0, y = 0, width, height, mode = scene.shading, generic = false, pitfalls = scene.pitfalls ?? NO_PITFALLS } = {}) {
    frameOf(scene, { width, height, mode, generic, pitfalls, closed: gpu ? gpu.closed : true }, scratchFrame);
    drawFrame(gpu, scratchFrame, { x, y });
  }

  /** Draw `gpu` with a frame made by frameOf, its viewport at (x, y). */
  function drawFrame(gpu, frame, { x = 0, y = 0 } = {}) {
    let p;
    let failure = null;
    try {
      p = cache.compiled(frame.program);
    } catch (err) {
      // A new shader that does not compile: draw with the last good program, then report.
      if (!err.fallback) throw err;
      p = err.fallback;
      failure = err;
    }
    clearTarget(gl, frame, x, y);
    // No mesh: the clear is the whole frame (and a failed compile is not reported).
    if (!gpu || !gpu.smooth) return;
    drawMesh(gl, p, gpu, frame);
    if (failure) throw failure;
  }

  return {
    gl,
    upload: (mesh) => uploadMesh(gl, uint32, mesh),
    release: (gpu) => releaseMesh(gl, gpu),
    draw,
    drawFrame,
    programFor,
    setShaderFiles: cache.setShaderFiles,
    get files() { return cache.files; },
    programs: cache.list,
    dispose: cache.dispose,
  };
}
