// withNormals: the normals the scene asks for, where they come from, and the caption's line.
import { describe, it, expect } from 'vitest';
import { withNormals, splitByFileNormals, normalsCaption } from '../../src/mesh/prepare.js';
import { loadMesh } from '../../src/mesh/load.js';
import { cube } from '../../src/mesh/cube.js';
import { readScene } from '../../src/scene/scene.js';

const prepared = async (input, readText) => {
  const scene = readScene(input);
  return { scene, mesh: withNormals(await loadMesh(scene.mesh, { readText }), scene.normals) };
};

describe('splitByFileNormals', () => {
  it('gives each (vertex, normal) pair its own vertex, keeping the first pair of each vertex at its index', () => {
    // Two triangles sharing vertices 0 and 2; the second names another normal at vertex 2.
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]);
    const cells = new Uint32Array([0, 1, 2, 1, 3, 2]);
    const values = new Float32Array([0, 0, 1, 0, 0, 2, 1, 0, 0]); // vn 1 and vn 2 are the same direction, not the same value
    const s = splitByFileNormals(positions, cells, { values, corners: new Uint32Array([0, 0, 0, 0, 0, 2]) });
    expect(s.split).toBe(1);
    expect([...s.cells]).toEqual([0, 1, 2, 1, 3, 4]);
    expect([...s.positions.subarray(12, 15)]).toEqual([0, 1, 0]); // vertex 4 copies vertex 2
    expect([...s.normals.subarray(6, 9)]).toEqual([0, 0, 1]);
    expect([...s.normals.subarray(12, 15)]).toEqual([1, 0, 0]);
  });
});

describe('withNormals', () => {
  it('falls back to computed normals, saying why, when the mesh cannot give the source asked for', () => {
    const file = withNormals(cube(), { source: 'file' });
    expect(file).toMatchObject({ normalsSource: 'computed', normalsFallback: 'the file has none' });
    const analytic = withNormals(cube(), { source: 'analytic' });
    expect(analytic).toMatchObject({ normalsSource: 'computed', normalsFallback: 'this mesh has no closed-form normal' });
    expect(withNormals(cube()).normalsFallback).toBeNull();
  });
});

describe('normalsCaption', () => {
  const text = { 'vn.obj': 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n', 'plain.obj': 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' };
  const readText = async (p) => text[p];
  it.each([
    [{ mesh: { obj: 'vn.obj' } }, 'normals from the file (1 vn)'],
    [{ mesh: { obj: 'plain.obj' } }, 'computed normals: smooth by angle, hard edges past 30° (angle-weighted), as the file has none; plain average: weighting "unweighted", creaseAngle null'],
    [{ mesh: { obj: 'plain.obj' }, normals: { weighting: 'unweighted', creaseAngle: null } }, "computed normals: smooth everywhere (the lecture's plain average), as the file has none"],
    [{ mesh: { shape: 'sphere' } }, "computed normals: smooth everywhere (the lecture's plain average)"],
    [{ mesh: { shape: 'cube' }, normals: { creaseAngle: 45, weighting: 'area' } }, 'computed normals: smooth by angle, hard edges past 45° (area-weighted); plain average: weighting "unweighted", creaseAngle null'],
    [{ mesh: { shape: 'tetrasphere' }, normals: { source: 'analytic' } }, 'analytic normals: the true normal of the tetrasphere, p/|p|'],
  ])('describes %j as %j', async (input, caption) => {
    const { scene, mesh } = await prepared(input, readText);
    expect(normalsCaption(scene, mesh)).toBe(caption);
  });
});
