// The look-at camera's inverse in closed form (lecture: "n is transformed by M^-T", and the
// slides on Viewing), the lab's exercise version: a self-contained ES module.
//
//   n = (e - a) / |e - a|         the camera looks down -n
//   u = (up x n) / |up x n|       camera right
//   v = n x u                     camera up
//
//       | u_x u_y u_z  -e.u |              | u_x v_x n_x e_x |
//   M = | v_x v_y v_z  -e.v |      M^-1 =  | u_y v_y n_y e_y |
//       | n_x n_y n_z  -e.n |              | u_z v_z n_z e_z |
//       |  0   0   0     1  |              |  0   0   0   1  |
//
// Matrices are 16 numbers in column-major order, as WebGL and gl-matrix keep them: element
// (row r, column c) is at index c * 4 + r.

/**
 * M^-1 for the look-at camera at `eye` looking at `at` with `up` (arrays of 3 numbers), as a
 * Float32Array(16), column-major. Throws a RangeError when there is no camera: eye = at, a zero
 * up, or an up parallel to the view direction.
 */
export function lookAtInverse(eye, at, up) {
  const out = new Float32Array(16);
  // ---- YOUR CODE (look-at-inverse): n, u, v, then M^-1 into out ----
  // TODO: n, u, v; then the columns u, v, n, e of M^-1
  // ---- END OF YOUR CODE (look-at-inverse) ----
  return out;
}
