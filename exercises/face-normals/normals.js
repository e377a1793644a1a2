// Face and vertex normals (lecture: "Calculating Face Normals", "Interpolated Shading"), the
// lab's exercise version: a self-contained ES module. A mesh is plain data: `positions` holds
// x, y, z of each vertex (a Float32Array), `cells` three vertex indices per triangle, listed
// counter-clockwise seen from outside (a Uint32Array).

/**
 * Unit face normals, 3 numbers per triangle: n = (p1 - p0) x (p2 - p0), normalized. A triangle
 * with no area (repeated or collinear corners) has no direction: its normal is (0, 0, 0).
 */
export function faceNormals(positions, cells) {
  const out = new Float32Array(cells.length);
  // ---- YOUR CODE (face-normals): out[3f], out[3f + 1], out[3f + 2] for each triangle f ----
  // TODO: n = (p1 - p0) x (p2 - p0), normalized, for each triangle
  // ---- END OF YOUR CODE (face-normals) ----
  return out;
}

/**
 * Unit vertex normals, 3 numbers per vertex: the normalized sum of the unit normals of the faces
 * around the vertex (the lecture's average; dividing by the count first changes nothing). Faces
 * with no area add nothing; a vertex that no face with an area uses gets (0, 0, 0).
 */
export function vertexNormals(positions, cells) {
  const out = new Float32Array(positions.length);
  // ---- YOUR CODE (vertex-normals): out[3v], out[3v + 1], out[3v + 2] for each vertex v ----
  const fn = faceNormals(positions, cells);
  const sum = new Float64Array(positions.length);
  for (let c = 0; c < cells.length; c += 3) {
    for (let k = 0; k < 3; k++) {
      const o = cells[c + k] * 3;
      sum[o] += fn[c]; sum[o + 1] += fn[c + 1]; sum[o + 2] += fn[c + 2];
    }
  }
  for (let o = 0; o < sum.length; o += 3) {
    const len = Math.hypot(sum[o], sum[o + 1], sum[o + 2]);
    const s = len > 1e-12 ? 1 / len : 0;
    out[o] = sum[o] * s; out[o + 1] = sum[o + 1] * s; out[o + 2] = sum[o + 2] * s;
  }
  // ---- END OF YOUR CODE (vertex-normals) ----
  return out;
}
