export function lookAtInverse(eye, at, up) {
  const out = new Float32Array(16);
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const norm = (a) => Math.hypot(a[0], a[1], a[2]);
  const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
  const d = sub(eye, at);
  if (!(norm(d) > 1e-12) || !Number.isFinite(norm(d))) throw new RangeError('eye and at must differ');
  const n = scale(d, 1 / norm(d));
  const c = cross(up, n);
  if (!(norm(c) > 1e-6 * norm(up)) || !(norm(c) > 0)) throw new RangeError('up is zero or parallel to n');
  const u = scale(c, 1 / norm(c));
  const v = cross(n, u);
  out.set([...u, 0, ...v, 0, ...n, 0, eye[0], eye[1], eye[2], 1]);
  return out;
}
