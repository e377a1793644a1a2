// The axis-aligned bounding box of a position array, its diagonal and the sphere about its
// centre. The diagonal is the one length every
// tolerance in the mesh code is measured against (welding, normal-line lengths), so that a
// model behaves the same in millimetres or in kilometres. Non-finite coordinates (NaN) are
// skipped: a comparison with NaN is false, so it never becomes a bound.

/** [minX, minY, minZ, maxX, maxY, maxZ]; all zeros when there are no vertices. */
export function boundingBox(positions, out = new Float64Array(6)) {
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  for (let i = 0; i < positions.length; i += 3) {
    const x = positions[i], y = positions[i + 1], z = positions[i + 2];
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
    if (z < z0) z0 = z;
    if (z > z1) z1 = z;
  }
  if (!(x0 <= x1)) { x0 = 0; x1 = 0; }
  if (!(y0 <= y1)) { y0 = 0; y1 = 0; }
  if (!(z0 <= z1)) { z0 = 0; z1 = 0; }
  out[0] = x0; out[1] = y0; out[2] = z0; out[3] = x1; out[4] = y1; out[5] = z1;
  return out;
}

/** Length of the bounding box's diagonal (0 for an empty mesh or a single point). */
export function boundingDiagonal(positions) {
  const b = boundingBox(positions);
  return Math.hypot(b[3] - b[0], b[4] - b[1], b[5] - b[2]);
}

/**
 * The sphere about the bounding box's centre through the farthest vertex: { center: [x, y, z],
 * radius } (radius 0 for no vertices or one point). What framing and fitting a model measure.
 */
export function boundingSphere(positions) {
  const b = boundingBox(positions);
  const c = [(b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2];
  let r2 = 0;
  for (let i = 0; i < positions.length; i += 3) {
    const dx = positions[i] - c[0], dy = positions[i + 1] - c[1], dz = positions[i + 2] - c[2];
    r2 = Math.max(r2, dx * dx + dy * dy + dz * dz);
  }
  return { center: c, radius: Math.sqrt(r2) };
}
