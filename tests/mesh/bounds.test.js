import { describe, it, expect } from 'vitest';
import { boundingBox, boundingDiagonal } from '../../src/index.js';

describe('boundingBox', () => {
  it('is the min and max per axis, skipping NaN, zeros when empty', () => {
    expect([...boundingBox(new Float32Array([1, -2, 3, -1, 5, NaN, 0, 0, 7]))]).toEqual([-1, -2, 3, 1, 5, 7]);
    expect([...boundingBox(new Float32Array(0))]).toEqual([0, 0, 0, 0, 0, 0]);
    expect(boundingDiagonal(new Float32Array([0, 0, 0, 3, 4, 12]))).toBe(13);
  });
});
