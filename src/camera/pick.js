// Which triangle of a mesh does a world-space ray hit first, and where? The mesh is in object
// space under the model matrix M: the ray is moved into object space by M^-1 (so barycentric
// coordinates are the surface's own, hence perspective-correct), each triangle is tested
// (Moller-Trumbore), O(F) per pick: fine for a click, not for a frame.
import { mat4, vec4 } from 'gl-matrix';

export function pickTriangle(mesh, model, ray) {
  const inv = mat4.invert(mat4.create(), model);
  if (!inv) return null;
  const o = vec4.transformMat4([], [...ray.origin, 1], inv);
  const d = vec4.transformMat4([], [...ray.dir, 0], inv);
  const P = mesh.positions, C = mesh.cells;
  let best = null;
  for (let c = 0; c < C.length; c += 3) {
    const a = C[c] * 3, b = C[c + 1] * 3, e = C[c + 2] * 3;
    const e1x = P[b] - P[a], e1y = P[b + 1] - P[a + 1], e1z = P[b + 2] - P[a + 2];
    const e2x = P[e] - P[a], e2y = P[e + 1] - P[a + 1], e2z = P[e + 2] - P[a + 2];
    const px = d[1] * e2z - d[2] * e2y, py = d[2] * e2x - d[0] * e2z, pz = d[0] * e2y - d[1] * e2x;
    const det = e1x * px + e1y * py + e1z * pz;
    if (Math.abs(det) < 1e-14) continue;
    const inv_det = 1 / det;
    const tx = o[0] - P[a], ty = o[1] - P[a + 1], tz = o[2] - P[a + 2];
    const u = (tx * px + ty * py + tz * pz) * inv_det;
    if (u < 0 || u > 1) continue;
    const qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
    const v = (d[0] * qx + d[1] * qy + d[2] * qz) * inv_det;
    if (v < 0 || u + v > 1) continue;
    const t = (e2x * qx + e2y * qy + e2z * qz) * inv_det;
    if (t > 1e-9 && (!best || t < best.t)) best = { t, triangle: c / 3, barycentric: [1 - u - v, u, v] };
  }
  if (!best) return null;
  const [l0, l1, l2] = best.barycentric;
  const k = best.triangle * 3;
  const objectPoint = [0, 1, 2].map((i) => l0 * P[C[k] * 3 + i] + l1 * P[C[k + 1] * 3 + i] + l2 * P[C[k + 2] * 3 + i]);
  const w = vec4.transformMat4([], [...objectPoint, 1], model);
  return { ...best, vertices: [C[k], C[k + 1], C[k + 2]], objectPoint, point: [w[0] / w[3], w[1] / w[3], w[2] / w[3]] };
}
