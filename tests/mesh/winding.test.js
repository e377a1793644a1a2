// Winding: the signed volume says which way a closed mesh's triangles turn, and mesh.winding
// turns an inside-out OBJ the lab's way (counter-clockwise from outside).
import { describe, it, expect } from 'vitest';
import { signedVolume, flipCells, orient, WINDINGS } from '../../src/mesh/winding.js';
import { cube } from '../../src/mesh/cube.js';
import { sphere } from '../../src/mesh/sphere.js';
import { loadMesh } from '../../src/mesh/load.js';
import { withNormals } from '../../src/mesh/prepare.js';
import { formatOBJ } from '../../src/mesh/obj-write.js';
import { readScene, SceneError } from '../../src/scene.js';

const translated = ({ positions, cells }, t) => ({ positions: positions.map((x, i) => x + t[i % 3]), cells });
const flipped = (m) => ({ ...m, cells: flipCells(m.cells) });

// An OBJ text of `mesh` with every face written clockwise: (a, b, c) as (a, c, b).
const cwText = (mesh, normals) => formatOBJ({ positions: mesh.positions, cells: flipCells(mesh.cells), normals });

describe('signedVolume', () => {
  it('is the enclosed volume for counter-clockwise faces, its negative for clockwise ones', () => {
    expect(signedVolume(cube())).toBeCloseTo(8, 10); // [-1, 1]^3
    expect(signedVolume(flipped(cube()))).toBeCloseTo(-8, 10);
    // An inscribed UV sphere: a little less than 4/3 pi.
    const v = signedVolume(sphere({ segments: 64, rings: 32 }));
    expect(v).toBeLessThan((4 / 3) * Math.PI);
    expect(v).toBeGreaterThan(0.99 * (4 / 3) * Math.PI);
  });

  it('does not depend on where the mesh is, even far from the origin', () => {
    // At 1e5 from the origin, float32 positions keep 1/128 of a unit: the cube is still exact.
    expect(signedVolume(translated(cube(), [1e5, -3e4, 7e4]))).toBeCloseTo(8, 6);
  });
});

describe('orient', () => {
  it('flips a closed inside-out mesh back, triangle for triangle, and says so (winding "auto")', () => {
    const ccw = cube();
    const { mesh, info } = orient(flipped(ccw));
    expect(info).toMatchObject({ winding: 'auto', closed: true, flipped: true });
    expect(info.volume).toBeCloseTo(-8, 10);
    expect([...mesh.cells]).toEqual([...ccw.cells]);
    expect(mesh.positions).toEqual(ccw.positions);
    expect(info.warning.line).toBeNull();
    expect(info.warning.reason).toMatch(/^the mesh is closed and inside-out \(signed volume -8\.00 < 0/);
    expect(info.warning.reason).toMatch(/flipped every triangle/);
  });

  it('keeps a counter-clockwise mesh as it is, without a word', () => {
    const ccw = cube();
    const { mesh, info } = orient(ccw);
    expect(mesh).toBe(ccw);
    expect(info).toMatchObject({ closed: true, flipped: false, warning: null });
    expect(info.volume).toBeCloseTo(8, 10);
  });

  it('forces a convention with "ccw" and "cw", warning where it contradicts the volume', () => {
    const ccw = cube(), cw = flipped(cube());
    const keep = orient(cw, 'ccw');
    expect(keep.info.flipped).toBe(false);
    expect(keep.mesh.cells).toBe(cw.cells);
    expect(keep.info.warning.reason).toMatch(/kept as it is because mesh\.winding is "ccw"/);
    const turn = orient(cw, 'cw');
    expect(turn.info).toMatchObject({ flipped: true, warning: null });
    expect([...turn.mesh.cells]).toEqual([...ccw.cells]);
    const wrong = orient(ccw, 'cw');
    expect(wrong.info.flipped).toBe(true);
    expect(wrong.info.warning.reason).toMatch(/turned it inside-out/);
    expect(signedVolume(wrong.mesh)).toBeCloseTo(-8, 10);
  });

  it('leaves open and flat meshes alone under "auto": they have no inside', () => {
    const tri = { positions: new Float32Array([0, 0, 0, 0, 1, 0, 1, 0, 0]), cells: new Uint32Array([0, 1, 2]) }; // clockwise seen from +z
    const open = orient(tri);
    expect(open.info).toMatchObject({ closed: false, volume: null, flipped: false, warning: null });
    expect(orient(tri, 'cw').info.flipped).toBe(true);
    // Two triangles back to back: closed, but enclosing nothing.
    const sheet = { positions: tri.positions, cells: new Uint32Array([0, 1, 2, 0, 2, 1]) };
    expect(orient(sheet).info).toMatchObject({ closed: true, volume: 0, flipped: false, warning: null });
  });

  it('refuses an unknown convention', () => {
    expect(WINDINGS).toEqual(['auto', 'ccw', 'cw']);
    expect(() => orient(cube(), 'left')).toThrow(/auto, ccw, cw/);
  });
});

describe('mesh.winding on an OBJ file', () => {
  const text = { 'ccw.obj': formatOBJ(sphere({ segments: 12, rings: 6 })), 'cw.obj': cwText(sphere({ segments: 12, rings: 6 })) };
  const readText = async (p) => text[p];

  it('reads "auto" by default and names the field when it is bad', () => {
    expect(readScene({ mesh: { obj: 'x.obj' } }).mesh).toEqual({ obj: 'x.obj', fit: true, winding: 'auto' });
    expect(readScene({ mesh: { obj: 'x.obj', winding: 'cw' } }).mesh.winding).toBe('cw');
    let err;
    try { readScene({ mesh: { obj: 'x.obj', winding: 'clockwise' } }); } catch (e) { err = e; }
    expect(err).toBeInstanceOf(SceneError);
    expect(err.field).toBe('mesh.winding');
    expect(err.reason).toMatch(/"auto", "ccw", "cw"/);
    // Built-in shapes are counter-clockwise by construction: no winding key.
    expect(() => readScene({ mesh: { shape: 'sphere', winding: 'cw' } })).toThrow(/mesh\.winding: unknown key/);
  });

  it('gives the clockwise file the same positions and cells as the counter-clockwise one', async () => {
    const ccw = await loadMesh(readScene({ mesh: { obj: 'ccw.obj' } }).mesh, { readText });
    const cw = await loadMesh(readScene({ mesh: { obj: 'cw.obj' } }).mesh, { readText });
    expect(cw.positions).toEqual(ccw.positions);
    expect([...cw.cells]).toEqual([...ccw.cells]);
    expect(ccw.winding).toMatchObject({ closed: true, flipped: false, warning: null });
    expect(ccw.warnings).toEqual([]);
    expect(cw.winding).toMatchObject({ closed: true, flipped: true });
    expect(cw.winding.volume).toBeLessThan(0);
    expect(cw.closed).toBe(true);
    // The warning rides in the mesh's warnings, for the CLI and the caption.
    expect(cw.warningCount).toBe(1);
    expect(cw.warnings).toEqual([cw.winding.warning]);
    // Forced "ccw", the file stays inside-out.
    const kept = await loadMesh(readScene({ mesh: { obj: 'cw.obj', winding: 'ccw' } }).mesh, { readText });
    expect([...kept.cells]).toEqual([...flipCells(ccw.cells)]);
  });

  it('turns the file\'s normals with their corners', async () => {
    const s = sphere({ segments: 12, rings: 6 });
    const normals = s.positions.map((x, i) => (i % 3 === 1 ? x * 0.5 : x)); // any per-vertex normals, not the positions
    const files = { 'ccw.obj': formatOBJ({ ...s, normals }), 'cw.obj': cwText(s, normals) };
    const load = async (p) => withNormals(await loadMesh(readScene({ mesh: { obj: p, fit: false } }).mesh, { readText: async (q) => files[q] }), readScene({ mesh: { obj: p } }).normals);
    const ccw = await load('ccw.obj'), cw = await load('cw.obj');
    expect(ccw.normalsSource).toBe('file');
    expect(cw.normalsSource).toBe('file');
    expect([...cw.cells]).toEqual([...ccw.cells]);
    expect(cw.normals).toEqual(ccw.normals);
  });
});
