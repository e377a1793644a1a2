// The look-at camera (lecture: "Viewing", "n is transformed by M^-T").
//
//   n = (e - a) / |e - a|         the camera looks down -n
//   u = (up x n) / |up x n|       camera right
//   v = n x u                     camera up (unit already: n and u are orthonormal)
//
//       | u_x u_y u_z  -e.u |              | u_x v_x n_x e_x |
//   M = | v_x v_y v_z  -e.v |      M^-1 =  | u_y v_y n_y e_y |
//       | n_x n_y n_z  -e.n |              | u_z v_z n_z e_z |
//       |  0   0   0     1  |              |  0   0   0   1  |
//
// M is a rotation R (rows u, v, n) followed by a translation -R e, so M^-1 = translate(e) R^T.
// Its inverse transpose M^-T has rows u, v, n, e with a zero last column: on a direction
// (w = 0) it acts as R. A rotation's inverse transpose is itself, which is why normals under a
// pure look-at transform like positions; a model transform with non-uniform scale breaks that,
// so `normalMatrix` inverts the whole modelview's 3x3 part.
//
// Every matrix is a Float32Array(16), column-major like gl-matrix and WebGL: element (row r,
// column c) is at index c * 4 + r. Each function takes an optional `out` as its last argument
// and returns it, so per-frame code allocates nothing.

// ---- YOUR CODE (look-at-inverse): lookAtInverse(eye, at, up), and any helpers it needs ----
const EPS = 1e-12;

// Writes the rotation R (rows u, v, n) into the upper 3x3 of `out` and returns `out`.
function rotationInto(out, eye, at, up) {
  let nx = eye[0] - at[0], ny = eye[1] - at[1], nz = eye[2] - at[2];
  const nl = Math.hypot(nx, ny, nz);
  if (!(nl > EPS) || !Number.isFinite(nl)) throw new RangeError('lookAt: eye and at must be distinct finite points');
  nx /= nl; ny /= nl; nz /= nl;
  let ux = up[1] * nz - up[2] * ny, uy = up[2] * nx - up[0] * nz, uz = up[0] * ny - up[1] * nx;
  const ul = Math.hypot(ux, uy, uz);
  const upl = Math.hypot(up[0], up[1], up[2]);
  // |up x n| = |up| sin(angle): reject a zero up and an up (nearly) parallel to the view direction.
  if (!(upl > EPS) || !(ul > 1e-6 * upl)) throw new RangeError('lookAt: up must be non-zero and not parallel to the view direction (eye - at)');
  ux /= ul; uy /= ul; uz /= ul;
  const vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
  out[0] = ux; out[4] = uy; out[8] = uz;
  out[1] = vx; out[5] = vy; out[9] = vz;
  out[2] = nx; out[6] = ny; out[10] = nz;
  return out;
}

/** The look-at modelview M, as the lecture writes it. */
export function lookAt(eye, at, up, out = new Float32Array(16)) {
  rotationInto(out, eye, at, up);
  const ex = eye[0], ey = eye[1], ez = eye[2];
  out[12] = -(ex * out[0] + ey * out[4] + ez * out[8]);  // -e.u
  out[13] = -(ex * out[1] + ey * out[5] + ez * out[9]);  // -e.v
  out[14] = -(ex * out[2] + ey * out[6] + ez * out[10]); // -e.n
  out[3] = 0; out[7] = 0; out[11] = 0; out[15] = 1;
  return out;
}

function transpose3InPlace(out) {
  let t = out[1]; out[1] = out[4]; out[4] = t;
  t = out[2]; out[2] = out[8]; out[8] = t;
  t = out[6]; out[6] = out[9]; out[9] = t;
}

/** M^-1 in closed form: columns u, v, n, e. No general inversion needed. */
export function lookAtInverse(eye, at, up, out = new Float32Array(16)) {
  rotationInto(out, eye, at, up);
  transpose3InPlace(out); // R^T: u, v, n become columns
  out[12] = eye[0]; out[13] = eye[1]; out[14] = eye[2];
  out[3] = 0; out[7] = 0; out[11] = 0; out[15] = 1;
  return out;
}

/** M^-T = (M^-1)^T in closed form: rows u, v, n, e (the slide's matrix). */
export function lookAtInverseTranspose(eye, at, up, out = new Float32Array(16)) {
  rotationInto(out, eye, at, up); // rows u, v, n
  out[12] = 0; out[13] = 0; out[14] = 0;
  out[3] = eye[0]; out[7] = eye[1]; out[11] = eye[2]; out[15] = 1;
  return out;
}
// ---- END OF YOUR CODE (look-at-inverse) ----

/**
 * The normal matrix: (A^-1)^T for A the upper-left 3x3 of `modelview`, as a column-major
 * Float32Array(9). Why: a tangent t on the surface maps to A t, and n stays perpendicular to
 * it only if it maps to A^-T n, because (A^-T n) . (A t) = n^T A^-1 A t = n . t = 0.
 * (A^-1)^T = cof(A) / det(A), where cof(A) is the matrix of cofactors: computed directly, with
 * no 4x4 inversion. Throws on a singular A (a zero scale flattens the mesh: no normal survives).
 */
export function normalMatrix(modelview, out = new Float32Array(9)) {
  const m = modelview;
  // A, by rows: a b c / d e f / g h i   (column-major input: m[col * 4 + row])
  const a = m[0], b = m[4], c = m[8];
  const d = m[1], e = m[5], f = m[9];
  const g = m[2], h = m[6], i = m[10];
  const A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g; // cofactors of row 0
  const det = a * A + b * B + c * C;
  const scale = Math.max(Math.abs(a), Math.abs(b), Math.abs(c), Math.abs(d), Math.abs(e), Math.abs(f), Math.abs(g), Math.abs(h), Math.abs(i));
  if (!Number.isFinite(det) || Math.abs(det) <= 1e-30 * scale * scale * scale || scale === 0) {
    throw new RangeError(`normalMatrix: the modelview's 3x3 part is singular (det = ${det}); a zero scale has no normals`);
  }
  const D = -(b * i - c * h), E = a * i - c * g, F = -(a * h - b * g); // row 1
  const G = b * f - c * e, H = -(a * f - c * d), I = a * e - b * d;     // row 2
  const s = 1 / det;
  // (A^-1)^T = cof(A) / det: row r of the result is cofactor row r. Stored column-major.
  out[0] = A * s; out[3] = B * s; out[6] = C * s;
  out[1] = D * s; out[4] = E * s; out[7] = F * s;
  out[2] = G * s; out[5] = H * s; out[8] = I * s;
  return out;
}
