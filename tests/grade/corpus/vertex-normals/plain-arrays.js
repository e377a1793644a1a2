export function faceNormals(positions, cells) {
  const out = new Float32Array(cells.length);
  for (let c = 0; c < cells.length; c += 3) {
    const a = cells[c] * 3, b = cells[c + 1] * 3, d = cells[c + 2] * 3;
    const ux = positions[b] - positions[a], uy = positions[b + 1] - positions[a + 1], uz = positions[b + 2] - positions[a + 2];
    const wx = positions[d] - positions[a], wy = positions[d + 1] - positions[a + 1], wz = positions[d + 2] - positions[a + 2];
    const nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    const len = Math.hypot(nx, ny, nz);
    const s = len > 0 ? 1 / len : 0;
    out[c] = nx * s; out[c + 1] = ny * s; out[c + 2] = nz * s;
  }
  return out;
}

export function vertexNormals(positions, cells) {
  const out = new Float32Array(positions.length);
  const fn = faceNormals(positions, cells);
  const n = positions.length / 3;
  const sums = Array.from({ length: n }, () => [0, 0, 0]);
  for (let f = 0; f < cells.length / 3; f++) {
    for (let j = 0; j < 3; j++) {
      const s = sums[cells[3 * f + j]];
      s[0] += fn[3 * f]; s[1] += fn[3 * f + 1]; s[2] += fn[3 * f + 2];
    }
  }
  sums.forEach(([x, y, z], v) => {
    const len = Math.sqrt(x * x + y * y + z * z);
    out[3 * v] = len > 1e-12 ? x / len : 0;
    out[3 * v + 1] = len > 1e-12 ? y / len : 0;
    out[3 * v + 2] = len > 1e-12 ? z / len : 0;
  });
  return out;
}
