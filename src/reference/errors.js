// How far an image is from a reference, in 8-bit units (1 = one step of 1/255), over the pixels
// the reference's surface covers, with the silhouette counted apart (there coverage itself
// differs, and a pixel jumping to background says nothing about shading). The measures (Δ,
// covered, silhouette, interior, max/mean/p99, peak ratio) are defined in docs/accuracy.md, §3.

/** Δ per pixel (Uint8Array, row 0 at the top) between two RGBA images of one size. */
export function pixelDelta(a, b) {
  if (a.width !== b.width || a.height !== b.height) throw new RangeError(`pixelDelta: ${a.width}x${a.height} against ${b.width}x${b.height}`);
  const n = a.width * a.height;
  const out = new Uint8Array(n);
  const A = a.data, B = b.data;
  for (let k = 0; k < n; k++) {
    const o = k * 4;
    out[k] = Math.max(Math.abs(A[o] - B[o]), Math.abs(A[o + 1] - B[o + 1]), Math.abs(A[o + 2] - B[o + 2]));
  }
  return out;
}

/** 1 where the 3x3 neighbourhood of a pixel mixes covered and uncovered (coverage: 0/1). */
export function silhouetteMask(coverage, width, height) {
  const out = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const c = coverage[y * width + x];
      let mixed = false;
      for (let dy = -1; dy <= 1 && !mixed; dy++) {
        const yy = y + dy;
        if (yy < 0 || yy >= height) continue;
        for (let dx = -1; dx <= 1 && !mixed; dx++) {
          const xx = x + dx;
          if (xx < 0 || xx >= width) continue;
          mixed = coverage[yy * width + xx] !== c;
        }
      }
      out[y * width + x] = mixed ? 1 : 0;
    }
  }
  return out;
}

// max, mean and nearest-rank p99 of the integer values of `delta` where `mask` is set.
function summarize(delta, mask) {
  const hist = new Float64Array(256);
  let count = 0, sum = 0, max = 0;
  for (let k = 0; k < delta.length; k++) {
    if (!mask[k]) continue;
    const d = delta[k];
    hist[d]++; count++; sum += d;
    if (d > max) max = d;
  }
  let p99 = 0;
  if (count) {
    const rank = Math.ceil(0.99 * count);
    for (let acc = 0, d = 0; d < 256; d++) { acc += hist[d]; if (acc >= rank) { p99 = d; break; } }
  }
  return { pixels: count, max, mean: count ? sum / count : 0, p99 };
}

/** The brightest pixel where `mask` is set: max of (R + G + B) / 3, in 8-bit units. */
export function peakBrightness(image, mask) {
  let peak = 0;
  const D = image.data;
  for (let k = 0; k < mask.length; k++) {
    if (!mask[k]) continue;
    const b = (D[k * 4] + D[k * 4 + 1] + D[k * 4 + 2]) / 3;
    if (b > peak) peak = b;
  }
  return peak;
}

/**
 * The error measures of `actual` against `reference` (both { width, height, data }; the
 * reference's `coverage` says where its surface is, its `background` what an uncovered pixel
 * holds; `coverage` for `actual` is optional).
 * Returns { interior: { pixels, max, mean, p99 }, silhouette: { ... }, peak: { actual,
 * reference, ratio } }.
 */
export function errorMeasures(actual, reference, { coverage = reference.coverage } = {}) {
  if (!coverage) throw new Error('errorMeasures: the reference has no coverage');
  const { width, height } = reference;
  const delta = pixelDelta(actual, reference);
  const edge = silhouetteMask(coverage, width, height);
  const n = width * height;
  const bg = reference.background;
  const D = actual.data;
  const actualCovers = actual.coverage
    ? (k) => actual.coverage[k] === 1
    : bg
      ? (k) => Math.abs(D[k * 4] - bg[0]) > 1 || Math.abs(D[k * 4 + 1] - bg[1]) > 1 || Math.abs(D[k * 4 + 2] - bg[2]) > 1
      : (k) => coverage[k] === 1 || (edge[k] === 1 && delta[k] > 0); // no way to tell: trust the reference
  const interior = new Uint8Array(n), silhouette = new Uint8Array(n);
  for (let k = 0; k < n; k++) {
    const r = coverage[k] === 1, a = actualCovers(k);
    if (!r && !a) continue;
    if (edge[k] || r !== a) silhouette[k] = 1;
    else interior[k] = 1;
  }
  const peakActual = peakBrightness(actual, coverage);
  const peakReference = peakBrightness(reference, coverage);
  return {
    interior: summarize(delta, interior),
    silhouette: summarize(delta, silhouette),
    peak: { actual: peakActual, reference: peakReference, ratio: peakReference > 0 ? peakActual / peakReference : NaN },
  };
}

// The heat map's colours: black (0), then red, yellow, white (at the scale and above).
function heat(t, out, o) {
  const u = Math.min(Math.max(t, 0), 1) * 3;
  out[o] = Math.round(255 * Math.min(u, 1));
  out[o + 1] = Math.round(255 * Math.min(Math.max(u - 1, 0), 1));
  out[o + 2] = Math.round(255 * Math.min(Math.max(u - 2, 0), 1));
  out[o + 3] = 255;
}

/**
 * The difference heat map of `actual` against `reference`: an image { width, height, data RGBA,
 * row 0 at the top } where a pixel's colour says its Δ, black for 0, through red and yellow to
 * white at `scale` (8-bit units; default: the largest Δ, at least 1). Also returns `scale` and
 * `delta` (the Δ per pixel, Uint8Array). An image against itself is all black, delta all 0.
 */
export function heatMap(actual, reference, { scale } = {}) {
  const delta = pixelDelta(actual, reference);
  let max = 0;
  for (let k = 0; k < delta.length; k++) if (delta[k] > max) max = delta[k];
  const s = scale ?? Math.max(1, max);
  const data = new Uint8Array(delta.length * 4);
  for (let k = 0; k < delta.length; k++) heat(delta[k] / s, data, k * 4);
  return { width: reference.width, height: reference.height, data, scale: s, delta };
}
