// What a phone's mediump would do with a case: the lighting twin evaluated at the mesh's
// vertices in eye space (where the shaders work), in emulated mediump and in IEEE fp16
// (src/reference/precision.js), against float64. SwiftShader and Mesa run mediump at fp32, so
// this emulation is the only way to see it here; it is a lower bound on the damage (each
// operation correctly rounded, which real hardware need not be).
import { mat4, mat3, vec3 } from 'gl-matrix';
import { lookAt } from '../../src/camera/camera.js';
import { modelMatrix } from '../../src/camera/transform.js';
import { lighting, clamp01 } from '../../src/shading/lighting.js';
import { MEDIUMP, FP16 } from '../../src/reference/precision.js';

function eyeLights(scene, view) {
  const R = mat3.fromMat4(mat3.create(), view);
  return scene.lights.map((L) => ({
    ...L,
    ...(L.position ? { position: vec3.transformMat4([], L.position, view) } : {}),
    ...(L.direction ? { direction: vec3.transformMat3([], L.direction, R) } : {}),
  }));
}

/** { verdict: 'fine' | 'off by k/255' | 'NaN or Infinity', worst } per arithmetic, over up to 300 vertices. */
export function mediumpVerdict(scene, mesh, normals) {
  const view = lookAt(scene.camera.eye, scene.camera.at, scene.camera.up, new Float64Array(16));
  const mv = mat4.multiply(new Float64Array(16), view, modelMatrix(scene.transform, new Float64Array(16)));
  const N = mat3.normalFromMat4(new Float64Array(9), mv);
  const lights = eyeLights(scene, view);
  const out = {};
  for (const ar of [MEDIUMP, FP16]) {
    const r = (a) => a.map(ar.round);
    let worst = 0, broken = 0, count = 0;
    const V = mesh.positions.length / 3;
    const step = Math.max(1, Math.floor(V / 300));
    for (let v = 0; v < V; v += step) {
      const n0 = [...normals.subarray(v * 3, v * 3 + 3)];
      if (n0.every((x) => x === 0)) continue;
      const p = vec3.transformMat4([], mesh.positions.subarray(v * 3, v * 3 + 3), mv);
      const n = vec3.normalize([], vec3.transformMat3([], n0, N));
      const view64 = vec3.normalize([], vec3.negate([], p));
      const exact = clamp01([], lighting([], lights, scene.material, p, n, view64));
      // The shader receives its inputs rounded to mediump, and rounds every step after.
      const lp = lights.map((L) => ({ ...L, ...(L.position ? { position: r(L.position) } : {}), ...(L.direction ? { direction: r(L.direction) } : {}) }));
      const pr = r(p);
      const len = ar.length3(-pr[0], -pr[1], -pr[2]);
      const vr = r([-pr[0] / len, -pr[1] / len, -pr[2] / len]);
      const got = lighting([], lp, scene.material, pr, r(n), vr, ar);
      count++;
      if (!got.every(Number.isFinite)) { broken++; continue; }
      const g = clamp01([], got);
      worst = Math.max(worst, ...g.map((x, k) => Math.abs(x - exact[k]) * 255));
    }
    out[ar.name] = {
      worst, broken, count,
      verdict: broken ? `NaN or Infinity at ${broken} of ${count} vertices` : worst <= 2 ? 'fine' : `off by up to ${Math.round(worst)}/255`,
    };
  }
  return out;
}
