export function faceNormals(positions, cells) {
  const out = new Float32Array(cells.length);
  for (let f = 0; f * 3 < cells.length; f++) {
    const [a, b, c] = [cells[3 * f], cells[3 * f + 1], cells[3 * f + 2]];
    const p = (k, j) => positions[3 * k + j];
    const e1 = [0, 1, 2].map((j) => p(b, j) - p(a, j));
    const e2 = [0, 1, 2].map((j) => p(c, j) - p(a, j));
    const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    const len = Math.hypot(...n);
    out.set(len > 0 ? n.map((x) => x / len) : [0, 0, 0], 3 * f);
  }
  return out;
}
