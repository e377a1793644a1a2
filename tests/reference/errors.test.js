// The error measures and the heat map (src/reference/errors.js) on small images whose answers
// are counted by hand.
import { describe, it, expect } from 'vitest';
import { errorMeasures, pixelDelta, silhouetteMask, heatMap, peakBrightness } from '../../src/reference/errors.js';

// A w x h image from per-pixel grey levels (or [r, g, b]) and an optional coverage.
function image(w, h, levels, coverage) {
  const data = new Uint8Array(w * h * 4);
  levels.forEach((l, k) => {
    const [r, g, b] = Array.isArray(l) ? l : [l, l, l];
    data.set([r, g, b, 255], k * 4);
  });
  return { width: w, height: h, data, coverage: coverage && Uint8Array.from(coverage) };
}

describe('pixelDelta', () => {
  it('is the largest channel difference, in 8-bit units', () => {
    const a = image(2, 1, [[10, 20, 30], [0, 0, 0]]);
    const b = image(2, 1, [[13, 20, 25], [0, 0, 255]]);
    expect(Array.from(pixelDelta(a, b))).toEqual([5, 255]);
  });
});

describe('silhouetteMask', () => {
  it('marks pixels whose 3x3 neighbourhood mixes covered and uncovered', () => {
    // A 5x5 image with the centre 3x3 covered: only the very centre has a pure neighbourhood
    // among the covered; the outer ring's corners touch only the ring and one covered pixel.
    const cov = [
      0, 0, 0, 0, 0,
      0, 1, 1, 1, 0,
      0, 1, 1, 1, 0,
      0, 1, 1, 1, 0,
      0, 0, 0, 0, 0,
    ];
    const mask = silhouetteMask(Uint8Array.from(cov), 5, 5);
    expect(Array.from(mask)).toEqual([
      1, 1, 1, 1, 1,
      1, 1, 1, 1, 1,
      1, 1, 0, 1, 1,
      1, 1, 1, 1, 1,
      1, 1, 1, 1, 1,
    ]);
  });
});

describe('errorMeasures', () => {
  // 12 x 12, the reference covers the 8 x 8 block at (2..9, 2..9): 36 interior pixels (3..8)
  // and 28 covered silhouette pixels, plus the ring just outside.
  const W = 12, H = 12;
  const cov = Array.from({ length: W * H }, (_, k) => { const x = k % W, y = Math.floor(k / W); return x >= 2 && x <= 9 && y >= 2 && y <= 9 ? 1 : 0; });
  const ref = image(W, H, cov.map((c) => (c ? 100 : 0)), cov);

  it('counts the interior and the silhouette apart, with max, mean and the 99th percentile', () => {
    // Interior errors: 35 pixels off by 1 and one by 40. Silhouette: one covered pixel off by 7,
    // and one pixel outside the reference drawn by `actual` (off by 50).
    const levels = cov.map((c) => (c ? 100 : 0));
    const interior = [];
    for (let y = 3; y <= 8; y++) for (let x = 3; x <= 8; x++) interior.push(y * W + x);
    interior.forEach((k, j) => { levels[k] = j === 0 ? 140 : 101; });
    levels[2 * W + 5] = 107;  // on the covered silhouette
    levels[1 * W + 5] = 50;   // just outside: the actual image covers it, the reference not
    const e = errorMeasures(image(W, H, levels), ref);
    expect(e.interior.pixels).toBe(36);
    expect(e.interior.max).toBe(40);
    expect(e.interior.mean).toBeCloseTo((35 + 40) / 36, 12);
    // Nearest rank: ceil(0.99 * 36) = 36th smallest, the 40. With 100 or more pixels, one
    // outlier no longer reaches the 99th percentile (see below).
    expect(e.interior.p99).toBe(40);
    expect(e.silhouette.pixels).toBe(28 + 1);
    expect(e.silhouette.max).toBe(50);
    expect(e.silhouette.mean).toBeCloseTo((7 + 50) / 29, 12);
  });

  it('counts a pixel only one image covers as silhouette: a GPU image covers what is not background', () => {
    // The actual image leaves a pixel deep inside the reference's block as background (a coarse
    // polygon falling short of the true outline by more than a pixel): coverage error, not shading.
    const levels = cov.map((c) => (c ? 100 : 0));
    levels[5 * W + 5] = 0;
    const withBg = { ...ref, background: [0, 0, 0] };
    const e = errorMeasures(image(W, H, levels), withBg);
    expect(e.interior.pixels).toBe(35);
    expect(e.interior.max).toBe(0);
    expect(e.silhouette.pixels).toBe(29);
    expect(e.silhouette.max).toBe(100);
    // With its own coverage, actual says so itself.
    const own = image(W, H, levels, cov.map((c, k) => (k === 5 * W + 5 ? 0 : c)));
    expect(errorMeasures(own, ref).interior.pixels).toBe(35);
  });

  it('puts the 99th percentile below a lone outlier once there are more than 100 pixels', () => {
    // 30 x 30, all covered (so no silhouette): 899 pixels off by 2, one by 190.
    const w = 30, h = 30;
    const c = Array.from({ length: w * h }, () => 1);
    const r = image(w, h, c.map(() => 10), c);
    const levels = c.map(() => 12);
    levels[465] = 200;
    const e = errorMeasures(image(w, h, levels), r);
    expect(e.interior.pixels).toBe(900); // no uncovered pixel anywhere: no silhouette
    expect(e.interior.max).toBe(190);
    expect(e.interior.p99).toBe(2);
  });

  it('gives the peak ratio of the brightest covered pixels', () => {
    const levels = cov.map((c) => (c ? 100 : 0));
    const refLevels = [...levels];
    refLevels[5 * W + 5] = 200;
    levels[5 * W + 6] = [150, 150, 0]; // brightness (150 + 150 + 0) / 3 = 100: no brighter
    levels[6 * W + 6] = 120;
    const e = errorMeasures(image(W, H, levels), image(W, H, refLevels, cov));
    expect(e.peak.reference).toBe(200);
    expect(e.peak.actual).toBe(120);
    expect(e.peak.ratio).toBeCloseTo(0.6, 12);
    expect(peakBrightness(image(1, 1, [[30, 60, 90]]), [1])).toBe(60);
  });
});

describe('heatMap', () => {
  it('is all zero for an image against itself', () => {
    const a = image(4, 3, [0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 255], Array(12).fill(1));
    const h = heatMap(a, a);
    expect(h.delta.every((d) => d === 0)).toBe(true);
    for (let k = 0; k < 12; k++) expect([h.data[k * 4], h.data[k * 4 + 1], h.data[k * 4 + 2]]).toEqual([0, 0, 0]);
    expect(h.scale).toBe(1);
    expect([h.width, h.height]).toEqual([4, 3]);
  });

  it('runs from black through red and yellow to white at the scale, and saturates above it', () => {
    const ref = image(5, 1, [0, 0, 0, 0, 0]);
    const act = image(5, 1, [0, 10, 20, 30, 60]);
    const h = heatMap(act, ref, { scale: 30 });
    const px = (k) => Array.from(h.data.subarray(k * 4, k * 4 + 4));
    expect(px(0)).toEqual([0, 0, 0, 255]);
    expect(px(1)).toEqual([255, 0, 0, 255]);     // a third of the scale: full red
    expect(px(2)).toEqual([255, 255, 0, 255]);   // two thirds: yellow
    expect(px(3)).toEqual([255, 255, 255, 255]); // the scale: white
    expect(px(4)).toEqual([255, 255, 255, 255]);
    expect(heatMap(act, ref).scale).toBe(60);    // default: the largest difference
  });
});
