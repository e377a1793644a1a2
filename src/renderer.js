// The renderer: one WebGLRenderingContext (a browser canvas or headless-gl), buffers uploaded
// once per mesh, programs compiled once per (mode, defines) and cached, and a draw call that
// takes everything it draws as arguments, so the app, the CLI and the tests make the same call:
//
//   const renderer = createRenderer(gl);
//   const gpuMesh = renderer.upload(mesh);          // { positions, cells } (+ normals)
//   renderer.draw(gpuMesh, scene, { width, height });
//
// draw() allocates nothing: matrices go into scratch arrays made here, and uniform locations
// are looked up when a program is linked, not per frame.
import { mat4, vec4 } from 'gl-matrix';
import { lookAt, normalMatrix } from './camera.js';
import { modelMatrix } from './transform.js';
import { projectionMatrix } from './projection.js';
import { faceNormals, vertexNormals, flatAttributes } from './normals.js';
import { SHADER_FILES, programSource, sceneDefines } from './shaders.js';
import { compileProgram, ATTRIBUTES } from './program.js';

const MAX_LIGHTS = 8;
const LIGHT_FIELDS = ['position', 'Ia', 'Id', 'Is', 'attenuation'];

function makeBuffer(gl, target, data) {
  const buffer = gl.createBuffer();
  gl.bindBuffer(target, buffer);
  gl.bufferData(target, data, gl.STATIC_DRAW);
  return buffer;
}

export function createRenderer(gl, { files = SHADER_FILES } = {}) {
  if (!gl) throw new Error('createRenderer: no WebGL context');
  const uint32 = gl.getExtension('OES_element_index_uint');
  const programs = new Map();
  const s = {
    model: mat4.create(), view: mat4.create(), modelView: mat4.create(), projection: mat4.create(),
    normal: new Float32Array(9), light: new Float32Array(4), lightIn: new Float32Array(4),
  };

  // The last program drawn, and what selected it: a frame whose mode and define inputs are
  // unchanged skips building the key (no string or object is made per frame).
  const last = { mode: null, lightCount: -1, program: null };

  /** The cached program for a mode and scene, compiled and linked on first use. */
  function programFor(mode, scene) {
    if (last.program && last.mode === mode && last.lightCount === scene.lights.length) return last.program;
    const p = lookupProgram(mode, scene);
    last.mode = mode; last.lightCount = scene.lights.length; last.program = p;
    return p;
  }

  function lookupProgram(mode, scene) {
    const defines = sceneDefines(scene);
    const src = programSource(mode, defines, files);
    let p = programs.get(src.key);
    if (!p) {
      p = compileProgram(gl, src);
      p.mode = mode;
      p.lightUniforms = [];
      for (let k = 0; k < MAX_LIGHTS; k++) {
        p.lightUniforms.push(LIGHT_FIELDS.map((f) => p.uniforms.get(`u_pointLights[${k}].${f}`) ?? null));
      }
      p.u = {
        modelView: p.uniforms.get('u_modelView') ?? null,
        projection: p.uniforms.get('u_projection') ?? null,
        normalMatrix: p.uniforms.get('u_normalMatrix') ?? null,
        ka: p.uniforms.get('u_material.ka') ?? null,
        kd: p.uniforms.get('u_material.kd') ?? null,
        ks: p.uniforms.get('u_material.ks') ?? null,
        alpha: p.uniforms.get('u_material.alpha') ?? null,
      };
      programs.set(src.key, p);
    }
    return p;
  }

  // Index data as the context can draw it: 32-bit where OES_element_index_uint exists,
  // 16-bit when the mesh is small enough, otherwise no index at all (unrolled triangles).
  function indexFor(mesh) {
    const vertexCount = mesh.positions.length / 3;
    if (uint32) return { data: mesh.cells, type: gl.UNSIGNED_INT };
    if (vertexCount <= 65536) return { data: Uint16Array.from(mesh.cells), type: gl.UNSIGNED_SHORT };
    return null;
  }

  /**
   * Upload a mesh once. Smooth modes (Gouraud, Phong) use the indexed, welded mesh with vertex
   * normals (mesh.normals if given, else the lecture's average); flat shading's unshared
   * vertices are built the first time flat is drawn.
   */
  function upload(mesh) {
    const fn = faceNormals(mesh.positions, mesh.cells);
    const normals = mesh.normals ?? vertexNormals(mesh.positions, mesh.cells, { faceNormals: fn });
    const index = indexFor(mesh);
    const gpu = {
      vertexCount: mesh.positions.length / 3,
      triangleCount: mesh.cells.length / 3,
      smooth: null,
      flat: null,
      mesh,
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
      const flat = flatAttributes(mesh.positions, mesh.cells, fn);
      const unrolledNormals = new Float32Array(flat.positions.length);
      for (let c = 0; c < mesh.cells.length; c++) unrolledNormals.set(normals.subarray(mesh.cells[c] * 3, mesh.cells[c] * 3 + 3), c * 3);
      gpu.smooth = {
        position: makeBuffer(gl, gl.ARRAY_BUFFER, flat.positions),
        normal: makeBuffer(gl, gl.ARRAY_BUFFER, unrolledNormals),
        index: null, indexType: 0, count: flat.count,
      };
    }
    gpu.buildFlat = () => {
      const flat = flatAttributes(mesh.positions, mesh.cells, fn);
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

  /** Draw `gpu` (from upload) as `scene` describes, into a viewport of width x height. */
  function draw(gpu, scene, { width, height, mode = scene.shading } = {}) {
    const p = programFor(mode, scene);
    gl.viewport(0, 0, width, height);
    const bg = scene.background;
    gl.clearColor(bg[0], bg[1], bg[2], 1);
    gl.clearDepth(1);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    // No face culling: open models (the teapot's spout, the bunny's base) show their inside.
    gl.disable(gl.CULL_FACE);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    if (!gpu || !gpu.smooth) return;

    const cam = scene.camera;
    modelMatrix(s.model, scene.transform);
    lookAt(cam.eye, cam.at, cam.up, s.view);
    mat4.multiply(s.modelView, s.view, s.model);
    normalMatrix(s.modelView, s.normal);
    projectionMatrix(s.projection, cam.projection, width / height);

    gl.useProgram(p.program);
    gl.uniformMatrix4fv(p.u.modelView, false, s.modelView);
    gl.uniformMatrix4fv(p.u.projection, false, s.projection);
    gl.uniformMatrix3fv(p.u.normalMatrix, false, s.normal);
    const m = scene.material;
    gl.uniform3f(p.u.ka, m.ka[0], m.ka[1], m.ka[2]);
    gl.uniform3f(p.u.kd, m.kd[0], m.kd[1], m.kd[2]);
    gl.uniform3f(p.u.ks, m.ks[0], m.ks[1], m.ks[2]);
    gl.uniform1f(p.u.alpha, m.alpha);
    for (let k = 0; k < scene.lights.length && k < MAX_LIGHTS; k++) {
      const L = scene.lights[k];
      const u = p.lightUniforms[k];
      // Light positions are given in world space; the shaders work in eye space: p0_eye = V p0.
      s.lightIn[0] = L.position[0]; s.lightIn[1] = L.position[1]; s.lightIn[2] = L.position[2]; s.lightIn[3] = 1;
      vec4.transformMat4(s.light, s.lightIn, s.view);
      gl.uniform3f(u[0], s.light[0], s.light[1], s.light[2]);
      gl.uniform3f(u[1], L.Ia[0], L.Ia[1], L.Ia[2]);
      gl.uniform3f(u[2], L.Id[0], L.Id[1], L.Id[2]);
      gl.uniform3f(u[3], L.Is[0], L.Is[1], L.Is[2]);
      gl.uniform3f(u[4], L.attenuation[0], L.attenuation[1], L.attenuation[2]);
    }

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
  }

  function dispose() {
    for (const p of programs.values()) gl.deleteProgram(p.program);
    programs.clear();
    last.program = null;
  }

  return {
    gl,
    upload,
    release,
    draw,
    programFor,
    /** The programs compiled so far: key, mode, compile and link times, source. */
    programs: () => [...programs.values()].map(({ key, mode, compileMs, linkMs, source }) => ({ key, mode, compileMs, linkMs, source })),
    dispose,
  };
}
