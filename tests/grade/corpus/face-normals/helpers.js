export function faceNormals(positions, cells) {
  const out = new Float32Array(cells.length);
  const corner = (v) => [positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]];
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  for (let f = 0; f < cells.length / 3; f++) {
    const p0 = corner(cells[3 * f]), p1 = corner(cells[3 * f + 1]), p2 = corner(cells[3 * f + 2]);
    const n = cross(sub(p1, p0), sub(p2, p0));
    const len = Math.hypot(n[0], n[1], n[2]);
    const s = len > 0 ? 1 / len : 0;
    out[3 * f] = n[0] * s;
    out[3 * f + 1] = n[1] * s;
    out[3 * f + 2] = n[2] * s;
  }
  return out;
}
