// The textbook's sphere: Angel & Shreiner's tetrahedron, subdivided and pushed to the unit
// sphere. The book's numbers here are typed in from its companion code (Chap6/shadedSphere*.js:
// va..vd, tetrahedron(), divideTriangle()); nothing below is taken from tetrasphere() itself.
import { describe, it, expect } from 'vitest';
import { tetrasphere, TETRASPHERE_MAX_SUBDIVISIONS } from '../../src/mesh/tetrasphere.js';
import { isClosed } from '../../src/mesh/closed.js';
import { weldMap } from '../../src/mesh/weld.js';
import { loadMesh } from '../../src/mesh/load.js';
import { withNormals } from '../../src/mesh/prepare.js';
import { analyticNormal } from '../../src/mesh/analytic.js';
import { readScene, SceneError } from '../../src/scene/scene.js';

// The book's corners, as printed (6 digits), and its four faces.
const BOOK = { a: [0, 0, -1], b: [0, 0.942809, 0.333333], c: [-0.816497, -0.471405, 0.333333], d: [0.816497, -0.471405, 0.333333] };
const BOOK_FACES = [['a', 'b', 'c'], ['d', 'c', 'b'], ['a', 'd', 'b'], ['a', 'c', 'd']];

const sub = (u, v) => u.map((x, k) => x - v[k]);
const cross = (u, v) => [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
const dot = (u, v) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
const unit = (u) => u.map((x) => x / Math.hypot(...u));
const mid = (u, v) => unit(u.map((x, k) => (x + v[k]) / 2));
const vertex = (m, i) => [...m.positions.subarray(i * 3, i * 3 + 3)];
const triangle = (m, t) => [0, 1, 2].map((k) => vertex(m, m.cells[t * 3 + k]));
const volumeOf = (tris) => tris.reduce((s, [p, q, r]) => s + dot(p, cross(q, r)) / 6, 0);

describe('tetrasphere', () => {
  it.each([0, 1, 2, 3, 4])('has 4 * 4^%i triangles on 2 + 2 * 4^N welded vertices, all on the unit sphere', (n) => {
    const m = tetrasphere({ subdivisions: n });
    expect(m.positions).toBeInstanceOf(Float32Array);
    expect(m.cells).toBeInstanceOf(Uint32Array);
    expect(m.cells.length / 3).toBe(4 * 4 ** n);
    expect(m.positions.length / 3).toBe(2 + 2 * 4 ** n);
    expect(weldMap(m.positions, 0).count).toBe(m.positions.length / 3); // no two vertices at one place
    for (let i = 0; i < m.positions.length / 3; i++) expect(Math.abs(Math.hypot(...vertex(m, i)) - 1)).toBeLessThan(1e-6);
  });

  it('is closed and counter-clockwise from outside: every face normal points away from the centre', () => {
    const m = tetrasphere({ subdivisions: 3 });
    expect(isClosed(m)).toBe(true);
    for (let t = 0; t < m.cells.length / 3; t++) {
      const [p, q, r] = triangle(m, t);
      const centroid = [0, 1, 2].map((k) => (p[k] + q[k] + r[k]) / 3);
      expect(dot(cross(sub(q, p), sub(r, p)), centroid)).toBeGreaterThan(0);
    }
    const tris = Array.from({ length: m.cells.length / 3 }, (_, t) => triangle(m, t));
    // Below the sphere's 4.18879 (flat faces inside it), above the octahedron's 1.33.
    expect(volumeOf(tris)).toBeGreaterThan(3.5);
    expect(volumeOf(tris)).toBeLessThan((4 / 3) * Math.PI);
  });

  it('starts from the book\'s corners, whose faces the book winds clockwise from outside', () => {
    const m = tetrasphere({ subdivisions: 0 });
    ['a', 'b', 'c', 'd'].forEach((k, i) => vertex(m, i).forEach((x, j) => expect(x).toBeCloseTo(BOOK[k][j], 5)));
    // The book's own faces enclose a negative volume: clockwise seen from outside.
    expect(volumeOf(BOOK_FACES.map((f) => f.map((k) => BOOK[k])))).toBeLessThan(-0.5);
    // Ours are the book's faces in the book's order, each turned: (a, b, c) -> (a, c, b).
    BOOK_FACES.forEach((f, t) => {
      const [p, q, r] = triangle(m, t);
      [[p, BOOK[f[0]]], [q, BOOK[f[2]]], [r, BOOK[f[1]]]].forEach(([got, want]) => got.forEach((x, j) => expect(x).toBeCloseTo(want[j], 5)));
    });
  });

  it('cuts each face as the book does: (a, ab, ac), (ab, b, bc), (bc, c, ac), (ab, bc, ac), depth first', () => {
    const m = tetrasphere({ subdivisions: 1 });
    const [a, b, c] = ['a', 'b', 'c'].map((k) => unit(BOOK[k]));
    const ab = mid(a, b), ac = mid(a, c), bc = mid(b, c);
    const want = [[a, ab, ac], [ab, b, bc], [bc, c, ac], [ab, bc, ac]];
    want.forEach(([p, q, r], t) => {
      const got = triangle(m, t);
      [p, r, q].forEach((w, k) => w.forEach((x, j) => expect(got[k][j]).toBeCloseTo(x, 5)));
    });
  });

  it('is a sphere only in the limit: its flat faces sink below the surface', () => {
    // The centroid of a face of the subdivided tetrahedron lies inside the unit sphere; how far
    // shrinks with N but never reaches 0 (so the ray-cast sphere is no reference for it).
    const depth = (n) => {
      const m = tetrasphere({ subdivisions: n });
      let worst = 0;
      for (let t = 0; t < m.cells.length / 3; t++) {
        const [p, q, r] = triangle(m, t);
        worst = Math.max(worst, 1 - Math.hypot(...[0, 1, 2].map((k) => (p[k] + q[k] + r[k]) / 3)));
      }
      return worst;
    };
    const d = [1, 2, 3, 4].map(depth);
    expect(d[2]).toBeGreaterThan(0.005); // N = 3, the book's default: half a percent of the radius
    for (let k = 1; k < d.length; k++) expect(d[k]).toBeLessThan(d[k - 1]);
  });

  it('rejects subdivisions that are not an integer from 0 to the limit', () => {
    expect(() => tetrasphere({ subdivisions: -1 })).toThrow(RangeError);
    expect(() => tetrasphere({ subdivisions: 1.5 })).toThrow(RangeError);
    expect(() => tetrasphere({ subdivisions: TETRASPHERE_MAX_SUBDIVISIONS + 1 })).toThrow(/from 0 to 9/);
  });
});

describe('the tetrasphere in a scene', () => {
  it('reads mesh.shape "tetrasphere" with the book\'s 3 subdivisions by default, in world units', () => {
    expect(readScene({ mesh: { shape: 'tetrasphere' } }).mesh).toEqual({ shape: 'tetrasphere', subdivisions: 3, fit: false });
    expect(readScene({ mesh: { shape: 'tetrasphere', subdivisions: 5 } }).mesh.subdivisions).toBe(5);
    for (const [bad, reason] of [[10, /<= 9/], [2.5, /integer/], [-1, />= 0/], ['3', /finite number/]]) {
      let err;
      try { readScene({ mesh: { shape: 'tetrasphere', subdivisions: bad } }); } catch (e) { err = e; }
      expect(err).toBeInstanceOf(SceneError);
      expect(err.field).toBe('mesh.subdivisions');
      expect(err.reason).toMatch(reason);
    }
  });

  it('loads with its true normal p / |p|, which normals.source "analytic" draws', async () => {
    expect(analyticNormal({ shape: 'tetrasphere' })).not.toBeNull();
    const scene = readScene({ mesh: { shape: 'tetrasphere', subdivisions: 2 }, normals: { source: 'analytic' } });
    const mesh = withNormals(await loadMesh(scene.mesh), scene.normals);
    expect(mesh.normalsSource).toBe('analytic');
    expect(mesh.normals.length).toBe(mesh.positions.length);
    for (let i = 0; i < mesh.positions.length; i += 3) {
      const p = [...mesh.positions.subarray(i, i + 3)];
      const len = Math.hypot(...p);
      for (let k = 0; k < 3; k++) expect(mesh.normals[i + k]).toBeCloseTo(p[k] / len, 6);
    }
    // The computed (lecture's) normals are not the true ones: the triangles around a vertex
    // are not symmetric about it (the subdivided faces are of unequal size).
    const computed = withNormals(await loadMesh(scene.mesh), { ...scene.normals, source: 'computed' });
    let worst = 0;
    for (let i = 0; i < mesh.normals.length; i += 3) worst = Math.max(worst, 1 - dot([...mesh.normals.subarray(i, i + 3)], [...computed.normals.subarray(i, i + 3)]));
    expect(worst).toBeGreaterThan(1e-5);
  });
});
