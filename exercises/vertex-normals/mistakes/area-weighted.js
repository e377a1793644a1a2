export function vertexNormals(positions, cells) {
  const out = new Float32Array(positions.length);
  const P = positions;
  const sum = new Float64Array(positions.length);
  for (let c = 0; c < cells.length; c += 3) {
    const a = cells[c] * 3, b = cells[c + 1] * 3, d = cells[c + 2] * 3;
    const v1x = P[b] - P[a], v1y = P[b + 1] - P[a + 1], v1z = P[b + 2] - P[a + 2];
    const v2x = P[d] - P[a], v2y = P[d + 1] - P[a + 1], v2z = P[d + 2] - P[a + 2];
    const nx = v1y * v2z - v1z * v2y, ny = v1z * v2x - v1x * v2z, nz = v1x * v2y - v1y * v2x;
    for (const o of [a, b, d]) { sum[o] += nx; sum[o + 1] += ny; sum[o + 2] += nz; }
  }
  for (let o = 0; o < sum.length; o += 3) {
    const len = Math.hypot(sum[o], sum[o + 1], sum[o + 2]);
    const s = len > 1e-12 ? 1 / len : 0;
    out[o] = sum[o] * s; out[o + 1] = sum[o + 1] * s; out[o + 2] = sum[o + 2] * s;
  }
  return out;
}
