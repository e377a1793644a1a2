// Winding: the signed volume says which way a closed mesh's triangles turn, and mesh.winding
// turns an inside-out OBJ the lab's way (counter-clockwise from outside).
import { describe, it, expect } from 'vitest';
import { signedVolume, flipCells, orient, WINDINGS } from '../../src/mesh/winding.js';
import { cube } from '../../src/mesh/cube.js';
import { sphere } from '../../src/mesh/sphere.js';
import { loadMesh } from '../../src/mesh/load.js';
import { withNormals } from '../../src/mesh/prepare.js';
import { formatOBJ } from '../../src/mesh/obj-write.js';
import { readScene, SceneError } from '../../src/scene/scene.js';
import { createHeadlessContext, destroyHeadless } from '../../src/headless/headless-gl.js';
import { renderScene } from '../../src/headless/render-figure.js';
import { exportedSphere } from '../helpers/mesh.js';
import { boundingDiagonal } from '../../src/mesh/bounds.js';

const translated = ({ positions, cells }, t) => ({ positions: positions.map((x, i) => x + t[i % 3]), cells });
// A tetrahedron's faces, counter-clockwise from outside for corners 0, x, y, z.
const TETRA_CELLS = new Uint32Array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]);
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

  it('gives no sign to a closed flat mesh whose volume is rounding, either way round', () => {
    // A tetrahedron squashed into a tilted plane far from the origin: closed and consistent,
    // enclosing nothing, but its float32 corners are a little off the plane, so its volume is
    // a few 1e-9, not zero; one of its two windings reads negative.
    const u = [0.6, 0.8, 0], w = [-0.48, 0.36, 0.8], c = [3.3, -2.7, 1.9];
    const flat = [[1, 0], [-0.5, 0.9], [-0.4, -0.8], [0.1, 0.05]];
    const positions = new Float32Array(flat.flatMap(([a, b]) => [0, 1, 2].map((i) => c[i] + a * u[i] + b * w[i])));
    const tetra = { positions, cells: TETRA_CELLS };
    const d = boundingDiagonal(positions);
    const volumes = [];
    for (const m of [tetra, flipped(tetra)]) {
      const { mesh, info } = orient(m);
      volumes.push(info.volume);
      // What this test is about: not zero, but far below any real enclosed volume (a billionth of d^3).
      expect(info.volume).not.toBe(0);
      expect(Math.abs(info.volume)).toBeLessThan(1e-9 * d * d * d);
      expect(info).toMatchObject({ closed: true, flipped: false, warning: null });
      expect(mesh).toBe(m);
    }
    expect(Math.min(...volumes)).toBeLessThan(0);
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

// A UV sphere as exporters write it (each pole repeated per segment, the seam twice, a zero-area
// triangle per pole quad; the south pole's copies a few 1e-17 apart, as sin(pi) leaves them):
// closed once its positions are welded and its zero-area triangles set aside.
describe('winding "auto" on a UV sphere with repeated pole vertices', () => {
  const ccw = exportedSphere({ segments: 16, rings: 8 });
  const cw = flipped(ccw);

  it('is closed, kept counter-clockwise, and its clockwise twin is turned back with one warning', () => {
    const a = orient(ccw), b = orient(cw);
    expect(a.info).toMatchObject({ closed: true, flipped: false, warning: null });
    expect(a.mesh).toBe(ccw);
    expect(b.info).toMatchObject({ closed: true, flipped: true });
    expect(b.info.volume).toBeCloseTo(-signedVolume(ccw), 12);
    expect(b.info.warning.reason).toMatch(/^the mesh is closed and inside-out/);
    expect([...b.mesh.cells]).toEqual([...ccw.cells]);
  });

  it('draws both windings byte for byte alike, headless, with one warning for the clockwise file', async () => {
    const files = { 'ccw.obj': formatOBJ(ccw), 'cw.obj': formatOBJ(cw) };
    const readText = async (p) => files[p];
    const scene = (obj, shading) => readScene({
      mesh: { obj }, camera: { eye: [0.8, 1.6, 2.6], at: [0, 0, 0], up: [0, 1, 0] },
      lights: [{ type: 'point', position: [2, 3, 2] }], shading,
    });
    const SIZE = 64;
    const gl = createHeadlessContext(SIZE, SIZE);
    try {
      for (const shading of ['flat', 'gouraud', 'phong']) {
        const [A, B] = [scene('ccw.obj', shading), scene('cw.obj', shading)];
        const meshA = withNormals(await loadMesh(A.mesh, { readText }), A.normals);
        const meshB = withNormals(await loadMesh(B.mesh, { readText }), B.normals);
        expect(meshA.warnings.filter((w) => /inside-out/.test(w.reason))).toEqual([]);
        expect(meshB.warnings.filter((w) => /inside-out/.test(w.reason))).toHaveLength(1);
        expect(meshB.winding).toMatchObject({ closed: true, flipped: true });
        const imgA = await renderScene(A, { width: SIZE, height: SIZE, gl, mesh: meshA });
        const imgB = await renderScene(B, { width: SIZE, height: SIZE, gl, mesh: meshB });
        let lit = 0;
        for (let i = 0; i < imgA.data.length; i += 4) if (imgA.data[i] > 40) lit++;
        expect(lit, 'the sphere is drawn and lit').toBeGreaterThan(SIZE * SIZE * 0.1);
        expect(Buffer.compare(Buffer.from(imgA.data), Buffer.from(imgB.data)), shading).toBe(0);
      }
    } finally {
      destroyHeadless(gl);
    }
  });

  it('never flips an open hemisphere, whichever way it is written, repeated poles and all', () => {
    const north = exportedSphere({ segments: 16, rings: 8, bands: 4 });
    for (const m of [north, flipped(north)]) {
      for (const winding of ['auto', 'ccw']) {
        const { mesh, info } = orient(m, winding);
        expect(info).toMatchObject({ closed: false, volume: null, flipped: false, warning: null });
        expect(mesh).toBe(m);
      }
    }
    // Nor a closed sphere with one real triangle taken out.
    const holed = { positions: cw.positions, cells: cw.cells.slice(3 * 40, cw.cells.length) };
    expect(orient(holed).info).toMatchObject({ closed: false, flipped: false });
  });
});
