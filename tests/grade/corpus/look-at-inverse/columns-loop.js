export function lookAtInverse(eye, at, up) {
  const out = new Float32Array(16);
  const len = (a) => Math.hypot(a[0], a[1], a[2]);
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

  const back = [eye[0] - at[0], eye[1] - at[1], eye[2] - at[2]];
  if (!(len(back) > 1e-12) || !Number.isFinite(len(back))) throw new RangeError('eye = at');
  const n = back.map((x) => x / len(back));
  const side = cross(up, n);
  if (!(len(side) > 1e-6 * len(up)) || !(len(side) > 0)) throw new RangeError('bad up');
  const u = side.map((x) => x / len(side));
  const v = cross(n, u);
  const columns = [u, v, n, eye];
  columns.forEach((col, j) => {
    for (let r = 0; r < 3; r++) out[4 * j + r] = col[r];
    out[4 * j + 3] = j === 3 ? 1 : 0;
  });
  return out;
}
