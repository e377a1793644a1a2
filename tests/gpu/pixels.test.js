// src/gpu/pixels.js: flipRows turns WebGL's bottom-up rows into an image's top-down rows, checked
// on a small image whose every byte is written out by hand.
import { describe, it, expect } from 'vitest';
import { flipRows, readImage } from '../../src/gpu/pixels.js';

// 2 x 3 RGBA, row r holding bytes 10r + (0..7).
const raw = Uint8Array.from({ length: 24 }, (_, k) => 10 * Math.floor(k / 8) + (k % 8));

describe('flipRows', () => {
  it('puts the last row first and keeps each row as it was', () => {
    expect(Array.from(flipRows(raw, 2, 3))).toEqual([
      20, 21, 22, 23, 24, 25, 26, 27,
      10, 11, 12, 13, 14, 15, 16, 17,
      0, 1, 2, 3, 4, 5, 6, 7,
    ]);
  });

  it('twice is the identity, and it writes into `out`', () => {
    const out = new Uint8Array(24);
    expect(flipRows(raw, 2, 3, out)).toBe(out);
    expect(Array.from(flipRows(out, 2, 3))).toEqual(Array.from(raw));
  });
});

describe('readImage', () => {
  it('reads the whole drawing buffer bottom-up and returns it top-down', () => {
    // A stand-in context whose readPixels fills rows bottom-up, as WebGL does.
    const gl = {
      drawingBufferWidth: 2, drawingBufferHeight: 3, RGBA: 1, UNSIGNED_BYTE: 2,
      readPixels(x, y, w, h, format, type, out) {
        expect([x, y, w, h, format, type]).toEqual([0, 0, 2, 3, 1, 2]);
        out.set(raw);
      },
    };
    const image = readImage(gl);
    expect([image.width, image.height]).toEqual([2, 3]);
    expect(Array.from(image.data.subarray(0, 8))).toEqual([20, 21, 22, 23, 24, 25, 26, 27]);
  });
});
