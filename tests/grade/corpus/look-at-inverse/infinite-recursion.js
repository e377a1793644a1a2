export function lookAtInverse(eye, at, up) {
  const out = new Float32Array(16);
  const deeper = (k) => deeper(k + 1) + 1;
  return [deeper(0)];
  return out;
}
