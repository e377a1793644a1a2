export function lookAtInverse(eye, at, up) {
  const out = new Float32Array(16);
  let nx = eye[0] - at[0], ny = eye[1] - at[1], nz = eye[2] - at[2];
  const nl = Math.hypot(nx, ny, nz);
  nx /= nl; ny /= nl; nz /= nl;
  let ux = up[1] * nz - up[2] * ny, uy = up[2] * nx - up[0] * nz, uz = up[0] * ny - up[1] * nx;
  const ul = Math.hypot(ux, uy, uz);
  ux /= ul; uy /= ul; uz /= ul;
  const vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
  out.set([ux, uy, uz, 0, vx, vy, vz, 0, nx, ny, nz, 0, eye[0], eye[1], eye[2], 1]);
  return out;
}
