// The reference's image buffers: the background and a written pixel as 8-bit bytes worked out
// by hand (round(255 c), alpha 255), the float colour kept, coverage set only where written.
import { describe, it, expect } from 'vitest';
import { blankImage, putPixel } from '../../src/reference/reference-image.js';

describe('blankImage', () => {
  it('clears every pixel to the background, clamped and rounded to bytes, uncovered', () => {
    const img = blankImage(3, 2, [1, 0.5, 0.2]);
    expect(img.width).toBe(3); expect(img.height).toBe(2);
    expect(img.background).toEqual([255, 128, 51]); // 127.5 rounds up; 51 = 0.2 * 255
    for (let k = 0; k < 6; k++) expect(Array.from(img.data.subarray(4 * k, 4 * k + 4))).toEqual([255, 128, 51, 255]);
    expect(Array.from(img.color.subarray(9, 12))).toEqual([1, 0.5, 0.2]);
    expect(img.coverage.every((x) => x === 0)).toBe(true);
  });
  it('clamps an out-of-range background for the bytes', () => {
    expect(blankImage(1, 1, [2, -1, 0]).background).toEqual([255, 0, 0]);
  });
});

describe('putPixel', () => {
  it('writes one pixel, row-major from the top, and marks it covered', () => {
    const img = blankImage(3, 2);
    putPixel(img, 1 * 3 + 2, [0.25, 1, 0.002]); // (x 2, y 1)
    expect(Array.from(img.data.subarray(20, 24))).toEqual([64, 255, 1, 255]); // 63.75, 255, 0.51
    expect(Array.from(img.color.subarray(15, 18))).toEqual([0.25, 1, 0.002]);
    expect(Array.from(img.coverage)).toEqual([0, 0, 0, 0, 0, 1]);
    expect(Array.from(img.data.subarray(0, 4))).toEqual([0, 0, 0, 255]);
  });
});
