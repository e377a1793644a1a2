import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseOBJ, OBJError, weld } from '../../src/index.js';

describe('parseOBJ', () => {
  it('reads v and f lines into typed arrays, 0-based', () => {
    const m = parseOBJ('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
    expect(m.positions).toBeInstanceOf(Float32Array);
    expect(m.cells).toBeInstanceOf(Uint32Array);
    expect([...m.positions]).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect([...m.cells]).toEqual([0, 1, 2]);
  });

  it('fan-triangulates polygons: v0 v1 v2, v0 v2 v3, ...', () => {
    const m = parseOBJ('v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\nf 1 2 3 4 5\n');
    expect([...m.cells]).toEqual([0, 1, 2, 0, 2, 3, 0, 3, 4]);
  });

  it('accepts every face index form and uses the position index', () => {
    const text = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1 2/1 3/1\nf 1//1 2//1 3//1\nf 1/1/1 2/1/1 3/1/1\n';
    expect([...parseOBJ(text).cells]).toEqual([0, 1, 2, 0, 1, 2, 0, 1, 2]);
  });

  it('counts negative indices back from the last vertex read', () => {
    const m = parseOBJ('v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -3 -1\n');
    expect([...m.cells]).toEqual([0, 1, 2, 0, 1, 3]);
  });

  it('skips comments, blank lines, CRLF and statements it does not use', () => {
    const text = '# a comment\r\n\r\nmtllib x.mtl\r\no thing\r\ng group\r\ns 1\r\nusemtl red\r\nv 0 0 0 # trailing\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n';
    expect([...parseOBJ(text).cells]).toEqual([0, 1, 2]);
  });

  it.each([
    ['v 0 0\nf 1 1 1\n', 1, /3 coordinates/],
    ['v 0 0 nope\n', 1, /not a finite number/],
    ['v 0 0 0\nv 1 0 0\nf 1 2\n', 3, /at least 3 vertices/],
    ['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n', 4, /vertex 4, but only 3/],
    ['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n', 4, /not a valid index/],
    ['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n', 4, /refers to vertex -4/],
    ['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n', 4, /not a valid index/],
  ])('rejects %j at line %i', (text, line, reason) => {
    let err;
    try { parseOBJ(text, { source: 'bad.obj' }); } catch (e) { err = e; }
    expect(err).toBeInstanceOf(OBJError);
    expect(err.line).toBe(line);
    expect(err.reason).toMatch(reason);
    expect(err.message).toMatch(new RegExp(`^bad\\.obj: line ${line}: `));
  });

  it('rejects a file with no faces', () => {
    expect(() => parseOBJ('v 0 0 0\n')).toThrow(/no faces/);
  });

  it('reads the dodecahedron in models/: 12 pentagons, 36 triangles, all outward', () => {
    const m = weld(parseOBJ(readFileSync(new URL('../../models/dodecahedron.obj', import.meta.url), 'utf8')));
    expect(m.positions.length / 3).toBe(20);
    expect(m.cells.length / 3).toBe(36);
    for (let c = 0; c < m.cells.length; c += 3) {
      const p = [0, 1, 2].map((k) => [...m.positions.subarray(m.cells[c + k] * 3, m.cells[c + k] * 3 + 3)]);
      const v1 = p[1].map((x, k) => x - p[0][k]), v2 = p[2].map((x, k) => x - p[0][k]);
      const n = [v1[1] * v2[2] - v1[2] * v2[1], v1[2] * v2[0] - v1[0] * v2[2], v1[0] * v2[1] - v1[1] * v2[0]];
      const centroid = [0, 1, 2].map((k) => (p[0][k] + p[1][k] + p[2][k]) / 3);
      expect(n[0] * centroid[0] + n[1] * centroid[1] + n[2] * centroid[2]).toBeGreaterThan(0);
    }
  });
});

describe('weld', () => {
  it('merges vertices at the same position and remaps the faces', () => {
    const m = weld({ positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]), cells: new Uint32Array([0, 1, 2, 3, 5, 4]) });
    expect([...m.positions]).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]);
    expect([...m.cells]).toEqual([0, 1, 2, 1, 3, 2]);
  });
});
