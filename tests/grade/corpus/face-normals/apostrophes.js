export function faceNormals(positions, cells) {
  const out = new Float32Array(cells.length);
  // A triangle's normal: it's the cross product of two edges, "normalized".
  const P = positions;
  const label = "the student's own loop";
  for (let c = 0; c < cells.length; c += 3) {// each triangle's corners
    const a = cells[c] * 3, b = cells[c + 1] * 3, d = cells[c + 2] * 3;
    const v1 = [P[b] - P[a], P[b + 1] - P[a + 1], P[b + 2] - P[a + 2]];
    const v2 = [P[d] - P[a], P[d + 1] - P[a + 1], P[d + 2] - P[a + 2]];
    const n = [v1[1] * v2[2] - v1[2] * v2[1], v1[2] * v2[0] - v1[0] * v2[2], v1[0] * v2[1] - v1[1] * v2[0]];
    const len = Math.hypot(n[0], n[1], n[2]);
    for (let j = 0; j < 3; j++) out[c + j] = len > 0 ? n[j] / len : 0;
  }
  void label;
  return out;
}
