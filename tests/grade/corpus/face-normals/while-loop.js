export function faceNormals(positions, cells) {
  const out = new Float32Array(cells.length);
  var c = 0;
  while (c < cells.length) {
    var a = cells[c] * 3, b = cells[c + 1] * 3, d = cells[c + 2] * 3;
    var x1 = positions[b] - positions[a], y1 = positions[b + 1] - positions[a + 1], z1 = positions[b + 2] - positions[a + 2];
    var x2 = positions[d] - positions[a], y2 = positions[d + 1] - positions[a + 1], z2 = positions[d + 2] - positions[a + 2];
    var nx = y1 * z2 - z1 * y2, ny = z1 * x2 - x1 * z2, nz = x1 * y2 - y1 * x2;
    var l = Math.hypot(nx, ny, nz) || 1;
    out[c] = nx / l; out[c + 1] = ny / l; out[c + 2] = nz / l;
    c += 3;
  }
  return out;
}
