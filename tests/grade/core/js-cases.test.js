// The cases a JS exercise is graded on (src/grade/core/js-cases.js): a seeded generator gives
// the same input every run, each kind of case entry becomes the calls it describes, a bad entry
// is refused by name, and typed arrays travel as plain data.
import { describe, it, expect } from 'vitest';
import { seeded, caseCalls, encodeArgs } from '../../../src/grade/core/js-cases.js';

describe('seeded', () => {
  it('the same seed gives the same numbers in [0, 1); another seed others', () => {
    const a = seeded(7), b = seeded(7), c = seeded(8);
    const xs = Array.from({ length: 100 }, a);
    expect(Array.from({ length: 100 }, b)).toEqual(xs);
    expect(Array.from({ length: 100 }, c)).not.toEqual(xs);
    expect(xs.every((x) => x >= 0 && x < 1)).toBe(true);
    expect(new Set(xs).size).toBe(100);
  });
});

describe('caseCalls', () => {
  it('a "call" is that one call, its expectation kept', () => {
    expect(caseCalls({ name: 'c', call: [[1, 2, 3], [1, 2, 3], [0, 1, 0]], expect: 'throws' }, { args: 'camera' })).toEqual({ calls: [[[1, 2, 3], [1, 2, 3], [0, 1, 0]]], expect: 'throws' });
    expect(caseCalls({ name: 'c', call: [1] }).expect).toBe('values');
  });

  it('a lab mesh: the welded cube is 8 corners and 12 triangles', () => {
    const { calls: [[positions, cells]] } = caseCalls({ name: 'c', mesh: { shape: 'cube' } });
    expect(positions.length).toBe(8 * 3);
    expect(cells.length).toBe(12 * 3);
  });

  it('a soup of triangles: `count` triangles of their own corners, inside [-2, 2]^3, the same for a seed', () => {
    const spec = { name: 't', generate: 'triangles', seed: 3, count: 5 };
    const { calls: [[positions, cells]] } = caseCalls(spec);
    expect(positions.length).toBe(45);
    expect(Array.from(cells)).toEqual([...Array(15).keys()]);
    expect(Array.from(positions).every((x) => x >= -2 && x <= 2)).toBe(true);
    expect(caseCalls(spec).calls[0][0]).toEqual(positions);
    expect(caseCalls({ ...spec, seed: 4 }).calls[0][0]).not.toEqual(positions);
  });

  it('degenerate: a repeated corner, a triangle on one point, collinear corners and an unused vertex', () => {
    const { calls: [[positions, cells]] } = caseCalls({ name: 'd', generate: 'degenerate', seed: 5 });
    const tris = [];
    for (let k = 0; k < cells.length; k += 3) tris.push([cells[k], cells[k + 1], cells[k + 2]]);
    expect(tris.some(([a, b, c]) => a !== b && b === c)).toBe(true);
    expect(tris.some(([a, b, c]) => a === b && b === c)).toBe(true);
    const p = (i) => [positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]];
    const collinear = tris.some(([a, b, c]) => {
      if (a === b || b === c || a === c) return false;
      const [u, v] = [p(b).map((x, i) => x - p(a)[i]), p(c).map((x, i) => x - p(a)[i])];
      return Math.hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]) < 1e-6;
    });
    expect(collinear).toBe(true);
    const used = new Set(cells);
    expect(used.size).toBeLessThan(positions.length / 3);
  });

  it('cameras: `count` calls of (eye, at, up), eye clear of at', () => {
    const { calls } = caseCalls({ name: 'k', generate: 'cameras', seed: 11, count: 6 }, { args: 'camera' });
    expect(calls.length).toBe(6);
    for (const [eye, at, up] of calls) {
      expect([eye.length, at.length, up.length]).toEqual([3, 3, 3]);
      expect(Math.hypot(eye[0] - at[0], eye[1] - at[1], eye[2] - at[2])).toBeGreaterThanOrEqual(0.5);
    }
  });

  it('refuses a bad entry by the case\'s name', () => {
    expect(() => caseCalls({ name: 'bad', mesh: { shape: 'teapot' } })).toThrow(/case "bad": mesh.shape must be one of/);
    expect(() => caseCalls({ name: 'bad', generate: 'spirals' })).toThrow(/case "bad": needs "mesh", "generate"/);
    expect(() => caseCalls({ name: 'bad', mesh: { shape: 'cube' } }, { args: 'camera' })).toThrow(/case "bad": a camera function's case needs "generate": "cameras"/);
  });
});

describe('encodeArgs', () => {
  it('turns typed arrays into { typed, data } and leaves the rest', () => {
    expect(encodeArgs([new Uint32Array([1, 2]), [0.5], 3])).toEqual([{ typed: 'Uint32Array', data: [1, 2] }, [0.5], 3]);
    expect(JSON.parse(JSON.stringify(encodeArgs([new Float32Array([0.25])])))).toEqual([{ typed: 'Float32Array', data: [0.25] }]);
  });
});
