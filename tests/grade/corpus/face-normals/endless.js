export function faceNormals(positions, cells) {
  const out = new Float32Array(cells.length);
  for (;;) { out[0] += 1; }
  return out;
}
