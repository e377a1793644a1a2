// The textbook's sphere (Angel & Shreiner, Interactive Computer Graphics, ch. 6: the shaded
// sphere demos): a regular tetrahedron inscribed in the unit sphere, each face cut into four
// at its edge midpoints, `subdivisions` times, every new midpoint pushed out to the sphere.
// Built in the book's order, but with exact corners, indexed, welded and counter-clockwise
// from outside (docs/meshes.md, "The textbook's sphere", says why).
// subdivisions N: 4 * 4^N triangles, 2 + 2 * 4^N vertices (Euler: V - E + F = 2).

/** The largest `subdivisions` accepted: 4 * 4^9 = 1,048,576 triangles. */
export const TETRASPHERE_MAX_SUBDIVISIONS = 9;

const S2 = Math.SQRT2, S6 = Math.sqrt(6);
// The book's va, vb, vc, vd.
const CORNERS = [
  [0, 0, -1],
  [0, (2 * S2) / 3, 1 / 3],
  [-S6 / 3, -S2 / 3, 1 / 3],
  [S6 / 3, -S2 / 3, 1 / 3],
];
// The book's tetrahedron(a, b, c, d): faces abc, dcb, adb, acd (clockwise from outside).
const FACES = [[0, 1, 2], [3, 2, 1], [0, 3, 1], [0, 2, 3]];

export function tetrasphere({ subdivisions = 3 } = {}) {
  if (!Number.isInteger(subdivisions) || subdivisions < 0 || subdivisions > TETRASPHERE_MAX_SUBDIVISIONS) {
    throw new RangeError(`tetrasphere: subdivisions must be an integer from 0 to ${TETRASPHERE_MAX_SUBDIVISIONS}, got ${subdivisions}`);
  }
  const leaves = 4 ** subdivisions;
  const vertexCount = 2 + 2 * leaves;
  const P = new Float64Array(vertexCount * 3); // float64 while building, as the book's JS arrays
  const cells = new Uint32Array(4 * leaves * 3);
  let v = 0;
  let c = 0;
  for (const p of CORNERS) { P[v * 3] = p[0]; P[v * 3 + 1] = p[1]; P[v * 3 + 2] = p[2]; v++; }

  // Each edge's midpoint, made once: the key is the edge's two vertex indices, lower first.
  const midpoints = new Map();
  const midpoint = (i, j) => {
    const key = i < j ? i * vertexCount + j : j * vertexCount + i;
    let m = midpoints.get(key);
    if (m === undefined) {
      // The book's normalize(mix(a, b, 0.5)): the halfway point, scaled to length 1.
      const x = 0.5 * P[i * 3] + 0.5 * P[j * 3];
      const y = 0.5 * P[i * 3 + 1] + 0.5 * P[j * 3 + 1];
      const z = 0.5 * P[i * 3 + 2] + 0.5 * P[j * 3 + 2];
      const len = Math.sqrt(x * x + y * y + z * z);
      m = v++;
      P[m * 3] = x / len; P[m * 3 + 1] = y / len; P[m * 3 + 2] = z / len;
      midpoints.set(key, m);
    }
    return m;
  };
  const divide = (a, b, d, count) => {
    if (count === 0) {
      // The book's triangle(a, b, c), turned counter-clockwise from outside.
      cells[c++] = a; cells[c++] = d; cells[c++] = b;
      return;
    }
    const ab = midpoint(a, b), ac = midpoint(a, d), bc = midpoint(b, d);
    divide(a, ab, ac, count - 1);
    divide(ab, b, bc, count - 1);
    divide(bc, d, ac, count - 1);
    divide(ab, bc, ac, count - 1);
  };
  for (const [a, b, d] of FACES) divide(a, b, d, subdivisions);
  return { positions: Float32Array.from(P), cells };
}
