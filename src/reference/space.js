// A scene's matrices and lights, set up the way src/renderer.js sets them for the GPU (the same
// functions: modelMatrix, lookAt, normalMatrix, projectionMatrix), but in float64: the reference
// works in eye space, where the shaders light, so its precision emulation sees the magnitudes a
// shader sees.
import { mat4, mat3, vec3, vec4 } from 'gl-matrix';
import { lookAt, normalMatrix } from '../camera.js';
import { modelMatrix } from '../transform.js';
import { projectionMatrix } from '../projection.js';

const f64 = (n) => new Float64Array(n);

/**
 * { model, view, modelView, normal, projection, inverseModelView, inverseProjection, frontCW }
 * for `scene` drawn into a width x height viewport: 4x4s and the 3x3 M^-T, column-major.
 * frontCW: a mirroring model transform turns counter-clockwise triangles clockwise (the
 * renderer flips gl.frontFace with it).
 */
export function sceneTransforms(scene, width, height) {
  const model = modelMatrix(mat4.identity(f64(16)), scene.transform);
  const { eye, at, up, projection } = scene.camera;
  const view = lookAt(eye, at, up, f64(16));
  const modelView = mat4.multiply(f64(16), view, model);
  const normal = normalMatrix(modelView, f64(9));
  const proj = projectionMatrix(f64(16), projection, width / height);
  return {
    model, view, modelView, normal,
    projection: proj,
    inverseModelView: mat4.invert(f64(16), modelView),
    inverseProjection: mat4.invert(f64(16), proj),
    viewRotation: mat3.fromMat4(f64(9), view),
    frontCW: mat4.determinant(model) < 0,
  };
}

/**
 * The scene's lights in eye space, as the renderer uploads them: positions by the view matrix,
 * directions by its rotation and normalized. Everything else is copied.
 */
export function eyeLights(scene, T) {
  return scene.lights.map((L) => {
    const out = { ...L };
    if (L.position) {
      const q = vec4.transformMat4(f64(4), [L.position[0], L.position[1], L.position[2], 1], T.view);
      out.position = [q[0], q[1], q[2]];
    }
    if (L.direction) {
      const d = vec3.transformMat3(f64(3), L.direction, T.viewRotation);
      out.direction = [...vec3.normalize(d, d)];
    }
    return out;
  });
}

/** A light or material with every number rounded by `round` (a uniform at that precision). */
export function roundValues(obj, round) {
  const out = {};
  for (const [k, v] of Object.entries(obj)) {
    if (typeof v === 'number' && k !== 'cutoff') out[k] = round(v);
    else if (Array.isArray(v)) out[k] = v.map((x) => (typeof x === 'number' ? round(x) : x));
    else out[k] = v;
  }
  return out;
}
