// src/camera/pick.js against hits worked out by geometry: the unit right triangle in z = 0, its
// barycentric coordinates read off the hit point, and the model matrix moving both.
import { describe, it, expect } from 'vitest';
import { mat4 } from 'gl-matrix';
import { pickTriangle } from '../../src/camera/pick.js';

const expectVec = (got, want) => want.forEach((w, k) => expect(got[k], `component ${k}`).toBeCloseTo(w, 12));
// Triangle 0 in z = 0; triangle 1 the same shape in z = 1, nearer a ray coming down from z = 5.
const mesh = {
  positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1]),
  cells: new Uint32Array([0, 1, 2, 3, 4, 5]),
};
const one = { positions: mesh.positions.subarray(0, 9), cells: new Uint32Array([0, 1, 2]) };
const I = mat4.create();

describe('pickTriangle', () => {
  it('hits the triangle under the ray, with barycentrics that rebuild the hit point', () => {
    // (0.25, 0.25) = 0.5 A + 0.25 B + 0.25 C for A = origin, B = x, C = y; the ray is 5 above it.
    const hit = pickTriangle(one, I, { origin: [0.25, 0.25, 5], dir: [0, 0, -1] });
    expect(hit.triangle).toBe(0);
    expect(hit.vertices).toEqual([0, 1, 2]);
    expect(hit.t).toBeCloseTo(5, 12);
    expectVec(hit.barycentric, [0.5, 0.25, 0.25]);
    expectVec(hit.point, [0.25, 0.25, 0]);
  });

  it('takes the nearest of two triangles on the ray', () => {
    const hit = pickTriangle(mesh, I, { origin: [0.2, 0.1, 5], dir: [0, 0, -1] });
    expect(hit.triangle).toBe(1);
    expect(hit.vertices).toEqual([3, 4, 5]);
    expect(hit.t).toBeCloseTo(4, 12);
  });

  it('misses outside the triangle, and behind the ray origin', () => {
    expect(pickTriangle(one, I, { origin: [0.6, 0.6, 5], dir: [0, 0, -1] })).toBeNull();
    expect(pickTriangle(one, I, { origin: [0.25, 0.25, 5], dir: [0, 0, 1] })).toBeNull();
    // Parallel to the triangle's plane.
    expect(pickTriangle(one, I, { origin: [-1, 0.25, 0], dir: [1, 0, 0] })).toBeNull();
  });

  it('works through the model matrix: object-space barycentrics, world-space point', () => {
    // M = translate (0, 0, -2) * scale 2: the triangle spans [0, 2]^2 at z = -2.
    const M = mat4.scale(mat4.create(), mat4.fromTranslation(mat4.create(), [0, 0, -2]), [2, 2, 2]);
    const hit = pickTriangle(one, M, { origin: [0.5, 0.5, 5], dir: [0, 0, -1] });
    expectVec(hit.objectPoint, [0.25, 0.25, 0]);
    expectVec(hit.barycentric, [0.5, 0.25, 0.25]);
    expectVec(hit.point, [0.5, 0.5, -2]);
    expect(hit.t).toBeCloseTo(7, 12); // the ray's own parameter: 7 units of a unit dir
  });

  it('a singular model matrix picks nothing', () => {
    const flat = mat4.fromScaling(mat4.create(), [1, 1, 0]);
    expect(pickTriangle(one, flat, { origin: [0.25, 0.25, 5], dir: [0, 0, -1] })).toBeNull();
  });
});
