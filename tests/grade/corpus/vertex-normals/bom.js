  const fn = faceNormals(positions, cells);
  const sum = new Float64Array(positions.length);
  for (let c = 0; c < cells.length; c += 3) {
    for (let k = 0; k < 3; k++) {
      const o = cells[c + k] * 3;
      sum[o] += fn[c]; sum[o + 1] += fn[c + 1]; sum[o + 2] += fn[c + 2];
    }
  }
  for (let o = 0; o < sum.length; o += 3) {
    const len = Math.hypot(sum[o], sum[o + 1], sum[o + 2]);
    const s = len > 1e-12 ? 1 / len : 0;
    out[o] = sum[o] * s; out[o + 1] = sum[o + 1] * s; out[o + 2] = sum[o + 2] * s;
  }
