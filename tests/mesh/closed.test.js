// src/mesh/closed.js isClosed: closed and consistently oriented, i.e. every directed edge a->b
// has exactly one twin b->a. Checked on shapes whose answer is known, on hand-made defects, and
// against tests/helpers/mesh.js's edge count (a Map of string keys, nothing shared with the
// sorted Float64Array of isClosed) on meshes broken at random.
import { describe, it, expect } from 'vitest';
import { isClosed } from '../../src/mesh/closed.js';
import { cube, sphere, torus, ellipsoid, teapot, bunny, weld } from '../../src/index.js';
import { edgeReport } from '../helpers/mesh.js';
import { rng } from '../helpers/rng.js';

const mesh = (positions, cells) => ({ positions: new Float32Array(positions), cells: new Uint32Array(cells) });
// A tetrahedron, outward (each face counter-clockwise seen from outside).
const TETRA = mesh([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]);

describe('isClosed', () => {
  it('is true for the closed generators: cube, UV sphere, torus, ellipsoid, a tetrahedron', () => {
    expect(isClosed(cube())).toBe(true);
    expect(isClosed(sphere({ segments: 16, rings: 8 }))).toBe(true);
    expect(isClosed(sphere({ segments: 3, rings: 2 }))).toBe(true);
    expect(isClosed(torus({ segments: 12, sides: 6 }))).toBe(true);
    expect(isClosed(ellipsoid({ radii: [1, 2, 3], segments: 8, rings: 4 }))).toBe(true);
    expect(isClosed(TETRA)).toBe(true);
  });

  it('is true for an inside-out closed mesh too: closed and consistent, whichever way it faces', () => {
    const c = TETRA.cells.slice();
    for (let k = 0; k < c.length; k += 3) [c[k + 1], c[k + 2]] = [c[k + 2], c[k + 1]];
    expect(isClosed({ positions: TETRA.positions, cells: c })).toBe(true);
  });

  it('is false for open meshes: one triangle, a cube missing a face, the teapot', async () => {
    expect(isClosed(mesh([0, 0, 0, 1, 0, 0, 0, 1, 0], [0, 1, 2]))).toBe(false);
    const c = cube();
    expect(isClosed({ positions: c.positions, cells: c.cells.slice(0, c.cells.length - 3) })).toBe(false);
    // The models, as the helper counts their edges: the teapot package's is open (64 directed
    // edges without a twin); the bunny package's, welded, is closed.
    const pot = await teapot(), rabbit = await bunny();
    expect(edgeReport(pot.cells)).toEqual({ unmatched: 64, repeated: 0 });
    expect(isClosed(pot)).toBe(false);
    expect(edgeReport(rabbit.cells)).toEqual({ unmatched: 0, repeated: 0 });
    expect(isClosed(rabbit)).toBe(true);
  });

  it('is false for the unwelded triangle soup of a closed shape (no edge shares vertices)', () => {
    const m = cube();
    const soup = { positions: new Float32Array(m.cells.length * 3), cells: new Uint32Array(m.cells.length) };
    for (let k = 0; k < m.cells.length; k++) { soup.positions.set(m.positions.subarray(m.cells[k] * 3, m.cells[k] * 3 + 3), k * 3); soup.cells[k] = k; }
    expect(isClosed(soup)).toBe(false);
    expect(isClosed(weld(soup))).toBe(true); // welded back, closed again
  });

  it('is false for a face turned the wrong way (an edge used twice in one direction) and for a face given twice', () => {
    const c = TETRA.cells.slice();
    [c[1], c[2]] = [c[2], c[1]];
    expect(isClosed({ positions: TETRA.positions, cells: c })).toBe(false);
    expect(isClosed({ positions: TETRA.positions, cells: Uint32Array.from([...TETRA.cells, 0, 2, 1]) })).toBe(false);
  });

  it('is false for a degenerate face with a repeated vertex, and for no faces at all', () => {
    // One face (a, a, b) alone: its edges a->b and b->a are each other's twins and a->a its own,
    // so an edge count alone would call it closed; it has no area and no inside.
    expect(edgeReport([0, 0, 1])).toEqual({ unmatched: 0, repeated: 0 });
    expect(isClosed(mesh([0, 0, 0, 1, 0, 0], [0, 0, 1]))).toBe(false);
    expect(isClosed(mesh([0, 0, 0, 1, 0, 0], [0, 0, 1, 1, 0, 0]))).toBe(false);
    expect(isClosed(mesh([0, 0, 0, 1, 0, 0, 0, 1, 0], []))).toBe(false);
  });

  it('agrees with the helper\'s edge count on 300 closed meshes broken at random (a face dropped, turned or doubled)', () => {
    const r = rng(31);
    const shapes = [cube(), sphere({ segments: 8, rings: 4 }), torus({ segments: 8, sides: 4 }), TETRA];
    let closed = 0, open = 0;
    for (let t = 0; t < 300; t++) {
      const m = shapes[t % shapes.length];
      const cells = Array.from(m.cells);
      const F = cells.length / 3;
      const f = Math.floor(r() * F) * 3;
      const kind = Math.floor(r() * 4); // 0: untouched, 1: drop, 2: turn, 3: double
      if (kind === 1) cells.splice(f, 3);
      if (kind === 2) [cells[f + 1], cells[f + 2]] = [cells[f + 2], cells[f + 1]];
      if (kind === 3) cells.push(cells[f], cells[f + 1], cells[f + 2]);
      const { unmatched, repeated } = edgeReport(cells);
      const want = unmatched === 0 && repeated === 0;
      expect(isClosed({ positions: m.positions, cells: Uint32Array.from(cells) }), `shape ${t % shapes.length}, change ${kind} at face ${f / 3}`).toBe(want);
      if (want) closed++; else open++;
    }
    expect(closed).toBeGreaterThan(50);
    expect(open).toBeGreaterThan(150);
  });
});
