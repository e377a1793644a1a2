export function faceNormals(positions, cells) {
  const out = new Float32Array(cells.length);
  const P = positions;
  for (let c = 0; c < cells.length; c += 3) {
    const i0 = 3 * cells[c], i1 = 3 * cells[c + 1], i2 = 3 * cells[c + 2];
    const ax = P[i2] - P[i1], ay = P[i2 + 1] - P[i1 + 1], az = P[i2 + 2] - P[i1 + 2];
    const bx = P[i0] - P[i1], by = P[i0 + 1] - P[i1 + 1], bz = P[i0 + 2] - P[i1 + 2];
    const nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
    const len = Math.hypot(nx, ny, nz);
    const s = len > 0 ? 1 / len : 0;
    out[c] = nx * s; out[c + 1] = ny * s; out[c + 2] = nz * s;
  }
  return out;
}
