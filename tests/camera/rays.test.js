// src/camera/rays.js against rays worked out from the frustum by hand: for fovy 90 deg, aspect 1,
// near 1, far 3, the near plane spans [-1, 1]^2 at z = -1 and the far plane [-3, 3]^2 at z = -3,
// so a pixel centre at NDC (x, y) has its ray from (x, y, -1) to (3x, 3y, -3).
import { describe, it, expect } from 'vitest';
import { mat4 } from 'gl-matrix';
import { pixelRay } from '../../src/camera/rays.js';

const expectVec = (got, want) => want.forEach((w, k) => expect(got[k], `component ${k}`).toBeCloseTo(w, 9));
const inverse = (M) => mat4.invert(new Float64Array(16), M);
const perspective = inverse(mat4.perspective(new Float64Array(16), Math.PI / 2, 1, 1, 3));

describe('pixelRay', () => {
  it('through the one pixel of a 1 x 1 viewport: down the axis, near plane to far plane', () => {
    const r = pixelRay(perspective, 1, 1, 0, 0);
    expectVec(r.origin, [0, 0, -1]);
    expectVec(r.dir, [0, 0, -2]);
  });

  it('row 0 is at the top, and rays go through pixel centres', () => {
    // 2 x 2: pixel (0, 0) is the top left, its centre at NDC (-0.5, +0.5).
    const r = pixelRay(perspective, 2, 2, 0, 0);
    expectVec(r.origin, [-0.5, 0.5, -1]);
    expectVec(r.dir, [-1, 1, -2]);
    // 4 x 2: pixel (3, 1) is the bottom right, its centre at NDC (0.75, -0.5).
    const s = pixelRay(perspective, 4, 2, 3, 1);
    expectVec(s.origin, [0.75, -0.5, -1]);
    expectVec(s.dir, [1.5, -1, -2]);
  });

  it('an orthographic projection gives parallel rays along -z', () => {
    const ortho = inverse(mat4.ortho(new Float64Array(16), -2, 2, -1, 1, 0.5, 10));
    const r = pixelRay(ortho, 4, 2, 0, 1);
    // Pixel (0, 1) of 4 x 2: NDC (-0.75, -0.5) -> eye (-1.5, -0.5).
    expectVec(r.origin, [-1.5, -0.5, -0.5]);
    expectVec(r.dir, [0, 0, -9.5]);
  });

  it('writes into `out` and returns it', () => {
    const out = { origin: [9, 9, 9], dir: [9, 9, 9] };
    expect(pixelRay(perspective, 1, 1, 0, 0, out)).toBe(out);
    expectVec(out.origin, [0, 0, -1]);
  });
});
