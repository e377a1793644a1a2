// The lecture's warnings, turned on on purpose: each pitfall must make the image worse against
// the analytic sphere (or ellipsoid), and by the mechanism it names.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { vec3, vec4, mat4, mat3 } from 'gl-matrix';
import { createHeadlessContext, destroyHeadless } from '../../src/headless/headless-gl.js';
import { renderScene } from '../../src/headless/render-figure.js';
import { lighting, clamp01 } from '../../src/shading/lighting.js';
import { readScene } from '../../src/scene/scene.js';
import { pixel } from '../helpers/baseline.js';
import { pixelRay, hitSphere } from '../helpers/rays.js';

const SIZE = 160;
let gl;
beforeAll(() => { gl = createHeadlessContext(SIZE, SIZE); });
afterAll(() => { if (gl) destroyHeadless(gl); });

// The model transform, built here from gl-matrix (T Rz Ry Rx S, as docs/scene-format.md says).
function modelOf({ scale, rotate, translate }) {
  const M = mat4.fromTranslation(mat4.create(), translate);
  mat4.rotateZ(M, M, (rotate[2] * Math.PI) / 180);
  mat4.rotateY(M, M, (rotate[1] * Math.PI) / 180);
  mat4.rotateX(M, M, (rotate[0] * Math.PI) / 180);
  return mat4.scale(M, M, scale);
}

// Hit of a ray with the transformed unit sphere: the world point and its true normal M^-T q.
function hitTransformedSphere(ray, M) {
  const inv = mat4.invert(mat4.create(), M);
  const o = vec4.transformMat4([], [...ray.origin, 1], inv);
  const d = vec4.transformMat4([], [...ray.dir, 0], inv);
  const q = hitSphere({ origin: o.slice(0, 3), dir: vec3.normalize([], d.slice(0, 3)) }, [0, 0, 0], 1);
  if (!q) return null;
  const N = mat3.normalFromMat4(mat3.create(), M);
  return { p: vec3.transformMat4([], q, M), n: vec3.normalize([], vec3.transformMat3([], q, N)) };
}

// Mean |GPU - analytic| over pixels whose 5x5 neighbourhood is on the surface, in 8-bit units.
async function meanError(scene, pitfalls) {
  const image = await renderScene(scene, { width: SIZE, height: SIZE, gl, pitfalls });
  const M = modelOf(scene.transform);
  let sum = 0, count = 0, worst = 0;
  for (let py = 2; py < SIZE - 2; py++) {
    for (let px = 2; px < SIZE - 2; px++) {
      const hit = hitTransformedSphere(pixelRay(scene, SIZE, SIZE, px, py), M);
      if (!hit) continue;
      let interior = true;
      for (let dy = -2; dy <= 2 && interior; dy += 2) for (let dx = -2; dx <= 2 && interior; dx += 2) interior = !!hitTransformedSphere(pixelRay(scene, SIZE, SIZE, px + dx, py + dy), M);
      if (!interior) continue;
      const v = vec3.normalize([], vec3.sub([], scene.camera.eye, hit.p));
      const want = clamp01([], lighting([], scene.lights, scene.material, hit.p, hit.n, v));
      const got = pixel(image, px, py);
      const e = Math.max(...[0, 1, 2].map((k) => Math.abs(got[k] - want[k]))) * 255;
      sum += e; count++; worst = Math.max(worst, e);
    }
  }
  return { mean: sum / count, worst, count };
}

const sceneOf = (extra) => readScene({
  mesh: { shape: 'sphere', segments: 48, rings: 24 },
  camera: { eye: [0, 0, 4], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'perspective', fovy: 40, near: 0.1, far: 100 } },
  material: { ka: [0.5, 0.5, 0.5], kd: [0.6, 0.6, 0.6], ks: [0.8, 0.8, 0.8], alpha: 30 },
  lights: [{ type: 'point', position: [1.5, 1.5, 3], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0, 0] }],
  ...extra,
});

describe('pitfall toggles make the error grow', () => {
  it('no renormalization: the interpolated n and v are shorter than 1, so the shading darkens between vertices', async () => {
    const scene = sceneOf({ mesh: { shape: 'sphere', segments: 12, rings: 6 } });
    const ok = await meanError(scene, {});
    const bad = await meanError(scene, { noRenormalize: true });
    expect(bad.mean).toBeGreaterThan(ok.mean + 1);
    expect(bad.mean).toBeGreaterThan(2 * ok.mean);
  });

  it('normals by M instead of M^-T: wrong under a non-uniform scale, harmless without one', async () => {
    const squashed = sceneOf({ transform: { scale: [1.6, 0.5, 1], rotate: [0, 0, 30] } });
    const ok = await meanError(squashed, {});
    const bad = await meanError(squashed, { modelMatrixNormals: true });
    expect(ok.mean).toBeLessThan(1.5);
    expect(bad.mean).toBeGreaterThan(10 * ok.mean);
    // A rotation is its own inverse transpose: M and M^-T agree, and so do the images.
    const rotated = sceneOf({ transform: { rotate: [20, 40, 0] } });
    const r1 = await meanError(rotated, {});
    const r2 = await meanError(rotated, { modelMatrixNormals: true });
    expect(Math.abs(r1.mean - r2.mean)).toBeLessThan(0.05);
  });

  it('no max(cos theta, 0): the side facing away from the light goes darker than its ambient light', async () => {
    const scene = sceneOf({ lights: [{ type: 'point', position: [3, 0, 0.5], Ia: [0.4, 0.4, 0.4], Id: [0.8, 0.8, 0.8], Is: [0.3, 0.3, 0.3], attenuation: [1, 0, 0] }] });
    const ok = await meanError(scene, {});
    const bad = await meanError(scene, { noMax: true });
    expect(bad.mean).toBeGreaterThan(ok.mean + 10);
  });

  it('no cos theta > 0 guard: a light behind the sphere puts highlights on its rim', async () => {
    // With the light straight behind, r . v = 1 - 2 (n . v)^2 > 0 wherever n is more than 45
    // degrees from v: a wide ring that a low shininess makes bright.
    const scene = sceneOf({
      material: { ka: [0.5, 0.5, 0.5], kd: [0.6, 0.6, 0.6], ks: [1, 1, 1], alpha: 2 },
      lights: [{ type: 'point', position: [0.3, 0.2, -4], Ia: [0, 0, 0], Id: [0.8, 0.8, 0.8], Is: [1, 1, 1], attenuation: [1, 0, 0] }],
    });
    const ok = await meanError(scene, {});
    const bad = await meanError(scene, { noSpecularGuard: true });
    expect(ok.worst).toBeLessThanOrEqual(2); // correctly: black, the light is behind
    expect(bad.worst).toBeGreaterThan(100);
    expect(bad.mean).toBeGreaterThan(ok.mean);
  });
});
