// Welding by a tolerance relative to the bounding-box diagonal, and exactly at 0.
import { describe, it, expect } from 'vitest';
import { weld, weldMap, sphere } from '../../src/index.js';

// A sphere cut into triangle soup (every triangle its own 3 vertices), the copies of each
// vertex moved by `jitter` in a direction of their own, and everything scaled by `scale`.
function soup(scale, jitter) {
  const m = sphere({ segments: 16, rings: 8 });
  const positions = new Float32Array(m.cells.length * 3);
  const cells = new Uint32Array(m.cells.length);
  for (let c = 0; c < m.cells.length; c++) {
    for (let k = 0; k < 3; k++) positions[c * 3 + k] = scale * (m.positions[m.cells[c] * 3 + k] + jitter * Math.sin(7 * c + 3 * k));
    cells[c] = c;
  }
  return { positions, cells, expected: m.positions.length / 3 };
}

describe('weld', () => {
  it('merges copies within the tolerance, at any scale (it is relative to the bounding box)', () => {
    // Copies are within 2 * 1e-7 * sqrt(3) of each other on a sphere of diagonal 2 sqrt 3 (1e-7
    // of it); the default 1e-6 merges them, at a millimetre scale and at a kilometre scale.
    for (const scale of [1e-3, 1, 1e3]) {
      const s = soup(scale, 1e-7);
      const w = weld(s);
      expect(w.positions.length / 3).toBe(s.expected);
      expect(w.welded).toBe(s.cells.length - s.expected);
      expect(w.collapsed).toBe(0);
    }
  });

  it('keeps copies farther apart than the tolerance apart, at any scale', () => {
    // Jitter of 1e-4 of the radius: copies are up to ~3e-4 apart, beyond 1e-6 of the diagonal.
    for (const scale of [1e-3, 1e3]) {
      const s = soup(scale, 1e-4);
      expect(weld(s).positions.length / 3).toBeGreaterThan(s.expected);
      expect(weld(s, { tolerance: 1e-3 }).positions.length / 3).toBe(s.expected);
    }
  });

  it('with tolerance 0 merges only equal positions, 0 and -0 alike, and never NaN', () => {
    const positions = new Float32Array([0, 0, 0, -0, 0, 0, 1e-30, 0, 0, NaN, 0, 0, NaN, 0, 0, 1, 1, 1, 1, 1, 1]);
    const w = weld({ positions, cells: new Uint32Array([0, 1, 2, 3, 4, 5, 5, 6, 0]) }, { tolerance: 0 });
    // 0 and -0 merge; 1e-30 does not; the two NaN vertices stay two; (1,1,1) twice merges.
    expect(w.positions.length / 3).toBe(5);
    expect([...w.cells]).toEqual([0, 0, 1, 2, 3, 4, 4, 4, 0]);
    expect(w.welded).toBe(2);
    expect(w.collapsed).toBe(2);
  });

  it('keeps the old exact behaviour for weld(mesh) on exact duplicates', () => {
    const m = weld({ positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]), cells: new Uint32Array([0, 1, 2, 3, 5, 4]) });
    expect([...m.positions]).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]);
    expect([...m.cells]).toEqual([0, 1, 2, 1, 3, 2]);
  });

  it('drops the triangles that welding collapsed when asked', () => {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 1e-9, 0, 0]);
    const cells = new Uint32Array([0, 1, 2, 0, 3, 2]);
    expect(weld({ positions, cells }).cells.length).toBe(6);
    const w = weld({ positions, cells }, { dropCollapsed: true });
    expect([...w.cells]).toEqual([0, 1, 2]);
    expect(w.collapsed).toBe(1);
  });

  it('merges each vertex into the nearest representative, not a chain', () => {
    // 0, 0.6h, 1.2h along x (h the tolerance): 0.6h joins 0, 1.2h is 1.2h from 0 and stays.
    // h is the documented default, 1e-6 of the diagonal, written out (not read from
    // WELD_TOLERANCE, so a wrong constant cannot move the offsets with it).
    const h = 1e-6 * 10; // the diagonal is 10 (the last vertex is at x = 10)
    const positions = new Float32Array([0, 0, 0, 0.6 * h, 0, 0, 1.2 * h, 0, 0, 10, 0, 0]);
    const { remap, count } = weldMap(positions);
    expect(count).toBe(3);
    expect([...remap]).toEqual([0, 0, 1, 2]);
  });

  // The documented default (src/mesh/weld.js, docs/meshes.md): 1e-6 of the bounding-box
  // diagonal. Absolute numbers, at three scales: a pair half that apart merges, a pair 1.5 times
  // that apart stays two (a tolerance 10x too large would merge it, 10x too small would not
  // merge the first).
  it.each([1e-3, 1, 1e3])('merges a pair 0.5e-6 of the diagonal apart and keeps one 1.5e-6 apart (scale %s)', (scale) => {
    const D = 10 * scale; // the diagonal: the far vertex at x = D
    const pair = (gap) => new Float32Array([0, 0, 0, gap, 0, 0, D, 0, 0]);
    const near = weldMap(pair(0.5e-6 * D));
    expect(near.count).toBe(2);
    expect([...near.remap]).toEqual([0, 0, 1]);
    const apart = weldMap(pair(1.5e-6 * D));
    expect(apart.count).toBe(3);
    expect([...apart.remap]).toEqual([0, 1, 2]);
    // weld itself (the default of its options, not only weldMap's) keeps the pair apart too.
    expect(weld({ positions: pair(1.5e-6 * D), cells: new Uint32Array([0, 1, 2]) }).welded).toBe(0);
    expect(weld({ positions: pair(0.5e-6 * D), cells: new Uint32Array([0, 1, 2]) }).welded).toBe(1);
  });

  it('rejects a negative or non-finite tolerance', () => {
    expect(() => weld({ positions: new Float32Array(9), cells: new Uint32Array(3) }, { tolerance: -1 })).toThrow(/tolerance/);
    expect(() => weld({ positions: new Float32Array(9), cells: new Uint32Array(3) }, { tolerance: NaN })).toThrow(/tolerance/);
  });

  it('is linear: 100,000 copies of one point, or of points on a line, weld at once', () => {
    const same = new Float32Array(300000).fill(0.5);
    expect(weldMap(same).count).toBe(1);
    const line = new Float32Array(300000);
    for (let v = 0; v < 100000; v++) line[v * 3] = v % 1000; // 1000 distinct points, 100 copies each
    expect(weldMap(line, 0).count).toBe(1000);
    expect(weldMap(line).count).toBe(1000);
  });
});
