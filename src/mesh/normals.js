// Face and vertex normals (lecture: "Calculating Face Normals", "Interpolated Shading").
//
// Face normal of the counter-clockwise triangle p0 p1 p2:  n = (p1 - p0) x (p2 - p0), normalized.
// Vertex normal: the normalized, weighted sum of the normals of the faces around the vertex,
//   n_v = sum_f w_f n_f / |sum_f w_f n_f|,
// with the weight chosen by `weighting` (N_f = (p1 - p0) x (p2 - p0) unnormalized, |N_f| = 2 area,
// e1 and e2 the two edges of face f that leave the vertex, alpha_f the face's angle there):
//   "unweighted"  w_f n_f = N_f / |N_f|                 the lecture's average of unit normals
//   "area"        w_f n_f = N_f                         big faces count more (what three.js does)
//   "angle"       w_f n_f = alpha_f N_f / |N_f|         Thürmer & Wüthrich 1998
//   "max"         w_f n_f = N_f / (|e1|^2 |e2|^2)       Max 1999; exact where the mesh is
//                                                       inscribed in a sphere
// "unweighted" and "area" depend on how a face is cut into triangles (a cube corner gets the
// diagonal only when its three faces each have the same number of triangles there); "angle" and
// "max" do not (two triangles that split a corner's angle add up to the same weight).
// Dividing the lecture's sum by k first changes nothing, since the normalization cancels it.
//
// The lecture's recipe loops over every vertex and, for each, over every face: O(V*F). Here each
// face scatters its weighted normal into its three vertices' running sums instead: one pass,
// O(F), no allocation per face (the sums live in one Float64Array).
//
// Degenerate input never makes NaN: a zero-area triangle (N_f = 0 exactly) has no direction and
// adds nothing to its vertices, nor does a triangle with a NaN or infinite coordinate. (Its
// face normal from faceNormals is (0, 0, 0), or NaN for a NaN coordinate: faceNormals reports
// what it was given.) A vertex whose sum has no direction falls back to the unit normal of the
// first non-degenerate face that uses it, in the order of `cells`, and is (0, 0, 0) when it has
// none: no faces, or only degenerate ones. "No direction" means the sum is at the level of
// rounding, as for the two sides of a sheet, which cancel: below 1e-12 of the largest term one
// face can add (1 for unit normals, pi for angle weights), 1e-13 of the mesh's largest |N| for
// area weights, and 1e-12 of the vertex's own total weight for Max's, whose terms scale as
// 1 / length^2, so that no one number is small for a whole mesh.

export const WEIGHTINGS = Object.freeze(['unweighted', 'area', 'angle', 'max']);

/** Unit face normals, 3 floats per triangle. `out` may be passed to avoid allocating. */
export function faceNormals(positions, cells, out = new Float32Array(cells.length)) {
  // ---- YOUR CODE (face-normals): out[3f], out[3f + 1], out[3f + 2] for each triangle f ----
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
  // ---- END OF YOUR CODE (face-normals) ----
  return out;
}

// ---- YOUR CODE (vertex-normals): vertexNormals(positions, cells), and any helpers it needs ----
/**
 * Vertex normals, 3 floats per vertex: the normalized weighted sum of the normals of the faces
 * around each vertex.
 * opts.weighting: "unweighted" (default, the lecture's), "area", "angle" or "max".
 * opts.faceNormals: precomputed unit face normals; "unweighted" sums them instead of
 *   recomputing, and every weighting takes its fallback normals from them.
 * opts.out: a Float32Array(positions.length) to fill instead of allocating.
 */
export function vertexNormals(positions, cells, opts = {}) {
  const weighting = opts.weighting ?? 'unweighted';
  const vertexCount = (positions.length / 3) | 0;
  const out = opts.out ?? new Float32Array(vertexCount * 3);
  // The sums are float64: a vertex of high valence adds many nearly equal vectors, and the
  // two sides of a sheet must cancel to within float64 rounding for the fallback to see them.
  let marks;
  if (weighting === 'max') {
    // Max's weights scale as 1/length^2, so no one number is "small" for the whole mesh: each
    // vertex also sums the weights it got (4 numbers a vertex: one 32-byte span, one cache
    // line per scatter), and its sum is zero below 1e-12 of that.
    const sum = new Float64Array(vertexCount * 4);
    addMax(positions, cells, sum);
    marks = normalizeWeighted(sum, out, vertexCount);
  } else {
    // The other weightings have a largest possible single term: 1 for unit normals, pi for an
    // angle times a unit normal, the largest |N| for area. A sum below 1e-12 of it (1e-13 for
    // area, where the floor must stay below the smallest triangles that float32 positions can
    // still resolve: 3e-7 of the largest in size, 1e-13 in area) is rounding, not a direction.
    const sum = new Float64Array(vertexCount * 3);
    let floor;
    if (weighting === 'unweighted') {
      if (opts.faceNormals) addUnitFaceNormals(opts.faceNormals, cells, sum);
      else addUnitOrArea(positions, cells, sum, true);
      floor = 1e-12;
    } else if (weighting === 'area') {
      floor = 1e-13 * addUnitOrArea(positions, cells, sum, false);
    } else if (weighting === 'angle') {
      addAngle(positions, cells, sum);
      floor = 1e-12 * Math.PI;
    } else {
      throw new RangeError(`vertexNormals: weighting "${weighting}" is not one of ${WEIGHTINGS.join(', ')}`);
    }
    marks = normalize(sum, out, vertexCount, floor);
  }
  if (marks) fallBack(positions, cells, opts.faceNormals, marks, out);
  return out;
}

// out_v = sum_v / |sum_v|; where |sum_v| <= floor, out_v = (0, 0, 0) and the vertex is marked
// for the fallback pass. Returns the marks (a Uint8Array per vertex), or null when none.
function normalize(sum, out, vertexCount, floor) {
  let marks = null;
  for (let o = 0, n = vertexCount * 3; o < n; o += 3) {
    const x = sum[o], y = sum[o + 1], z = sum[o + 2];
    const len = Math.sqrt(x * x + y * y + z * z);
    if (len > floor) {
      const r = 1 / len;
      out[o] = x * r; out[o + 1] = y * r; out[o + 2] = z * r;
    } else {
      out[o] = 0; out[o + 1] = 0; out[o + 2] = 0;
      (marks ??= new Uint8Array(vertexCount))[o / 3] = 1;
    }
  }
  return marks;
}

// The same with a floor per vertex: 1e-12 of the weight it received (sum[4v + 3]).
function normalizeWeighted(sum, out, vertexCount) {
  let marks = null;
  for (let v = 0, o = 0, s = 0; v < vertexCount; v++, o += 3, s += 4) {
    const x = sum[s], y = sum[s + 1], z = sum[s + 2];
    const len = Math.sqrt(x * x + y * y + z * z);
    if (len > 1e-12 * sum[s + 3]) {
      const r = 1 / len;
      out[o] = x * r; out[o + 1] = y * r; out[o + 2] = z * r;
    } else {
      out[o] = 0; out[o + 1] = 0; out[o + 2] = 0;
      (marks ??= new Uint8Array(vertexCount))[v] = 1;
    }
  }
  return marks;
}

// The scatter loops, one per kind of weight so that V8 compiles one tight loop for each; they
// share the shape: N = (p1 - p0) x (p2 - p0), then add w * n to each corner.

function addUnitFaceNormals(fn, cells, sum) {
  for (let c = 0; c < cells.length; c += 3) {
    const nx = fn[c], ny = fn[c + 1], nz = fn[c + 2];
    if (!(nx * nx + ny * ny + nz * nz > 0)) continue; // degenerate (or NaN): no direction to add
    for (let k = 0; k < 3; k++) {
      const s = cells[c + k] * 3;
      sum[s] += nx; sum[s + 1] += ny; sum[s + 2] += nz;
    }
  }
}

// "unweighted" and "area" differ only in the vector each face adds: N / |N|, or N itself (its
// length is twice the area). Returns the largest |N|, which sets area's floor.
function addUnitOrArea(P, cells, sum, unit) {
  let max2 = 0;
  for (let c = 0; c < cells.length; c += 3) {
    const a = cells[c] * 3, b = cells[c + 1] * 3, d = cells[c + 2] * 3;
    const ax = P[a], ay = P[a + 1], az = P[a + 2];
    const ux = P[b] - ax, uy = P[b + 1] - ay, uz = P[b + 2] - az;
    const vx = P[d] - ax, vy = P[d + 1] - ay, vz = P[d + 2] - az;
    const Nx = uy * vz - uz * vy, Ny = uz * vx - ux * vz, Nz = ux * vy - uy * vx;
    const l2 = Nx * Nx + Ny * Ny + Nz * Nz;
    if (!(l2 > 0 && l2 < Infinity)) continue; // no area, or a NaN or infinite coordinate
    if (l2 > max2) max2 = l2;
    const r = unit ? 1 / Math.sqrt(l2) : 1; // N * 1 is N exactly
    const nx = Nx * r, ny = Ny * r, nz = Nz * r;
    sum[a] += nx; sum[a + 1] += ny; sum[a + 2] += nz;
    sum[b] += nx; sum[b + 1] += ny; sum[b + 2] += nz;
    sum[d] += nx; sum[d + 1] += ny; sum[d + 2] += nz;
  }
  return Math.sqrt(max2);
}

function addAngle(P, cells, sum) {
  const PI = Math.PI, HALF_PI = Math.PI / 2, SIXTH_PI = Math.PI / 6;
  for (let c = 0; c < cells.length; c += 3) {
    const a = cells[c] * 3, b = cells[c + 1] * 3, d = cells[c + 2] * 3;
    const ax = P[a], ay = P[a + 1], az = P[a + 2];
    const bx = P[b], by = P[b + 1], bz = P[b + 2];
    const ux = bx - ax, uy = by - ay, uz = bz - az; // a -> b
    const vx = P[d] - ax, vy = P[d + 1] - ay, vz = P[d + 2] - az; // a -> c
    const wx = P[d] - bx, wy = P[d + 1] - by, wz = P[d + 2] - bz; // b -> c
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const l2 = nx * nx + ny * ny + nz * nz;
    if (!(l2 > 0 && l2 < Infinity)) continue; // no area, or a NaN or infinite coordinate
    const len = Math.sqrt(l2);
    // The angle at a corner is atan2(|e1 x e2|, e1 . e2), and |e1 x e2| = |N| at all three
    // corners. The three angles add up to pi, so the largest (opposite the longest edge) is pi
    // minus the other two: two arctangents a triangle, not three.
    const lu = ux * ux + uy * uy + uz * uz, lv = vx * vx + vy * vy + vz * vz, lw = wx * wx + wy * wy + wz * wz;
    const big = lw >= lu && lw >= lv ? 0 : lv >= lu ? 1 : 2; // the corner facing the longest edge
    const dotA = ux * vx + uy * vy + uz * vz; //    at a: (b - a) . (c - a)
    const dotB = -(ux * wx + uy * wy + uz * wz); // at b: (a - b) . (c - b)
    const dotC = vx * wx + vy * wy + vz * wz; //    at c: (a - c) . (b - c)
    // atan2(len, x) in [0, pi] for the two smaller corners, written out twice here rather than
    // called (a call that V8 does not inline returns its double in a fresh heap object) or
    // looped (two independent copies overlap in the processor). With p <= q the smaller and
    // larger of len and |x|, atan(p / q) is in [0, pi/4]; above tan(15 deg) it is shifted by
    // 30 degrees, atan(t) = pi/6 + atan((t sqrt3 - 1) / (t + sqrt3)), one division either way,
    // so that the Taylor series u - u^3/3 + ... - u^15/15 is taken at |u| <= tan(15 deg) =
    // 0.268, where the first term left out, u^17/17, is below 6e-12 rad. About half the time
    // of Math.atan2, and like atan2 (and unlike acos of a cosine) precise near 0 and pi.
    // tests/mesh/normals.test.js checks it.
    const x1 = big === 0 ? dotB : dotA, x2 = big === 2 ? dotB : dotC;
    const a1 = x1 < 0 ? -x1 : x1, a2 = x2 < 0 ? -x2 : x2;
    const swap1 = len > a1, swap2 = len > a2;
    const p1 = swap1 ? a1 : len, q1 = swap1 ? len : a1;
    const p2 = swap2 ? a2 : len, q2 = swap2 ? len : a2;
    const shift1 = p1 > TAN15 * q1, shift2 = p2 > TAN15 * q2;
    const u1 = shift1 ? (p1 * SQRT3 - q1) / (p1 + q1 * SQRT3) : p1 / q1;
    const u2 = shift2 ? (p2 * SQRT3 - q2) / (p2 + q2 * SQRT3) : p2 / q2;
    const s1 = u1 * u1, s2 = u2 * u2;
    let first = (shift1 ? SIXTH_PI : 0) + u1 * (1 - s1 * (1 / 3 - s1 * (1 / 5 - s1 * (1 / 7 - s1 * (1 / 9 - s1 * (1 / 11 - s1 * (1 / 13 - s1 / 15)))))));
    let second = (shift2 ? SIXTH_PI : 0) + u2 * (1 - s2 * (1 / 3 - s2 * (1 / 5 - s2 * (1 / 7 - s2 * (1 / 9 - s2 * (1 / 11 - s2 * (1 / 13 - s2 / 15)))))));
    if (swap1) first = HALF_PI - first;
    if (swap2) second = HALF_PI - second;
    if (x1 < 0) first = PI - first;
    if (x2 < 0) second = PI - second;
    const A = big === 0 ? PI - first - second : first;
    const B = big === 0 ? first : big === 1 ? PI - first - second : second;
    const C = big === 2 ? PI - first - second : second;
    const r = 1 / len;
    const mx = nx * r, my = ny * r, mz = nz * r;
    sum[a] += mx * A; sum[a + 1] += my * A; sum[a + 2] += mz * A;
    sum[b] += mx * B; sum[b + 1] += my * B; sum[b + 2] += mz * B;
    sum[d] += mx * C; sum[d + 1] += my * C; sum[d + 2] += mz * C;
  }
}

const SQRT3 = Math.sqrt(3);
const TAN15 = 2 - SQRT3;

function addMax(P, cells, sum) {
  for (let c = 0; c < cells.length; c += 3) {
    const ia = cells[c], ib = cells[c + 1], ic = cells[c + 2];
    const a = ia * 3, b = ib * 3, d = ic * 3;
    const ax = P[a], ay = P[a + 1], az = P[a + 2];
    const bx = P[b], by = P[b + 1], bz = P[b + 2];
    const ux = bx - ax, uy = by - ay, uz = bz - az;
    const vx = P[d] - ax, vy = P[d + 1] - ay, vz = P[d + 2] - az;
    const wx = P[d] - bx, wy = P[d + 1] - by, wz = P[d + 2] - bz;
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const l2 = nx * nx + ny * ny + nz * nz;
    if (!(l2 > 0 && l2 < Infinity)) continue; // also keeps a zero edge length out of the divisions below
    const len = Math.sqrt(l2);
    // The cross product of the two edges at any corner is N, so corner k's term is
    // N / (|e1|^2 |e2|^2) with the squared lengths of the two edges that meet there.
    const lu = ux * ux + uy * uy + uz * uz, lv = vx * vx + vy * vy + vz * vz, lw = wx * wx + wy * wy + wz * wz;
    const A = 1 / (lu * lv), B = 1 / (lu * lw), C = 1 / (lv * lw);
    if (!(A < Infinity && B < Infinity && C < Infinity)) continue; // |e|^4 underflows (float64 input at 1e-80)
    let o = ia * 4;
    sum[o] += nx * A; sum[o + 1] += ny * A; sum[o + 2] += nz * A; sum[o + 3] += len * A;
    o = ib * 4;
    sum[o] += nx * B; sum[o + 1] += ny * B; sum[o + 2] += nz * B; sum[o + 3] += len * B;
    o = ic * 4;
    sum[o] += nx * C; sum[o + 1] += ny * C; sum[o + 2] += nz * C; sum[o + 3] += len * C;
  }
}

// Marked vertices take the unit normal of the first non-degenerate face that uses them. One
// more pass over the faces, run only when some vertex needs it.
function fallBack(P, cells, fn, marks, out) {
  for (let c = 0; c < cells.length; c += 3) {
    const ia = cells[c], ib = cells[c + 1], ic = cells[c + 2];
    if (marks[ia] !== 1 && marks[ib] !== 1 && marks[ic] !== 1) continue;
    let nx, ny, nz;
    if (fn) {
      nx = fn[c]; ny = fn[c + 1]; nz = fn[c + 2];
    } else {
      const a = ia * 3, b = ib * 3, d = ic * 3;
      const ux = P[b] - P[a], uy = P[b + 1] - P[a + 1], uz = P[b + 2] - P[a + 2];
      const vx = P[d] - P[a], vy = P[d + 1] - P[a + 1], vz = P[d + 2] - P[a + 2];
      nx = uy * vz - uz * vy; ny = uz * vx - ux * vz; nz = ux * vy - uy * vx;
    }
    const len = Math.sqrt(nx * nx + ny * ny + nz * nz);
    if (!(len > 0 && len < Infinity)) continue;
    for (let k = 0; k < 3; k++) {
      const v = cells[c + k];
      if (marks[v] !== 1) continue;
      out[v * 3] = nx / len; out[v * 3 + 1] = ny / len; out[v * 3 + 2] = nz / len;
      marks[v] = 2; // done: later faces do not overwrite it
    }
  }
}
// ---- END OF YOUR CODE (vertex-normals) ----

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
