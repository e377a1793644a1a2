// One frame: every value a draw needs, computed once, as plain data. The GPU upload
// (src/gpu/renderer.js), the JS reference (src/reference), the pixel probe
// (src/reference/probe.js) and the grader read the same frame, so they cannot drift apart:
//
//   const frame = frameOf(scene, { width, height, mode, pitfalls, closed }); // see createFrame
//
// Pure: no `gl`, no shader text; runs in Node, in the browser and in a Web Worker. frameOf
// fills `out` (createFrame()) and allocates nothing once the frame's program has been seen.
import { mat4 } from 'gl-matrix';
import { lookAt, normalMatrix } from '../camera/camera.js';
import { modelMatrix } from '../camera/transform.js';
import { projectionMatrix } from '../camera/projection.js';
import { sceneFeatures, programOf, NO_PITFALLS, MAX_LIGHTS } from './program-features.js';

const DEG = Math.PI / 180;

// One eye-space light. Fields a type does not have stay at what the generic program reads for
// them: no direction, no cone (cos cutoff -1), no falloff (1, 0, 0), zero intensities.
function lightSlot(F) {
  return {
    type: 'ambient', index: 0,
    position: new F(3), direction: new F(3),
    exponent: 0, cutoff: 180, cosCutoff: -1,
    Ia: new F(3), Id: new F(3), Is: new F(3),
    attenuation: F.of(1, 0, 0),
  };
}

/**
 * The frame's fields:
 *
 *   modelView, projection   Float32Array(16), column-major: what u_modelView / u_projection get
 *   normalMatrix            Float32Array(9): M^-T of the modelview's 3x3
 *                           (src/camera/camera.js), or M's own 3x3 under the "normals by M" pitfall
 *   model, view             Float32Array(16): the model transform and the look-at matrix
 *                           (Float64Array in a frame made by createFrame(Float64Array))
 *   frontFace, cull         'ccw', or 'cw' under a mirroring model transform (a negative
 *                           determinant turns counter-clockwise triangles clockwise on screen);
 *                           cull: back faces are culled (a closed mesh never shows them)
 *   lights                  the scene's lights in eye space (positions by the view matrix,
 *                           directions by its rotation, normalized), in scene order (`list`)
 *                           and grouped as the program consumes them (point, spot, directional,
 *                           the summed ambient), and `sources`: per lit light in program order,
 *                           xyz = eye position (w = 1) or the direction towards it (w = 0), what
 *                           phong.vert's u_halfwayLights / u_lightDirSources read
 *   program                 program-features.js programOf: mode, signature, defines, files
 *
 * An empty frame with room for every light: pass it to frameOf as `out`. Its numbers are
 * stored as `F`: Float32Array (the default) is what the GPU's uniforms hold; the reference's
 * exact (float64) image uses Float64Array, so the transforms it is measured against are exact.
 */
export function createFrame(F = Float32Array) {
  const slots = Array.from({ length: MAX_LIGHTS }, () => lightSlot(F));
  return {
    width: 0, height: 0, mode: 'phong', pitfalls: NO_PITFALLS,
    model: new F(16), view: new F(16), modelView: new F(16), projection: new F(16),
    normalMatrix: new F(9),
    frontFace: 'ccw', cull: true,
    material: null, background: null,
    lights: {
      slots,
      list: [],            // slots in scene order (list.length = the scene's light count)
      ambient: new F(3),
      point: [], spot: [], directional: [],
      sources: new F(4 * MAX_LIGHTS),
      lit: 0,              // point + spot + directional: the sources in use
    },
    features: {},
    program: {},
  };
}

// Light L into eye-space slot S: a world-space light by the view matrix V; a light fixed to
// the camera (space "eye", the textbook's demos, a miner's lamp) is in eye space already. An
// aimed spot's axis is its aim point (the mesh's centre: the model's translation) minus its
// position, however it moved (src/scene/scene.js aimAxis).
function toEye(S, L, V, transform) {
  S.type = L.type;
  if (L.space === 'eye') V = IDENTITY;
  if (L.position) {
    const P = L.position, x = P[0], y = P[1], z = P[2];
    S.position[0] = V[0] * x + V[4] * y + V[8] * z + V[12];
    S.position[1] = V[1] * x + V[5] * y + V[9] * z + V[13];
    S.position[2] = V[2] * x + V[6] * y + V[10] * z + V[14];
  } else {
    S.position.fill(0);
  }
  if (L.direction) {
    const D = L.direction;
    let x = D[0], y = D[1], z = D[2];
    if (L.aim !== undefined) {
      const A = L.aim === 'center' ? transform.translate : L.aim, P = L.position;
      const ax = A[0] - P[0], ay = A[1] - P[1], az = A[2] - P[2];
      if (ax !== 0 || ay !== 0 || az !== 0) { x = ax; y = ay; z = az; }
    }
    // A direction takes the view's rotation only (w = 0), then unit length, as the shaders expect.
    const dx = V[0] * x + V[4] * y + V[8] * z, dy = V[1] * x + V[5] * y + V[9] * z, dz = V[2] * x + V[6] * y + V[10] * z;
    const l = Math.hypot(dx, dy, dz);
    S.direction[0] = dx / l; S.direction[1] = dy / l; S.direction[2] = dz / l;
  } else {
    S.direction.fill(0);
  }
  S.exponent = L.exponent ?? 0;
  S.cutoff = L.cutoff ?? 180;
  S.cosCutoff = L.cutoff === undefined ? -1 : Math.cos(L.cutoff * DEG);
  if (L.Ia) S.Ia.set(L.Ia); else S.Ia.fill(0);
  if (L.Id) S.Id.set(L.Id); else S.Id.fill(0);
  if (L.Is) S.Is.set(L.Is); else S.Is.fill(0);
  if (L.attenuation) S.attenuation.set(L.attenuation); else S.attenuation.set(NO_FALLOFF);
}
const NO_FALLOFF = Object.freeze([1, 0, 0]);
const IDENTITY = Object.freeze([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

function setSource(sources, k, S) {
  const o = 4 * k;
  if (S.type === 'directional') {
    sources[o] = -S.direction[0]; sources[o + 1] = -S.direction[1]; sources[o + 2] = -S.direction[2]; sources[o + 3] = 0;
  } else {
    sources[o] = S.position[0]; sources[o + 1] = S.position[1]; sources[o + 2] = S.position[2]; sources[o + 3] = 1;
  }
}

/**
 * The frame of `scene` drawn into a width x height viewport in `mode`, with `pitfalls` on
 * (default: the scene file's own `pitfalls`);
 * `closed`: the mesh is closed (its back faces are culled); `generic`: the generic light
 * program. Fills and returns `out`.
 */
export function frameOf(scene, { width, height, mode = scene.shading, pitfalls = scene.pitfalls ?? NO_PITFALLS, generic = false, closed = true } = {}, out = createFrame()) {
  if (!(width > 0 && height > 0)) throw new RangeError(`frameOf: width and height must be positive, got ${width} x ${height}`);
  out.width = width; out.height = height; out.mode = mode; out.pitfalls = pitfalls;
  out.material = scene.material; out.background = scene.background;

  const cam = scene.camera;
  modelMatrix(scene.transform, out.model);
  lookAt(cam.eye, cam.at, cam.up, out.view);
  mat4.multiply(out.modelView, out.view, out.model);
  // The pitfall transforms normals by M itself: right for rotations, wrong under a non-uniform scale.
  if (pitfalls.modelMatrixNormals) {
    const m = out.modelView, n = out.normalMatrix;
    n[0] = m[0]; n[1] = m[1]; n[2] = m[2]; n[3] = m[4]; n[4] = m[5]; n[5] = m[6]; n[6] = m[8]; n[7] = m[9]; n[8] = m[10];
  } else {
    normalMatrix(out.modelView, out.normalMatrix);
  }
  projectionMatrix(cam.projection, width / height, out.projection);
  out.frontFace = mat4.determinant(out.model) < 0 ? 'cw' : 'ccw';
  out.cull = closed;

  // Lights: scene order in `list`, and the program's order (point, spot, directional) in the
  // groups and in `sources`.
  const Ls = out.lights;
  Ls.list.length = 0; Ls.point.length = 0; Ls.spot.length = 0; Ls.directional.length = 0;
  Ls.ambient.fill(0);
  const n = Math.min(scene.lights.length, MAX_LIGHTS);
  for (let k = 0; k < n; k++) {
    const L = scene.lights[k];
    const S = Ls.slots[k];
    toEye(S, L, out.view, scene.transform);
    S.index = k;
    Ls.list.push(S);
    if (L.type === 'ambient') {
      Ls.ambient[0] += L.Ia[0]; Ls.ambient[1] += L.Ia[1]; Ls.ambient[2] += L.Ia[2];
    } else {
      Ls[L.type].push(S);
    }
  }
  let j = 0;
  for (let k = 0; k < Ls.point.length; k++) setSource(Ls.sources, j++, Ls.point[k]);
  for (let k = 0; k < Ls.spot.length; k++) setSource(Ls.sources, j++, Ls.spot[k]);
  for (let k = 0; k < Ls.directional.length; k++) setSource(Ls.sources, j++, Ls.directional[k]);
  Ls.lit = j;

  sceneFeatures(scene, out.features);
  programOf(out.features, mode, generic, pitfalls, out.program);
  return out;
}
