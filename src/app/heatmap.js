// A difference heat map between two images of the same size: |A - B| per pixel (the largest of
// the three channels, in 8-bit units), coloured black -> red -> yellow -> white over 0..scale.
// Pure: returns { image, max, mean, differing } with image RGBA, row 0 at the top.

export function heatColor(out, t) {
  const x = Math.min(1, Math.max(0, t));
  out[0] = Math.round(255 * Math.min(1, 3 * x));
  out[1] = Math.round(255 * Math.min(1, Math.max(0, 3 * x - 1)));
  out[2] = Math.round(255 * Math.max(0, 3 * x - 2));
  return out;
}

export function differenceHeatmap(a, b, { scale = null } = {}) {
  if (a.width !== b.width || a.height !== b.height) throw new Error('differenceHeatmap: the images differ in size');
  const n = a.width * a.height;
  const delta = new Uint8Array(n);
  let max = 0, sum = 0, differing = 0;
  for (let i = 0; i < n; i++) {
    const o = i * 4;
    const d = Math.max(Math.abs(a.data[o] - b.data[o]), Math.abs(a.data[o + 1] - b.data[o + 1]), Math.abs(a.data[o + 2] - b.data[o + 2]));
    delta[i] = d;
    if (d > max) max = d;
    if (d > 0) differing++;
    sum += d;
  }
  const s = scale ?? Math.max(1, max);
  const data = new Uint8ClampedArray(n * 4);
  const c = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    heatColor(c, delta[i] / s);
    data[i * 4] = c[0]; data[i * 4 + 1] = c[1]; data[i * 4 + 2] = c[2]; data[i * 4 + 3] = 255;
  }
  return { image: { width: a.width, height: a.height, data }, max, mean: sum / n, differing, scale: s };
}
