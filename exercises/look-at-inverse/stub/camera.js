/**
 * M^-1 for the look-at camera at `eye` looking at `at` with `up` (arrays of 3 numbers), as a
 * Float32Array(16), column-major. Throws a RangeError when there is no camera: eye = at, a zero
 * up, or an up parallel to the view direction.
 */
export function lookAtInverse(eye, at, up, out = new Float32Array(16)) {
  // TODO: n, u, v; then the columns u, v, n, e of M^-1
  return out;
}
