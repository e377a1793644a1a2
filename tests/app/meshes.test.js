// The app's CPU meshes: read once per entry (Back and Forward do not reload), read anew when a
// file's text changes, prepared once per entry and normals, with counts and bounds worked out by hand.
import { describe, it, expect } from 'vitest';
import { createMeshes } from '../../src/app/meshes.js';
import { readScene } from '../../src/scene/scene.js';

// A tetrahedron with outward faces, its vertices at the corners of the unit box's octants.
const TETRA = 'v 1 1 1\nv 1 -1 -1\nv -1 1 -1\nv -1 -1 1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n';

function setup() {
  const reads = [];
  const texts = { 'tetra.obj': TETRA };
  const meshes = createMeshes({ readText: async (name) => { reads.push(name); return texts[name]; } });
  return { meshes, reads, texts };
}
const sceneOf = (mesh) => readScene({ mesh });

describe('createMeshes', () => {
  it('reads a file once for an entry, and again after forget', async () => {
    const { meshes, reads } = setup();
    const spec = { obj: 'tetra.obj', fit: false };
    const a = await meshes.load(spec);
    expect(await meshes.load({ ...spec })).toBe(a);
    expect(meshes.has(spec)).toBe(true);
    expect(reads).toEqual(['tetra.obj']);
    meshes.forget('tetra.obj');
    expect(meshes.has(spec)).toBe(false);
    expect(await meshes.load(spec)).not.toBe(a);
    expect(reads).toEqual(['tetra.obj', 'tetra.obj']);
  });

  it('prepares a mesh once per entry and normals, with its counts, bounds and closedness', async () => {
    const { meshes } = setup();
    const scene = sceneOf({ obj: 'tetra.obj', fit: false });
    const spec = scene.mesh; // as the scene reads it (its defaults filled in)
    expect(meshes.current).toBe(null);
    await meshes.load(spec);
    const m = meshes.prepared(scene);
    expect(meshes.prepared(scene)).toBe(m);
    expect(meshes.current).toBe(m);
    expect([m.triangleCount, m.closed]).toEqual([4, true]);
    // Each corner of the box holds one vertex: centre 0, radius √3 (the box's half-diagonal) or
    // less if the bounds are a tighter sphere; never less than the farthest vertex's distance.
    expect(m.bounds.center.map((x) => Math.abs(x))).toEqual([0, 0, 0]);
    expect(m.bounds.radius).toBeCloseTo(Math.sqrt(3), 9);
    expect(m.faceNormals.length).toBe(4 * 3);
    // Creases at 30° (the default): every edge is one (the faces meet at 109.5°), 3 corners per face.
    expect(m.vertexCount).toBe(12);
    const smooth = meshes.prepared({ ...scene, normals: { ...scene.normals, creaseAngle: null } });
    expect(smooth).not.toBe(m);
    expect(smooth.id).toBeGreaterThan(m.id);
    expect(smooth.vertexCount).toBe(4);
  });

  it('says how far a sphere\'s normals are from the true ones, and rejects an entry it cannot read', async () => {
    const { meshes } = setup();
    const scene = sceneOf({ shape: 'sphere', segments: 8, rings: 4, radius: 1, fit: false });
    await meshes.load(scene.mesh);
    const m = meshes.prepared(scene);
    expect(m.notes.join('; ')).toMatch(/off the true one: .*° mean, .*° max at the vertices, .*° max across the faces/);
    await expect(meshes.load({ obj: 'missing.obj', fit: false })).rejects.toThrow();
    expect(meshes.current).toBe(m);
  });
});
