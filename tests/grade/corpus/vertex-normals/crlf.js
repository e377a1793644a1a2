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
  for (let c = 0; c < cells.length; c += 3) {
    for (let k = 0; k < 3; k++) {
      const o = cells[c + k] * 3;
      sum[o] += fn[c]; sum[o + 1] += fn[c + 1]; sum[o + 2] += fn[c + 2];
    }
  }
  for (let o = 0; o < sum.length; o += 3) {
    const len = Math.sqrt(sum[o] * sum[o] + sum[o + 1] * sum[o + 1] + sum[o + 2] * sum[o + 2]);
    const s = len > 1e-12 ? 1 / len : 0;
    out[o] = sum[o] * s; out[o + 1] = sum[o + 1] * s; out[o + 2] = sum[o + 2] * s;
  }
  return out;
}
