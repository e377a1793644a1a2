// src/camera/transform.js against points moved by hand: M = T * Rz * Ry * Rx * S scales first,
// then turns about x, y, z (degrees, right-handed), then translates.
import { describe, it, expect } from 'vitest';
import { modelMatrix } from '../../src/camera/transform.js';

const apply = (M, [x, y, z]) => [0, 1, 2].map((r) => M[r] * x + M[4 + r] * y + M[8 + r] * z + M[12 + r]);
const expectPoint = (got, want) => want.forEach((w, k) => expect(got[k], `coordinate ${k}`).toBeCloseTo(w, 12));
const T = (t = [0, 0, 0], r = [0, 0, 0], s = [1, 1, 1]) => ({ translate: t, rotate: r, scale: s });

describe('modelMatrix', () => {
  it('is the identity for no scale, turn or move', () => {
    expect(Array.from(modelMatrix(T()))).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  });

  it('turns right-handed, in degrees: 90 about z takes x to y, 90 about x takes y to z, 90 about y takes z to x', () => {
    expectPoint(apply(modelMatrix(T(undefined, [0, 0, 90])), [1, 0, 0]), [0, 1, 0]);
    expectPoint(apply(modelMatrix(T(undefined, [90, 0, 0])), [0, 1, 0]), [0, 0, 1]);
    expectPoint(apply(modelMatrix(T(undefined, [0, 90, 0])), [0, 0, 1]), [1, 0, 0]);
  });

  it('scales before it turns, and translates last', () => {
    // (1,0,0) scaled by (2,1,1) -> (2,0,0); 90 about z -> (0,2,0); moved by (1,2,3) -> (1,4,3).
    // Turning first would give (0,1,0) scaled to (0,1,0), moved to (1,3,3).
    expectPoint(apply(modelMatrix(T([1, 2, 3], [0, 0, 90], [2, 1, 1])), [1, 0, 0]), [1, 4, 3]);
  });

  it('turns about x before y before z', () => {
    // (0,1,0): Rx 90 -> (0,0,1), then Ry 90 -> (1,0,0). Ry first would leave (0,1,0), then Rx -> (0,0,1).
    expectPoint(apply(modelMatrix(T(undefined, [90, 90, 0])), [0, 1, 0]), [1, 0, 0]);
    // (1,0,0): Ry 90 -> (0,0,-1), then Rz 90 leaves it: (0,0,-1). Rz first: (0,1,0), Ry leaves it.
    expectPoint(apply(modelMatrix(T(undefined, [0, 90, 90])), [1, 0, 0]), [0, 0, -1]);
  });

  it('writes into `out` and returns it', () => {
    const out = new Float32Array(16).fill(7);
    expect(modelMatrix(T([4, 5, 6]), out)).toBe(out);
    expect(Array.from(out.subarray(12, 16))).toEqual([4, 5, 6, 1]);
  });
});
