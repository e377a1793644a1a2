// src/gpu/float-target.js's plain-array half: float RGBA to 8 bits the way a GPU converts to a
// normalized format (clamp to [0, 1], times 255, round to nearest), rows flipped to top-down,
// non-finite pixels counted; and coverage from two drawings on different backgrounds.
// (floatTargets needs OES_texture_float: tested through tests/grade's GLSL workers.)
import { describe, it, expect } from 'vitest';
import { floatToImage, otherBackground, addCoverage } from '../../src/gpu/float-target.js';

describe('floatToImage', () => {
  it('clamps, scales by 255 and rounds to nearest; alpha is opaque; rows come out top-down', () => {
    // 2 x 2, row 0 (bottom) then row 1 (top).
    const px = new Float32Array([
      0.5, 1.5, -1, 0.2, /**/ 0.002, 0.998, 1, 0,
      0, 0, 0, 1, /**/ 1, 1, 1, 1,
    ]);
    const image = floatToImage(px, 2, 2);
    // 0.5 * 255 = 127.5 -> 128; 0.002 * 255 = 0.51 -> 1; 0.998 * 255 = 254.49 -> 254.
    expect(Array.from(image.data)).toEqual([
      0, 0, 0, 255, 255, 255, 255, 255,
      128, 255, 0, 255, 1, 254, 255, 255,
    ]);
    expect(image.nonFinite).toBe(0);
    expect(image.firstNonFinite).toBeNull();
  });

  it('counts pixels with a NaN or infinite channel and names the first, top-down', () => {
    const px = new Float32Array(3 * 2 * 4).fill(0.25);
    px[(0 * 3 + 2) * 4 + 1] = NaN; // bottom row, x = 2
    px[(1 * 3 + 1) * 4 + 0] = Infinity; // top row, x = 1
    px[(1 * 3 + 1) * 4 + 2] = -Infinity; // same pixel: counted once
    const image = floatToImage(px, 3, 2);
    expect(image.nonFinite).toBe(2);
    expect(image.firstNonFinite).toEqual([1, 0]);
    expect(image.data[(0 * 3 + 1) * 4]).toBe(255); // +Infinity clamps to 1
  });
});

describe('otherBackground and addCoverage', () => {
  it('the other background differs from the first by 0.4 in every channel', () => {
    const other = otherBackground([0, 0.5, 1]);
    [0.4, 0.1, 0.6].forEach((w, k) => expect(other[k]).toBeCloseTo(w, 12));
  });

  it('marks as covered the pixels equal in both drawings, and gives the background in 8 bits', () => {
    const a = { width: 3, height: 1, data: Uint8Array.from([9, 9, 9, 255, 0, 0, 0, 255, 5, 6, 7, 255]) };
    const b = { width: 3, height: 1, data: Uint8Array.from([9, 9, 9, 255, 102, 102, 102, 255, 5, 6, 8, 255]) };
    expect(addCoverage(a, b, [0, 0.5, 2])).toBe(a);
    expect(Array.from(a.coverage)).toEqual([1, 0, 0]);
    expect(a.background).toEqual([0, 128, 255]);
  });
});
