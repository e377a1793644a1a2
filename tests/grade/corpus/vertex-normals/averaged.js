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
  const sum = new Float64Array(positions.length);
  const count = new Float64Array(positions.length / 3);
  for (let c = 0; c < cells.length; c += 3) {
    for (let k = 0; k < 3; k++) {
      const v = cells[c + k];
      sum[3 * v] += fn[c]; sum[3 * v + 1] += fn[c + 1]; sum[3 * v + 2] += fn[c + 2];
      count[v]++;
    }
  }
  for (let v = 0; v < count.length; v++) {
    const s = count[v] ? 1 / count[v] : 0;
    out[3 * v] = sum[3 * v] * s; out[3 * v + 1] = sum[3 * v + 1] * s; out[3 * v + 2] = sum[3 * v + 2] * s;
  }
  return out;
}
