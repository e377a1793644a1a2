// Normals as short line segments, for drawing them over the mesh (gl.LINES): two points per
// segment, 6 floats, from a point on the surface to that point plus `length` times the unit
// normal. Face normals start at the face's centroid, vertex normals at the vertex.
// The default length is 2% of the bounding-box diagonal, so the hairs look the same on a model
// of any size. A zero normal (a degenerate face) gives a zero-length segment, which draws
// nothing: the arrays always have one segment per face or vertex, so index k is element k.
import { faceNormals as computeFaceNormals } from '../mesh/normals.js';
import { boundingDiagonal } from '../mesh/bounds.js';

const DEFAULT_FRACTION = 0.02;

/** Segments from each face's centroid along its unit normal: Float32Array(6 * faces). */
export function faceNormalLines(positions, cells, { length, faceNormals = null, out = null } = {}) {
  const L = length ?? DEFAULT_FRACTION * boundingDiagonal(positions);
  const fn = faceNormals ?? computeFaceNormals(positions, cells);
  const F = (cells.length / 3) | 0;
  const dst = out ?? new Float32Array(F * 6);
  const P = positions;
  for (let f = 0; f < F; f++) {
    const a = cells[f * 3] * 3, b = cells[f * 3 + 1] * 3, d = cells[f * 3 + 2] * 3;
    const cx = (P[a] + P[b] + P[d]) / 3, cy = (P[a + 1] + P[b + 1] + P[d + 1]) / 3, cz = (P[a + 2] + P[b + 2] + P[d + 2]) / 3;
    const o = f * 6;
    dst[o] = cx; dst[o + 1] = cy; dst[o + 2] = cz;
    dst[o + 3] = cx + L * fn[f * 3]; dst[o + 4] = cy + L * fn[f * 3 + 1]; dst[o + 5] = cz + L * fn[f * 3 + 2];
  }
  return dst;
}

/** Segments from each vertex along its (unit) vertex normal: Float32Array(6 * vertices). */
export function vertexNormalLines(positions, normals, { length, out = null } = {}) {
  const L = length ?? DEFAULT_FRACTION * boundingDiagonal(positions);
  const V = (positions.length / 3) | 0;
  const dst = out ?? new Float32Array(V * 6);
  for (let v = 0; v < V; v++) {
    const i = v * 3, o = v * 6;
    const x = positions[i], y = positions[i + 1], z = positions[i + 2];
    dst[o] = x; dst[o + 1] = y; dst[o + 2] = z;
    dst[o + 3] = x + L * normals[i]; dst[o + 4] = y + L * normals[i + 1]; dst[o + 5] = z + L * normals[i + 2];
  }
  return dst;
}
