export function lookAtInverse(eye, at, up) {
  const out = new Float32Array(16);
  let nx = at[0] - eye[0], ny = at[1] - eye[1], nz = at[2] - eye[2];
  const nl = Math.hypot(nx, ny, nz);
  if (!(nl > 1e-12) || !Number.isFinite(nl)) throw new RangeError('lookAtInverse: eye and at must be distinct finite points');
  nx /= nl; ny /= nl; nz /= nl;
  let ux = up[1] * nz - up[2] * ny, uy = up[2] * nx - up[0] * nz, uz = up[0] * ny - up[1] * nx;
  const ul = Math.hypot(ux, uy, uz);
  if (!(ul > 1e-6 * Math.hypot(up[0], up[1], up[2])) || !(ul > 0)) throw new RangeError('lookAtInverse: up must be non-zero and not parallel to the view direction');
  ux /= ul; uy /= ul; uz /= ul;
  const vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
  out.set([ux, uy, uz, 0, vx, vy, vz, 0, nx, ny, nz, 0, eye[0], eye[1], eye[2], 1]);
  return out;
}
