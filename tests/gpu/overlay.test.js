// src/gpu/overlay.js in headless-gl: segments given in world space land where the scene's own
// camera puts them (worked out by hand for an orthographic view down -z onto [-1, 1]^2), in
// their own colour, over whatever was drawn; with no segments it draws nothing.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { createHeadlessContext, destroyHeadless, readImage } from '../../src/headless/headless-gl.js';
import { createOverlay } from '../../src/gpu/overlay.js';

const W = 9, H = 9; // odd: NDC 0 is a pixel centre (column and row 4)
const scene = { camera: { eye: [0, 0, 2], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'orthographic', left: -1, right: 1, bottom: -1, top: 1, near: 0.1, far: 10 } } };

let gl, overlay;
beforeAll(() => { gl = createHeadlessContext(W, H); overlay = createOverlay(gl); });
afterAll(() => { overlay.dispose(); destroyHeadless(gl); });

function clear() {
  gl.viewport(0, 0, W, H);
  gl.clearColor(0, 0, 0, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
}
const pixel = (image, x, y) => Array.from(image.data.subarray((y * W + x) * 4, (y * W + x) * 4 + 3));

describe('createOverlay', () => {
  it('draws nothing before it has markers', () => {
    clear();
    overlay.draw(scene, { width: W, height: H });
    expect(readImage(gl).data.every((v, k) => v === (k % 4 === 3 ? 255 : 0))).toBe(true);
  });

  it('draws each segment through the scene camera, in its colour', () => {
    // A green horizontal line along y = 0 (the middle row), a red vertical one at x = 0.5 in its
    // upper half: window x = (0.5 + 1) / 2 * 9 = 6.75, inside column 6.
    overlay.setMarkers({
      positions: new Float32Array([-1, 0, 0, 1, 0, 0, 0.5, 0.2, 0, 0.5, 0.9, 0]),
      colors: new Float32Array([0, 1, 0, 0, 1, 0, 1, 0, 0, 1, 0, 0]),
      count: 4,
    });
    clear();
    overlay.draw(scene, { width: W, height: H });
    const image = readImage(gl);
    for (const x of [1, 2, 4, 7]) expect(pixel(image, x, 4), `row 4, column ${x}`).toEqual([0, 255, 0]);
    expect(pixel(image, 6, 2)).toEqual([255, 0, 0]); // row 2: y = 1 - 2.5 / 9 * 2 = 0.44
    expect(pixel(image, 6, 6)).toEqual([0, 0, 0]); // below y = 0.2: no red
    expect(pixel(image, 4, 0)).toEqual([0, 0, 0]);
    expect(pixel(image, 4, 8)).toEqual([0, 0, 0]);
  });
});
