import { describe, it, expect } from 'vitest';
import { boundingBox, boundingDiagonal } from '../../src/index.js';
import { boundingSphere } from '../../src/mesh/bounds.js';

describe('boundingBox', () => {
  it('is the min and max per axis, skipping NaN, zeros when empty', () => {
    expect([...boundingBox(new Float32Array([1, -2, 3, -1, 5, NaN, 0, 0, 7]))]).toEqual([-1, -2, 3, 1, 5, 7]);
    expect([...boundingBox(new Float32Array(0))]).toEqual([0, 0, 0, 0, 0, 0]);
    expect(boundingDiagonal(new Float32Array([0, 0, 0, 3, 4, 12]))).toBe(13);
  });
});

describe('boundingSphere', () => {
  it("is centred on the box's centre and reaches the farthest vertex", () => {
    // Box x in [0, 4], y in [0, 2], z = 0: centre (2, 1, 0); the corner (0, 0, 0) is sqrt(5) away,
    // while the vertex (2, 2, 0) at the box's edge is only 1 away.
    const s = boundingSphere(new Float32Array([0, 0, 0, 4, 0, 0, 2, 2, 0]));
    expect(s.center).toEqual([2, 1, 0]);
    expect(s.radius).toBeCloseTo(Math.sqrt(5), 12);
    expect(boundingSphere(new Float32Array([1, 2, 3]))).toEqual({ center: [1, 2, 3], radius: 0 });
    expect(boundingSphere(new Float32Array(0)).radius).toBe(0);
  });
});
