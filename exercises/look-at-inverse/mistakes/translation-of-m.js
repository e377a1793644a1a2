export function lookAtInverse(eye, at, up, out = new Float32Array(16)) {
  let nx = eye[0] - at[0], ny = eye[1] - at[1], nz = eye[2] - at[2];
  const nl = Math.hypot(nx, ny, nz);
  if (!(nl > 1e-12)) throw new RangeError('eye = at');
  nx /= nl; ny /= nl; nz /= nl;
  let ux = up[1] * nz - up[2] * ny, uy = up[2] * nx - up[0] * nz, uz = up[0] * ny - up[1] * nx;
  const ul = Math.hypot(ux, uy, uz);
  if (!(ul > 1e-6 * Math.hypot(up[0], up[1], up[2]))) throw new RangeError('up parallel');
  ux /= ul; uy /= ul; uz /= ul;
  const vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
  out.set([ux, uy, uz, 0, vx, vy, vz, 0, nx, ny, nz, 0, -(eye[0] * ux + eye[1] * uy + eye[2] * uz), -(eye[0] * vx + eye[1] * vy + eye[2] * vz), -(eye[0] * nx + eye[1] * ny + eye[2] * nz), 1]);
  return out;
}
