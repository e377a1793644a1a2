// The OBJ reader's `vn` normals: what parseOBJ keeps of them, what withNormals draws from them,
// and what a file whose normals cannot be used gets instead.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseOBJ } from '../../../src/mesh/obj.js';
import { loadMesh } from '../../../src/mesh/load.js';
import { withNormals } from '../../../src/mesh/prepare.js';
import { faceNormals } from '../../../src/mesh/normals.js';
import { readScene } from '../../../src/scene/scene.js';

const fixture = (name) => readFileSync(new URL(`../../fixtures/${name}`, import.meta.url), 'utf8');
const vec = (a, i) => [...a.subarray(i * 3, i * 3 + 3)];
const load = async (text, normals, mesh = {}) => {
  const scene = readScene({ mesh: { obj: 'x.obj', fit: false, ...mesh }, ...(normals ? { normals } : {}) });
  return withNormals(await loadMesh(scene.mesh, { readText: async () => text }), scene.normals);
};

describe('parseOBJ keeps the file\'s normals', () => {
  it('as values and, for each corner of each triangle, the vn it names', () => {
    const m = parseOBJ(fixture('cube-vn.obj'));
    expect(m.normalCount).toBe(6);
    expect(m.normalsIssue).toBeNull();
    expect([...m.fileNormals.values]).toEqual([1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1]);
    expect(m.fileNormals.corners.length).toBe(m.cells.length);
    // The quad `f 2//1 3//1 7//1 6//1` fans into two triangles whose six corners all name vn 1.
    expect([...m.fileNormals.corners.subarray(0, 6)]).toEqual([0, 0, 0, 0, 0, 0]);
    expect([...m.fileNormals.corners.subarray(6, 12)]).toEqual([1, 1, 1, 1, 1, 1]);
    expect(m.positions.length / 3).toBe(8); // positions stay welded
  });

  it('follows negative (relative) normal indices', () => {
    const m = parseOBJ('v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 1 0 0\nf 1//-2 2//-1 3//-2\n');
    expect([...m.fileNormals.corners]).toEqual([0, 1, 0]);
  });

  it('has none when the file has no vn references, without a word', () => {
    const m = parseOBJ('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
    expect(m.fileNormals).toBeNull();
    expect(m.normalsIssue).toBeNull();
    expect(m.warnings).toEqual([]);
  });

  it('reads a file whose faces name normals it never defines (catmark_torus_creases0.obj), naming the first line', () => {
    const m = parseOBJ(fixture('normals-missing.obj'), { source: 'normals-missing.obj' });
    expect(m.cells.length / 3).toBe(12);
    expect(m.fileNormals).toBeNull();
    expect(m.normalsIssue.line).toBe(13);
    expect(m.normalsIssue.reason).toMatch(/^face vertex 1 refers to normal 2, but only 0 are defined so far \(24 face vertices name undefined normals, this is the first\): the file's normals are not used; normals are computed$/);
    expect(m.warnings).toEqual([]); // the reader's own warnings: the issue is the scene's to raise
    // One normal out of range among defined ones is the same: read, issue at its line.
    const one = parseOBJ('v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//2 2//1 3//1\n');
    expect(one.normalsIssue).toEqual({ line: 5, reason: expect.stringMatching(/^face vertex 1 refers to normal 2, but only 1 are defined so far: /) });
  });

  it('has none when some face vertices name no normal, or a used normal has no length', () => {
    const partial = parseOBJ('v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 2 4 3\n');
    expect(partial.fileNormals).toBeNull();
    expect(partial.normalsIssue).toEqual({ line: 7, reason: expect.stringMatching(/^3 face vertices \(the first here\) name no normal, while 3 do/) });
    const zero = parseOBJ('v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 0\nf 1//1 2//2 3//1\n');
    expect(zero.fileNormals).toBeNull();
    expect(zero.normalsIssue).toEqual({ line: 5, reason: expect.stringMatching(/zero length/) });
    // An unused zero-length vn is harmless.
    expect(parseOBJ('v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 0\nf 1//1 2//1 3//1\n').fileNormals).not.toBeNull();
  });
});

describe('withNormals draws the file\'s normals', () => {
  it('keeps a cube with one vn per face hard: one vertex per face corner, each with its face\'s normal', async () => {
    const m = await load(fixture('cube-vn.obj'));
    expect(m.normalsSource).toBe('file');
    expect(m.positions.length / 3).toBe(24);
    expect(m.split).toBe(16);
    const fn = faceNormals(m.positions, m.cells);
    for (let c = 0; c < m.cells.length; c++) {
      const n = vec(m.normals, m.cells[c]), f = vec(fn, (c / 3) | 0);
      n.forEach((x, k) => expect(x).toBeCloseTo(f[k], 6));
    }
    expect(m.closed).toBe(true); // the split cube is the closed cube: back faces may be culled
  });

  it('draws deliberately wrong normals as given (made unit length), not the surface\'s', async () => {
    // A triangle in z = 0 whose file normals tilt every which way, one of them twice too long.
    const text = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1 0 0\nvn 0 2 0\nvn 0 -0.6 0.8\nf 1//1 2//2 3//3\n';
    const m = await load(text);
    expect(m.normalsSource).toBe('file');
    expect([...m.normals]).toEqual([1, 0, 0, 0, 1, 0, 0, -0.6, 0.8].map(Math.fround));
    // The computed normal would be the face's, +z, at all three.
    const computed = await load(text, { source: 'computed' });
    expect([...computed.normals]).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
  });

  it('shares a vertex where its corners name equal normals, however many vn lines spell them', async () => {
    // Two triangles sharing the edge 2-3, each corner with its own vn line, all (0, 0, 1).
    const text = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n' + 'vn 0 0 1\n'.repeat(6) + 'f 1//1 2//2 3//3\nf 2//4 4//5 3//6\n';
    const m = await load(text);
    expect(m.positions.length / 3).toBe(4);
    expect(m.split).toBe(0);
    expect([...m.cells]).toEqual([0, 1, 2, 1, 3, 2]);
  });

  it('computes normals on the welded mesh when asked, ignoring the file\'s', async () => {
    const m = await load(fixture('cube-vn.obj'), { source: 'computed', creaseAngle: null, weighting: 'unweighted' });
    expect(m.normalsSource).toBe('computed');
    expect(m.positions.length / 3).toBe(8);
    // Each corner gets the lecture's average of its faces' normals: the diagonal, for a cube cut into two triangles a face.
    for (let v = 0; v < 8; v++) {
      const p = vec(m.positions, v), n = vec(m.normals, v);
      expect(n[0] * p[0] + n[1] * p[1] + n[2] * p[2]).toBeGreaterThan(0.9 * Math.sqrt(3));
    }
  });

  it('falls back to computed normals with one warning for catmark_torus_creases0.obj-like files', async () => {
    const m = await load(fixture('normals-missing.obj'));
    expect(m.normalsSource).toBe('computed');
    expect(m.normalsFallback).toMatch(/unusable/);
    expect(m.warningCount).toBe(1);
    expect(m.warnings).toEqual([{ line: 13, reason: expect.stringMatching(/refers to normal 2/) }]);
    // An OBJ without normals gets the modeller's default: smooth by angle, hard past 30 degrees,
    // so this cube keeps its edges: 24 vertices.
    expect(m.positions.length / 3).toBe(24);
    // Asked to compute, the file's broken references are no one's business: no warning.
    expect((await load(fixture('normals-missing.obj'), { source: 'computed' })).warnings).toEqual([]);
  });
});
