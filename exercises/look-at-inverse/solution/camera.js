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
  let nx = eye[0] - at[0], ny = eye[1] - at[1], nz = eye[2] - at[2];
  const nl = Math.hypot(nx, ny, nz);
  if (!(nl > 1e-12) || !Number.isFinite(nl)) throw new RangeError('lookAtInverse: eye and at must be distinct finite points');
  nx /= nl; ny /= nl; nz /= nl;
  let ux = up[1] * nz - up[2] * ny, uy = up[2] * nx - up[0] * nz, uz = up[0] * ny - up[1] * nx;
  const ul = Math.hypot(ux, uy, uz);
  if (!(ul > 1e-6 * Math.hypot(up[0], up[1], up[2])) || !(ul > 0)) throw new RangeError('lookAtInverse: up must be non-zero and not parallel to the view direction');
  ux /= ul; uy /= ul; uz /= ul;
  const vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
  // Columns u, v, n, e.
  out[0] = ux; out[1] = uy; out[2] = uz; out[3] = 0;
  out[4] = vx; out[5] = vy; out[6] = vz; out[7] = 0;
  out[8] = nx; out[9] = ny; out[10] = nz; out[11] = 0;
  out[12] = eye[0]; out[13] = eye[1]; out[14] = eye[2]; out[15] = 1;
  // ---- END OF YOUR CODE (look-at-inverse) ----
  return out;
}
