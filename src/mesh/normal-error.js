// How far a mesh's vertex normals are from the surface's true normals: the mean and the
// largest angle between normals[v] and normalAt(position v), in degrees. The angle is
// atan2(|a x b|, a . b), which keeps its precision for the small angles that matter here
// (acos of a dot product near 1 loses half its digits).
//
// A vertex whose computed normal is (0, 0, 0) has no angle; it is counted in `missing` and left
// out of the mean, so that a test can require missing === 0 separately.

export function normalError(normals, positions, normalAt) {
  const n = (positions.length / 3) | 0;
  const t = new Float64Array(3);
  let sum = 0, max = 0, worst = -1, count = 0, missing = 0;
  for (let v = 0; v < n; v++) {
    const o = v * 3;
    const ax = normals[o], ay = normals[o + 1], az = normals[o + 2];
    if (ax === 0 && ay === 0 && az === 0) { missing++; continue; }
    normalAt(positions[o], positions[o + 1], positions[o + 2], t);
    const cx = ay * t[2] - az * t[1], cy = az * t[0] - ax * t[2], cz = ax * t[1] - ay * t[0];
    const deg = (Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ax * t[0] + ay * t[1] + az * t[2]) * 180) / Math.PI;
    sum += deg;
    count++;
    if (deg > max || worst < 0) { max = deg; worst = v; }
  }
  return { mean: count ? sum / count : 0, max, worst, count, missing };
}
