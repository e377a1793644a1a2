export function faceNormals(positions, cells) {
  const out = new Float32Array(cells.length);
  const P = positions;
  for (let c = 0; c < cells.length; c += 3) {
    const a = cells[c] * 3, b = cells[c + 1] * 3, d = cells[c + 2] * 3;
    const v1x = P[b] - P[a], v1y = P[b + 1] - P[a + 1], v1z = P[b + 2] - P[a + 2];
    const v2x = P[d] - P[a], v2y = P[d + 1] - P[a + 1], v2z = P[d + 2] - P[a + 2];
    out[c] = v1y * v2z - v1z * v2y; out[c + 1] = v1z * v2x - v1x * v2z; out[c + 2] = v1x * v2y - v1y * v2x;
  }
  return out;
}
