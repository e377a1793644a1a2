// Face and vertex normals drawn as short world-space lines over the mesh. The segments come
// from src/gpu/normal-lines.js in object space; here each is moved to world space the way the
// shaders move them: the base point by the model matrix M, the direction by M^-T (renormalized),
// so the hairs stay perpendicular to the surface under a non-uniform scale too.
import { mat3, mat4, vec3 } from 'gl-matrix';
import { modelMatrix } from '../camera/transform.js';
import { faceNormalLines, vertexNormalLines } from './normal-lines.js';
import { faceNormals } from '../mesh/normals.js';
import { boundingDiagonal } from '../mesh/bounds.js';

const FACE_COLOR = [1, 0.85, 0.2];
const VERTEX_COLOR = [0.3, 0.9, 1];

/** { positions, colors, count } of the lines for `which` ('face', 'vertex' or 'both'). */
export function normalLines(mesh, transform, which) {
  const M = modelMatrix(transform);
  const N = mat3.normalFromMat4(mat3.create(), M);
  const length = 0.03 * boundingDiagonal(mesh.positions);
  const parts = [];
  if (which === 'face' || which === 'both') parts.push([faceNormalLines(mesh.positions, mesh.cells, { length, faceNormals: faceNormals(mesh.positions, mesh.cells) }), FACE_COLOR]);
  if ((which === 'vertex' || which === 'both') && mesh.normals) parts.push([vertexNormalLines(mesh.positions, mesh.normals, { length }), VERTEX_COLOR]);
  const count = parts.reduce((s, [l]) => s + l.length / 3, 0);
  const positions = new Float32Array(count * 3);
  const colors = new Float32Array(count * 3);
  // World length: the object-space length scaled like the mesh's size.
  const worldLength = length * Math.cbrt(Math.abs(mat4.determinant(M))) || length;
  let o = 0;
  const a = vec3.create(), d = vec3.create();
  for (const [lines, color] of parts) {
    for (let k = 0; k < lines.length; k += 6) {
      vec3.set(a, lines[k], lines[k + 1], lines[k + 2]);
      vec3.set(d, lines[k + 3] - lines[k], lines[k + 4] - lines[k + 1], lines[k + 5] - lines[k + 2]);
      vec3.transformMat4(a, a, M);
      vec3.transformMat3(d, d, N);
      const l = vec3.length(d);
      if (l > 0) vec3.scale(d, d, worldLength / l);
      positions.set(a, o); positions.set([a[0] + d[0], a[1] + d[1], a[2] + d[2]], o + 3);
      colors.set(color, o); colors.set(color, o + 3);
      o += 6;
    }
  }
  return { positions, colors, count };
}
