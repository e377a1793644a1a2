// Crease splitting: hard edges where faces meet at more than the crease angle.
import { describe, it, expect } from 'vitest';
import { cube, sphere, torus, splitCreases, vertexNormals, faceNormals, teapotFromPatches, WEIGHTINGS } from '../../src/index.js';

const vec = (arr, i) => [arr[i * 3], arr[i * 3 + 1], arr[i * 3 + 2]];

describe('splitCreases', () => {
  it('gives the cube 24 vertices with its 6 axis normals: 16 split, 12 crease edges', () => {
    const c = splitCreases(cube(), { angle: 30 });
    expect(c.positions.length / 3).toBe(24);
    expect(c.split).toBe(16);
    expect(c.creases).toBe(12);
    // Every copy sits where its original is.
    for (let w = 0; w < 24; w++) expect(vec(c.positions, w)).toEqual(vec(cube().positions, c.origin[w]));
    const fn = faceNormals(c.positions, c.cells);
    for (const weighting of WEIGHTINGS) {
      const n = vertexNormals(c.positions, c.cells, { weighting });
      for (let f = 0; f < 12; f++) {
        const round = (x) => Math.round(x * 1e6) / 1e6 + 0; // + 0 turns -0 into 0
        for (let k = 0; k < 3; k++) expect(vec(n, c.cells[f * 3 + k]).map(round)).toEqual(vec(fn, f).map(round));
      }
    }
  });

  it('splits nothing on smooth shapes, or at 180 degrees', () => {
    for (const m of [sphere({ segments: 32, rings: 16 }), torus({ segments: 32, sides: 16 })]) {
      const s = splitCreases(m, { angle: 30 });
      expect(s.split).toBe(0);
      expect(s.creases).toBe(0);
      expect(s.cells).toEqual(m.cells);
    }
    expect(splitCreases(cube(), { angle: 180 }).split).toBe(0);
  });

  it('cuts by the angle between face normals: the cube\'s 90 deg edges split below 90 and not above', () => {
    expect(splitCreases(cube(), { angle: 89 }).creases).toBe(12);
    expect(splitCreases(cube(), { angle: 91 }).creases).toBe(0);
    // At 0 deg only coplanar faces stay joined: the two triangles of each cube face.
    expect(splitCreases(cube(), { angle: 0 }).split).toBe(16);
  });

  it('finds the teapot\'s hard edges at a fine tessellation (the rim, the knob, the spout\'s tip)', () => {
    const m = teapotFromPatches({ tessellation: 16 });
    const s = splitCreases(m, { angle: 30 });
    expect(s.split).toBeGreaterThan(0);
    expect(s.creases).toBeGreaterThan(16 * 4); // at least the rim's lip, all the way round
    // ...and still no NaN or zero normal after splitting.
    const n = vertexNormals(s.positions, s.cells, { weighting: 'angle' });
    for (let v = 0; v < n.length; v += 3) expect(Math.hypot(n[v], n[v + 1], n[v + 2])).toBeCloseTo(1, 5);
  });

  it('leaves degenerate faces on their original vertices and never splits through them', () => {
    // Two coplanar triangles sharing edge 1-2, and a zero-area triangle on the same edge.
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]);
    const cells = new Uint32Array([0, 1, 2, 2, 1, 3, 1, 2, 2]);
    const s = splitCreases({ positions, cells }, { angle: 10 });
    expect(s.split).toBe(0);
    expect([...s.cells]).toEqual([...cells]);
  });

  it('rejects an angle outside 0..180', () => {
    expect(() => splitCreases(cube(), { angle: -1 })).toThrow(/angle/);
    expect(() => splitCreases(cube(), { angle: NaN })).toThrow(/angle/);
  });
});
