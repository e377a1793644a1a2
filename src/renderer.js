// The renderer: one WebGLRenderingContext (a browser canvas or headless-gl), buffers uploaded
// once per mesh, programs generated per (mode, scene features) and cached, and a draw call that
// takes everything it draws as arguments, so the app, the CLI and the tests make the same call:
//
//   const renderer = createRenderer(gl);
//   const gpuMesh = renderer.upload(mesh);          // { positions, cells } (+ normals)
//   renderer.draw(gpuMesh, scene, { width, height });
//
// draw() allocates nothing: matrices go into scratch arrays made here, the program is found by
// an integer signature of the scene's features, and uniform locations are looked up when a
// program is linked, not per frame.
import { mat4, mat3, vec3, vec4 } from 'gl-matrix';
import { lookAt, normalMatrix } from './camera.js';
import { modelMatrix } from './transform.js';
import { projectionMatrix } from './projection.js';
import { faceNormals, vertexNormals, flatAttributes } from './normals.js';
import { isClosed } from './mesh/closed.js';
import { SHADER_FILES, programSource } from './shaders.js';
import { sceneFeatures, programSignature, programDefines, NO_PITFALLS, MAX_LIGHTS } from './program-features.js';
import { compileProgram, ATTRIBUTES } from './program.js';


const GENERIC_TYPE = { ambient: 0, point: 1, spot: 2, directional: 3 };

function makeBuffer(gl, target, data) {
  const buffer = gl.createBuffer();
  gl.bindBuffer(target, buffer);
  gl.bufferData(target, data, gl.STATIC_DRAW);
  return buffer;
}

// Uniform locations of one program, by light type and index (null where a uniform is absent).
function lightLocations(gl, program) {
  const loc = (name) => gl.getUniformLocation(program, name);
  const fields = (prefix, names) => Array.from({ length: MAX_LIGHTS }, (_, k) => names.map((f) => loc(`${prefix}[${k}].${f}`)));
  return {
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
// What the generic program reads for the fields a light type does not have.
const ZERO3 = Object.freeze([0, 0, 0]);
const NO_FALLOFF = Object.freeze([1, 0, 0]);

export function createRenderer(gl, { files: initialFiles = SHADER_FILES } = {}) {
  if (!gl) throw new Error('createRenderer: no WebGL context');
  let files = initialFiles;
  // Programs of the previous shader files, kept while their replacements are tried: a shader
  // that fails to compile leaves the last good program drawing (see setShaderFiles).
  const fallback = new Map();
  // 32-bit indices: core in WebGL 2, an extension (almost always present) in WebGL 1.
  const uint32 = (typeof WebGL2RenderingContext !== 'undefined' && gl instanceof WebGL2RenderingContext) || gl.getExtension('OES_element_index_uint');
  const programs = new Map(); // signature -> program
  const s = {
    model: mat4.create(), view: mat4.create(), modelView: mat4.create(), projection: mat4.create(),
    normal: new Float32Array(9), viewRotation: mat3.create(),
    p: vec4.create(), pEye: vec4.create(), d: vec3.create(), ambient: vec3.create(),
    features: {},
  };

  /** The cached program for a mode and scene, generated, compiled and linked on first use. */
  function programFor(mode, scene, { generic = false, pitfalls = NO_PITFALLS } = {}) {
    const f = sceneFeatures(scene, s.features);
    const signature = programSignature(f, mode, generic, pitfalls);
    let p = programs.get(signature);
    if (!p) {
      const src = programSource(mode, programDefines(f, mode, generic, pitfalls), files);
      try {
        p = compileProgram(gl, src);
      } catch (err) {
        const old = fallback.get(signature);
        if (old) { err.fallback = old; }
        throw err;
      }
      const old = fallback.get(signature);
      if (old) { gl.deleteProgram(old.program); fallback.delete(signature); }
      p.mode = mode;
      p.signature = signature;
      p.generic = generic;
      p.defines = src.defines;
      p.lights = lightLocations(gl, p.program);
      p.u = {
        modelView: gl.getUniformLocation(p.program, 'u_modelView'),
        projection: gl.getUniformLocation(p.program, 'u_projection'),
        normalMatrix: gl.getUniformLocation(p.program, 'u_normalMatrix'),
        ka: gl.getUniformLocation(p.program, 'u_material.ka'),
        kd: gl.getUniformLocation(p.program, 'u_material.kd'),
        ks: gl.getUniformLocation(p.program, 'u_material.ks'),
        alpha: gl.getUniformLocation(p.program, 'u_material.alpha'),
      };
      programs.set(signature, p);
    }
    return p;
  }

  // Index data as the context can draw it: 16-bit when the mesh has at most 65536 vertices
  // (half the index memory and bandwidth of 32-bit), 32-bit where the context has it (core in
  // WebGL 2, OES_element_index_uint in WebGL 1), otherwise no index at all (unrolled triangles).
  function indexFor(mesh) {
    const vertexCount = mesh.positions.length / 3;
    if (vertexCount <= 65536) return { data: Uint16Array.from(mesh.cells), type: gl.UNSIGNED_SHORT };
    if (uint32) return { data: mesh.cells, type: gl.UNSIGNED_INT };
    return null;
  }

  /**
   * Upload a mesh once. Smooth modes (Gouraud, Phong) use the indexed, welded mesh with vertex
   * normals (mesh.normals if given, else the lecture's average); flat shading's unshared
   * vertices are built the first time flat is drawn. gpu.faceNormals() computes the face
   * normals once, when first asked for (flat shading, the pixel probe).
   */
  function upload(mesh) {
    let fn = null;
    const faces = () => (fn ??= faceNormals(mesh.positions, mesh.cells));
    const normals = mesh.normals ?? vertexNormals(mesh.positions, mesh.cells, { faceNormals: faces() });
    const index = indexFor(mesh);
    const gpu = {
      vertexCount: mesh.positions.length / 3,
      triangleCount: mesh.cells.length / 3,
      // A closed mesh never shows its back faces: cull them (see draw).
      closed: mesh.closed ?? isClosed(mesh),
      smooth: null, flat: null, mesh, normals, faceNormals: faces,
    };
    if (index) {
      gpu.smooth = {
        position: makeBuffer(gl, gl.ARRAY_BUFFER, mesh.positions),
        normal: makeBuffer(gl, gl.ARRAY_BUFFER, normals),
        index: makeBuffer(gl, gl.ELEMENT_ARRAY_BUFFER, index.data),
        indexType: index.type,
        count: mesh.cells.length,
      };
    } else {
      const flat = flatAttributes(mesh.positions, mesh.cells, faces());
      const unrolledNormals = new Float32Array(flat.positions.length);
      for (let c = 0; c < mesh.cells.length; c++) unrolledNormals.set(normals.subarray(mesh.cells[c] * 3, mesh.cells[c] * 3 + 3), c * 3);
      gpu.smooth = {
        position: makeBuffer(gl, gl.ARRAY_BUFFER, flat.positions),
        normal: makeBuffer(gl, gl.ARRAY_BUFFER, unrolledNormals),
        index: null, indexType: 0, count: flat.count,
      };
    }
    gpu.buildFlat = () => {
      const flat = flatAttributes(mesh.positions, mesh.cells, faces());
      gpu.flat = {
        position: makeBuffer(gl, gl.ARRAY_BUFFER, flat.positions),
        normal: makeBuffer(gl, gl.ARRAY_BUFFER, flat.normals),
        centroid: makeBuffer(gl, gl.ARRAY_BUFFER, flat.centroids),
        index: null, indexType: 0, count: flat.count,
      };
    };
    return gpu;
  }

  function release(gpu) {
    for (const part of [gpu.smooth, gpu.flat]) {
      if (!part) continue;
      for (const b of [part.position, part.normal, part.centroid, part.index]) if (b) gl.deleteBuffer(b);
    }
    gpu.smooth = gpu.flat = null;
  }

  function bindAttribute(buffer, slot) {
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.enableVertexAttribArray(slot);
    gl.vertexAttribPointer(slot, 3, gl.FLOAT, false, 0, 0);
  }

  // World-space position -> eye space (s.pEye), and world direction -> unit eye direction (s.d).
  function toEye(position) {
    vec4.set(s.p, position[0], position[1], position[2], 1);
    return vec4.transformMat4(s.pEye, s.p, s.view);
  }
  function dirToEye(direction) {
    vec3.transformMat3(s.d, direction, s.viewRotation);
    return vec3.normalize(s.d, s.d);
  }

  function setLights(p, scene) {
    const U = p.lights;
    if (p.generic) {
      gl.uniform1i(U.lightCount, Math.min(scene.lights.length, MAX_LIGHTS));
      gl.uniform1i(U.blinnPhong, scene.material.specular === 'blinn-phong' ? 1 : 0);
      for (let k = 0; k < scene.lights.length && k < MAX_LIGHTS; k++) {
        const L = scene.lights[k];
        const u = U.generic[k];
        gl.uniform1i(u[0], GENERIC_TYPE[L.type]);
        if (L.position) { const e = toEye(L.position); gl.uniform3f(u[1], e[0], e[1], e[2]); }
        if (L.direction) set3(gl, u[2], dirToEye(L.direction));
        gl.uniform1f(u[3], L.exponent ?? 0);
        gl.uniform1f(u[4], L.cutoff === undefined ? -1 : Math.cos((L.cutoff * Math.PI) / 180));
        set3(gl, u[5], L.Ia ?? ZERO3);
        set3(gl, u[6], L.Id ?? ZERO3);
        set3(gl, u[7], L.Is ?? ZERO3);
        set3(gl, u[8], L.attenuation ?? NO_FALLOFF);
      }
      return;
    }
    let point = 0, spot = 0, directional = 0;
    vec3.set(s.ambient, 0, 0, 0);
    const f = s.features;
    const halfwayOn = p.defines.HALFWAY_VARYINGS > 0;
    const lightDirOn = p.defines.LIGHT_DIR_VARYINGS > 0;
    for (let k = 0; k < scene.lights.length; k++) {
      const L = scene.lights[k];
      if (L.type === 'ambient') {
        vec3.add(s.ambient, s.ambient, L.Ia);
      } else if (L.type === 'point') {
        const u = U.point[point];
        const e = toEye(L.position);
        gl.uniform3f(u[0], e[0], e[1], e[2]);
        set3(gl, u[1], L.Ia); set3(gl, u[2], L.Id); set3(gl, u[3], L.Is); set3(gl, u[4], L.attenuation);
        if (halfwayOn) gl.uniform4f(U.halfway[point], e[0], e[1], e[2], 1);
        if (lightDirOn) gl.uniform4f(U.lightDir[point], e[0], e[1], e[2], 1);
        point++;
      } else if (L.type === 'spot') {
        const u = U.spot[spot];
        const e = toEye(L.position);
        gl.uniform3f(u[0], e[0], e[1], e[2]);
        if (halfwayOn) gl.uniform4f(U.halfway[f.point + spot], e[0], e[1], e[2], 1);
        if (lightDirOn) gl.uniform4f(U.lightDir[f.point + spot], e[0], e[1], e[2], 1);
        set3(gl, u[1], dirToEye(L.direction));
        gl.uniform1f(u[2], L.exponent);
        gl.uniform1f(u[3], Math.cos((L.cutoff * Math.PI) / 180));
        set3(gl, u[4], L.Ia); set3(gl, u[5], L.Id); set3(gl, u[6], L.Is); set3(gl, u[7], L.attenuation);
        spot++;
      } else {
        const u = U.directional[directional];
        const d = dirToEye(L.direction);
        set3(gl, u[0], d);
        // The halfway pass wants the direction towards the light: -direction, w = 0.
        if (halfwayOn) gl.uniform4f(U.halfway[f.point + f.spot + directional], -d[0], -d[1], -d[2], 0);
        if (lightDirOn) gl.uniform4f(U.lightDir[f.point + f.spot + directional], -d[0], -d[1], -d[2], 0);
        set3(gl, u[1], L.Id); set3(gl, u[2], L.Is);
        directional++;
      }
    }
    if (U.ambient) set3(gl, U.ambient, s.ambient);
  }

  /**
   * Draw `gpu` (from upload) as `scene` describes, into the viewport width x height at (x, y)
   * (pixels from the bottom left; a split screen draws several). options.mode overrides
   * scene.shading; options.generic uses the generic light program; options.pitfalls turns on
   * the lecture's mistakes on purpose (see shaders.js: PITFALLS).
   */
  function draw(gpu, scene, { x = 0, y = 0, width, height, mode = scene.shading, generic = false, pitfalls = NO_PITFALLS } = {}) {
    let p;
    let failure = null;
    try {
      p = programFor(mode, scene, { generic, pitfalls });
    } catch (err) {
      // A new shader that does not compile: draw with the last good program, then report.
      if (!err.fallback) throw err;
      p = err.fallback;
      failure = err;
    }
    gl.viewport(x, y, width, height);
    // A sub-viewport's clear must stay inside it; a full-buffer draw needs no scissor test.
    const full = x === 0 && y === 0 && width === gl.drawingBufferWidth && height === gl.drawingBufferHeight;
    if (full) {
      gl.disable(gl.SCISSOR_TEST);
    } else {
      gl.enable(gl.SCISSOR_TEST);
      gl.scissor(x, y, width, height);
    }
    const bg = scene.background;
    gl.clearColor(bg[0], bg[1], bg[2], 1);
    gl.clearDepth(1);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    // WebGL dithers by default: the 8-bit output would carry noise the equation did not make
    // (and dithering costs time per fragment in software rasterizers).
    gl.disable(gl.DITHER);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    if (!gpu || !gpu.smooth) return;

    const cam = scene.camera;
    modelMatrix(s.model, scene.transform);
    // Back faces of a closed mesh are hidden behind its front faces: culling them saves their
    // vertices' rasterization and fragments. Open models (the teapot's spout, the bunny's base)
    // show their inside, so both sides are drawn. A mirroring transform (negative determinant)
    // turns counter-clockwise triangles clockwise on screen: the front face flips with it.
    if (gpu.closed) {
      gl.enable(gl.CULL_FACE);
      gl.cullFace(gl.BACK);
      gl.frontFace(mat4.determinant(s.model) < 0 ? gl.CW : gl.CCW);
    } else {
      gl.disable(gl.CULL_FACE);
    }
    lookAt(cam.eye, cam.at, cam.up, s.view);
    mat3.fromMat4(s.viewRotation, s.view);
    mat4.multiply(s.modelView, s.view, s.model);
    // The pitfall transforms normals by M itself: right for rotations, wrong under a non-uniform scale.
    if (pitfalls.modelMatrixNormals) mat3.fromMat4(s.normal, s.modelView);
    else normalMatrix(s.modelView, s.normal);
    projectionMatrix(s.projection, cam.projection, width / height);

    gl.useProgram(p.program);
    gl.uniformMatrix4fv(p.u.modelView, false, s.modelView);
    gl.uniformMatrix4fv(p.u.projection, false, s.projection);
    gl.uniformMatrix3fv(p.u.normalMatrix, false, s.normal);
    const m = scene.material;
    set3(gl, p.u.ka, m.ka);
    set3(gl, p.u.kd, m.kd);
    set3(gl, p.u.ks, m.ks);
    gl.uniform1f(p.u.alpha, m.alpha);
    setLights(p, scene);

    let part = gpu.smooth;
    if (mode === 'flat') {
      if (!gpu.flat) gpu.buildFlat();
      part = gpu.flat;
    }
    bindAttribute(part.position, ATTRIBUTES.a_position);
    bindAttribute(part.normal, ATTRIBUTES.a_normal);
    if (mode === 'flat') bindAttribute(part.centroid, ATTRIBUTES.a_centroid);
    else gl.disableVertexAttribArray(ATTRIBUTES.a_centroid);
    if (part.index) {
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, part.index);
      gl.drawElements(gl.TRIANGLES, part.count, part.indexType, 0);
    } else {
      gl.drawArrays(gl.TRIANGLES, 0, part.count);
    }
    if (failure) throw failure;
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
    gl,
    upload,
    release,
    draw,
    programFor,
    setShaderFiles,
    get files() { return files; },
    /** The programs compiled so far: key, mode, defines, compile and link times, source. */
    programs: () => [...programs.values()].map(({ key, mode, defines, compileMs, linkMs, source }) => ({ key, mode, defines, compileMs, linkMs, source })),
    dispose,
  };
}
