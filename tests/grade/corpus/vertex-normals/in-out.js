  const fn = faceNormals(positions, cells);
  const sum = new Float64Array(out.length);
  cells.forEach((v, k) => {
    const f = k - (k % 3);
    sum[3 * v] += fn[f]; sum[3 * v + 1] += fn[f + 1]; sum[3 * v + 2] += fn[f + 2];
  });
  for (let o = 0; o < out.length; o += 3) {
    const len = Math.hypot(sum[o], sum[o + 1], sum[o + 2]);
    if (len > 1e-12) { out[o] = sum[o] / len; out[o + 1] = sum[o + 1] / len; out[o + 2] = sum[o + 2] / len; }
  }
