// src/camera/projection.js against matrices worked out by hand (the OpenGL perspective and orthographic
// matrices, column-major), and against what a projection is for: the frustum's corners land on
// the corners of the clip cube.
import { describe, it, expect } from 'vitest';
import { projectionMatrix } from '../../src/camera/projection.js';

const project = (M, [x, y, z]) => {
  const w = M[3] * x + M[7] * y + M[11] * z + M[15];
  return [0, 1, 2].map((r) => (M[r] * x + M[4 + r] * y + M[8 + r] * z + M[12 + r]) / w);
};
const expectAll = (got, want, digits = 6) => {
  expect(got).toHaveLength(want.length);
  want.forEach((w, k) => expect(got[k], `element ${k}`).toBeCloseTo(w, digits));
};

describe('projectionMatrix: perspective', () => {
  it('is the hand-worked matrix for fovy 90 deg, aspect 2, near 1, far 3', () => {
    // f = 1 / tan(45 deg) = 1; (far + near) / (near - far) = -2; 2 far near / (near - far) = -3.
    const M = projectionMatrix({ type: 'perspective', fovy: 90, near: 1, far: 3 }, 2);
    expectAll(M, [0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, -1, 0, 0, -3, 0]);
  });

  it('takes fovy in degrees: 60 deg gives f = 1 / tan(30 deg) = sqrt 3', () => {
    const M = projectionMatrix({ type: 'perspective', fovy: 60, near: 0.1, far: 100 }, 1);
    expect(M[5]).toBeCloseTo(Math.sqrt(3), 6);
    expect(M[0]).toBeCloseTo(Math.sqrt(3), 6);
  });

  it('maps the frustum onto the clip cube: near to z = -1, far to +1, the top edge to y = 1, the aspect onto x', () => {
    const near = 0.5, far = 20, fovy = 50, aspect = 16 / 9;
    const M = projectionMatrix({ type: 'perspective', fovy, near, far }, aspect);
    const t = Math.tan((fovy * Math.PI) / 360);
    for (const d of [near, far]) {
      const z = d === near ? -1 : 1;
      expectAll(project(M, [0, 0, -d]), [0, 0, z], 5);
      expectAll(project(M, [d * t * aspect, d * t, -d]), [1, 1, z], 5);
      expectAll(project(M, [-d * t * aspect, -d * t, -d]), [-1, -1, z], 5);
    }
    // Halfway in depth is not halfway in z: the perspective divide crowds z towards the far plane.
    expect(project(M, [0, 0, -(near + far) / 2])[2]).toBeGreaterThan(0.9);
  });
});

describe('projectionMatrix: orthographic', () => {
  const box = { type: 'orthographic', left: -2, right: 2, bottom: -1, top: 3, near: 0.5, far: 10.5 };

  it('is the hand-worked matrix for the box [-2, 2] x [-1, 3] x [0.5, 10.5]', () => {
    // 2 / (r - l) = 0.5, 2 / (t - b) = 0.5, -2 / (f - n) = -0.2; -(r + l) / (r - l) = 0,
    // -(t + b) / (t - b) = -0.5, -(f + n) / (f - n) = -1.1.
    expectAll(projectionMatrix(box, 1), [0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, -0.2, 0, 0, -0.5, -1.1, 1]);
  });

  it('uses the box exactly as the scene gives it, whatever the viewport\'s aspect', () => {
    expectAll(projectionMatrix(box, 3.7), projectionMatrix(box, 0.25));
    expectAll(project(projectionMatrix(box, 2), [2, 3, -10.5]), [1, 1, 1]);
    expectAll(project(projectionMatrix(box, 2), [-2, -1, -0.5]), [-1, -1, -1]);
  });
});

describe('projectionMatrix: out', () => {
  it('writes every element into out when given (float64 kept) and returns it; allocates a Float32Array otherwise', () => {
    const out = new Float64Array(16).fill(NaN);
    expect(projectionMatrix({ type: 'perspective', fovy: 90, near: 1, far: 3 }, 2, out)).toBe(out);
    expectAll(out, [0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, -1, 0, 0, -3, 0], 12);
    const box = { type: 'orthographic', left: -2, right: 2, bottom: -1, top: 3, near: 0.5, far: 10.5 };
    const out2 = new Float64Array(16).fill(NaN);
    expect(projectionMatrix(box, 1, out2)).toBe(out2);
    expectAll(out2, [0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, -0.2, 0, 0, -0.5, -1.1, 1], 12);
    expect(projectionMatrix(box, 1)).toBeInstanceOf(Float32Array);
  });
});
