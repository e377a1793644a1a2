export function faceNormals(positions, cells) {
  const out = new Float32Array(cells.length);
  return out;
}
