// src/headless/headless-gl.js: a headless-gl context that clears to a known colour reads back as
// that colour with row 0 at the top; resizing changes the drawing buffer; PNG encoding writes a
// PNG whose header (read here by hand, per the PNG spec) has the image's size, and decodes back.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { createHeadlessContext, resizeHeadless, destroyHeadless, readImage, encodePNG, decodePNG } from '../../src/headless/headless-gl.js';

describe('a headless context', () => {
  let gl;
  beforeAll(() => { gl = createHeadlessContext(4, 2); });
  afterAll(() => destroyHeadless(gl));

  it('has the size asked for, and reads back what was cleared, the bottom row last', () => {
    expect([gl.drawingBufferWidth, gl.drawingBufferHeight]).toEqual([4, 2]);
    gl.disable(gl.SCISSOR_TEST);
    gl.clearColor(0, 0, 1, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    // The bottom row (GL y = 0) red: it must come out as the image's last row.
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(0, 0, 4, 1);
    gl.clearColor(1, 0, 0, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.disable(gl.SCISSOR_TEST);
    const image = readImage(gl);
    expect([image.width, image.height]).toEqual([4, 2]);
    expect(Array.from(image.data.subarray(0, 4))).toEqual([0, 0, 255, 255]);
    expect(Array.from(image.data.subarray(16, 20))).toEqual([255, 0, 0, 255]);
  });

  it('resizes its drawing buffer', () => {
    resizeHeadless(gl, 8, 3);
    expect([gl.drawingBufferWidth, gl.drawingBufferHeight]).toEqual([8, 3]);
  });
});

describe('encodePNG and decodePNG', () => {
  const image = { width: 3, height: 2, data: Uint8Array.from({ length: 24 }, (_, k) => (k * 37) % 256) };

  it('writes a PNG: the 8-byte signature, then IHDR with width and height big-endian', () => {
    const png = encodePNG(image);
    expect(Array.from(png.subarray(0, 8))).toEqual([137, 80, 78, 71, 13, 10, 26, 10]);
    expect(png.toString('latin1', 12, 16)).toBe('IHDR');
    expect(png.readUInt32BE(16)).toBe(3);
    expect(png.readUInt32BE(20)).toBe(2);
  });

  it('decodes back to the same RGBA bytes', () => {
    const back = decodePNG(encodePNG(image));
    expect([back.width, back.height]).toEqual([3, 2]);
    expect(Array.from(back.data)).toEqual(Array.from(image.data));
  });
});
