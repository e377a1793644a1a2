export function vertexNormals(positions, cells) {
  const out = new Float32Array(positions.length);
  const fn = faceNormals(positions, cells);
  const sum = new Float64Array(positions.length);
  const count = new Float64Array(positions.length / 3);
  for (let c = 0; c < cells.length; c += 3) {
    for (let k = 0; k < 3; k++) {
      const o = cells[c + k] * 3;
      sum[o] += fn[c]; sum[o + 1] += fn[c + 1]; sum[o + 2] += fn[c + 2];
      count[cells[c + k]]++;
    }
  }
  for (let o = 0; o < sum.length; o += 3) {
    const s = count[o / 3] > 0 ? 1 / count[o / 3] : 0;
    out[o] = sum[o] * s; out[o + 1] = sum[o + 1] * s; out[o + 2] = sum[o + 2] * s;
  }
  return out;
}
