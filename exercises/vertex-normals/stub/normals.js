/**
 * Unit vertex normals, 3 numbers per vertex: the normalized sum of the unit normals of the faces
 * around the vertex (the lecture's average; dividing by the count first changes nothing). Faces
 * with no area add nothing; a vertex that no face with an area uses gets (0, 0, 0).
 */
export function vertexNormals(positions, cells) {
  const out = new Float32Array(positions.length);
  // TODO: sum the unit face normals around each vertex, then normalize
  return out;
}
