import { describe, it, expect } from 'vitest';
import { differenceHeatmap } from '../../src/app/heatmap.js';

const img = (w, h, f) => {
  const data = new Uint8Array(w * h * 4);
  for (let i = 0; i < w * h; i++) { const [r, g, b] = f(i); data.set([r, g, b, 255], i * 4); }
  return { width: w, height: h, data };
};

describe('differenceHeatmap', () => {
  it('is all black, with max 0, for an image against itself', () => {
    const a = img(16, 8, (i) => [i % 256, (3 * i) % 256, 7]);
    const h = differenceHeatmap(a, a);
    expect(h.max).toBe(0);
    expect(h.differing).toBe(0);
    for (let i = 0; i < h.image.data.length; i += 4) expect([...h.image.data.subarray(i, i + 3)]).toEqual([0, 0, 0]);
  });

  it('takes the largest channel difference and scales it to the colour ramp', () => {
    const a = img(2, 1, () => [10, 10, 10]);
    const b = img(2, 1, (i) => (i === 0 ? [10, 40, 12] : [10, 10, 10]));
    const h = differenceHeatmap(a, b, { scale: 30 });
    expect(h.max).toBe(30);
    expect(h.differing).toBe(1);
    expect(h.mean).toBe(15);
    expect([...h.image.data.subarray(0, 3)]).toEqual([255, 255, 255]); // at the scale: white
    expect([...h.image.data.subarray(4, 7)]).toEqual([0, 0, 0]);
  });

  it('ramps black, red, yellow, white over the scale', () => {
    const a = img(4, 1, () => [0, 0, 0]);
    const b = img(4, 1, (i) => [[0, 0, 0], [10, 0, 0], [20, 0, 0], [30, 0, 0]][i]);
    const h = differenceHeatmap(a, b, { scale: 30 });
    const px = (k) => [...h.image.data.subarray(k * 4, k * 4 + 3)];
    expect([px(0), px(1), px(2), px(3)]).toEqual([[0, 0, 0], [255, 0, 0], [255, 255, 0], [255, 255, 255]]);
  });
});
