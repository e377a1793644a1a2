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
  const P = positions;
  for (let c = 0; c < cells.length; c += 3) {
    const a = cells[c] * 3, b = cells[c + 1] * 3, d = cells[c + 2] * 3;
    const v1x = P[b] - P[a], v1y = P[b + 1] - P[a + 1], v1z = P[b + 2] - P[a + 2];
    const v2x = P[d] - P[a], v2y = P[d + 1] - P[a + 1], v2z = P[d + 2] - P[a + 2];
    const nx = v1y * v2z - v1z * v2y;
    const ny = v1z * v2x - v1x * v2z;
    const nz = v1x * v2y - v1y * v2x;
    const len = Math.hypot(nx, ny, nz);
    const s = len > 0 ? 1 / len : 0;
    out[c] = nx * s; out[c + 1] = ny * s; out[c + 2] = nz * s;
  }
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
  // TODO: sum the unit face normals around each vertex, then normalize
  // ---- END OF YOUR CODE (vertex-normals) ----
  return out;
}
