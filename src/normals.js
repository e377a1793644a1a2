// Face and vertex normals (lecture: "Calculating Face Normals", "Interpolated Shading").
//
// Face normal of the counter-clockwise triangle p0 p1 p2:  n = (p1 - p0) x (p2 - p0), normalized.
// Vertex normal (the lecture's average): n_v = (n_1 + ... + n_k) / |n_1 + ... + n_k|, over the
// unit normals of the k faces that use the vertex. Dividing by k first changes nothing, since
// the normalization cancels it (the lecture's slide that strikes out the 1/6).
//
// The lecture's recipe loops over every vertex and, for each, over every face: O(V*F). Here each
// face scatters its normal into its three vertices' running sums instead: one pass, O(F).
//
// Degenerate input never makes NaN: a zero-area triangle (|cross| = 0) has no direction and adds
// nothing to its vertices; its own face normal is reported as (0, 0, 0). A vertex whose sum is
// zero (no faces, only degenerate faces, or faces that cancel) falls back to the unit normal of
// the first non-degenerate face that uses it, and to (0, 0, 0) when it has none.

/** Unit face normals, 3 floats per triangle. `out` may be passed to avoid allocating. */
export function faceNormals(positions, cells, out = new Float32Array(cells.length)) {
  const P = positions;
  for (let f = 0, c = 0; c < cells.length; f += 3, c += 3) {
    const a = cells[c] * 3, b = cells[c + 1] * 3, d = cells[c + 2] * 3;
    // v1 = p1 - p0, v2 = p2 - p0, in float64 (JS numbers) before the result is stored.
    const v1x = P[b] - P[a], v1y = P[b + 1] - P[a + 1], v1z = P[b + 2] - P[a + 2];
    const v2x = P[d] - P[a], v2y = P[d + 1] - P[a + 1], v2z = P[d + 2] - P[a + 2];
    const nx = v1y * v2z - v1z * v2y;
    const ny = v1z * v2x - v1x * v2z;
    const nz = v1x * v2y - v1y * v2x;
    const len = Math.hypot(nx, ny, nz);
    const s = len > 0 ? 1 / len : 0;
    out[f] = nx * s; out[f + 1] = ny * s; out[f + 2] = nz * s;
  }
  return out;
}

/**
 * Vertex normals, 3 floats per vertex: the normalized sum of the unit normals of the faces
 * around each vertex (weighting "unweighted", the lecture's average).
 * opts.faceNormals: precomputed unit face normals, reused instead of recomputed.
 * opts.out: a Float32Array(positions.length) to fill instead of allocating.
 */
export function vertexNormals(positions, cells, opts = {}) {
  const weighting = opts.weighting ?? 'unweighted';
  if (weighting !== 'unweighted') {
    throw new RangeError(`vertexNormals: weighting "${weighting}" is not supported (use "unweighted")`);
  }
  const vertexCount = positions.length / 3;
  const fn = opts.faceNormals ?? faceNormals(positions, cells);
  const out = opts.out ?? new Float32Array(positions.length);
  // Sums in float64: a vertex of high valence adds many nearly-equal unit vectors.
  const sum = new Float64Array(positions.length);
  const firstFace = new Int32Array(vertexCount).fill(-1);
  for (let c = 0; c < cells.length; c += 3) {
    const nx = fn[c], ny = fn[c + 1], nz = fn[c + 2];
    if (nx === 0 && ny === 0 && nz === 0) continue; // degenerate: no direction to add
    for (let k = 0; k < 3; k++) {
      const v = cells[c + k];
      const o = v * 3;
      sum[o] += nx; sum[o + 1] += ny; sum[o + 2] += nz;
      if (firstFace[v] < 0) firstFace[v] = c;
    }
  }
  for (let v = 0, o = 0; v < vertexCount; v++, o += 3) {
    const x = sum[o], y = sum[o + 1], z = sum[o + 2];
    const len = Math.hypot(x, y, z);
    if (len > 1e-12) {
      out[o] = x / len; out[o + 1] = y / len; out[o + 2] = z / len;
    } else if (firstFace[v] >= 0) {
      const f = firstFace[v];
      out[o] = fn[f]; out[o + 1] = fn[f + 1]; out[o + 2] = fn[f + 2];
    } else {
      out[o] = 0; out[o + 1] = 0; out[o + 2] = 0;
    }
  }
  return out;
}

/**
 * Flat shading's mesh: every triangle gets its own three vertices (nothing shared), each
 * carrying the face's unit normal and the face's centroid, so the vertex shader can light
 * the face once, at its centroid, and all three corners get the same colour.
 * Returns { positions, normals, centroids, count } with `count` vertices (3 per triangle).
 */
export function flatAttributes(positions, cells, fn = faceNormals(positions, cells)) {
  const n = cells.length * 3;
  const out = { positions: new Float32Array(n), normals: new Float32Array(n), centroids: new Float32Array(n), count: cells.length };
  const P = positions;
  for (let c = 0; c < cells.length; c += 3) {
    const a = cells[c] * 3, b = cells[c + 1] * 3, d = cells[c + 2] * 3;
    const cx = (P[a] + P[b] + P[d]) / 3, cy = (P[a + 1] + P[b + 1] + P[d + 1]) / 3, cz = (P[a + 2] + P[b + 2] + P[d + 2]) / 3;
    for (let k = 0; k < 3; k++) {
      const src = cells[c + k] * 3;
      const dst = (c + k) * 3;
      out.positions[dst] = P[src]; out.positions[dst + 1] = P[src + 1]; out.positions[dst + 2] = P[src + 2];
      out.normals[dst] = fn[c]; out.normals[dst + 1] = fn[c + 1]; out.normals[dst + 2] = fn[c + 2];
      out.centroids[dst] = cx; out.centroids[dst + 1] = cy; out.centroids[dst + 2] = cz;
    }
  }
  return out;
}
