export function lookAtInverse(eye, at, up) {
  const out = new Float32Array(16);
  return out;
}
