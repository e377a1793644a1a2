// The extremes suite (table in ./cases.js): through the JS pipeline (scene reader, normals,
// matrices, the lighting twin) and a headless render in every mode with the debugNaN switch,
// which marks any NaN or overflow the GPU computes with alpha 0.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mat4 } from 'gl-matrix';
import { createHeadlessContext, resizeHeadless, destroyHeadless } from '../../src/headless/headless-gl.js';
import { renderScene, loadSceneMesh } from '../../src/headless/render-figure.js';
import { readScene } from '../../src/scene/scene.js';
import { faceNormals, vertexNormals } from '../../src/mesh/normals.js';
import { lookAt, normalMatrix } from '../../src/camera/camera.js';
import { modelMatrix } from '../../src/camera/transform.js';
import { lighting } from '../../src/shading/lighting.js';
import { CASES } from './cases.js';
import { mediumpVerdict } from './mediump.js';

let gl;
beforeAll(() => { gl = createHeadlessContext(64, 64); });
afterAll(() => { if (gl) destroyHeadless(gl); });

const finite = (a) => Array.prototype.every.call(a, Number.isFinite);

describe('numerical extremes', () => {
  it('has at least 30 cases', () => {
    expect(CASES.length).toBeGreaterThanOrEqual(30);
  });

  for (const c of CASES) {
    it(`${c.name}: ${c.expect === 'image' ? 'renders without NaN' : 'is refused by name'}`, async () => {
      if (c.expect !== 'image') {
        expect(() => readScene(c.scene ?? {})).toThrow(c.expect.error);
        return;
      }
      const scene = readScene(c.scene ?? {});
      const mesh = c.mesh ?? await loadSceneMesh(scene);
      // JS pipeline: normals, matrices, light terms at every vertex.
      const fn = faceNormals(mesh.positions, mesh.cells);
      const vn = vertexNormals(mesh.positions, mesh.cells, { faceNormals: fn });
      expect(finite(fn) && finite(vn)).toBe(true);
      const view = lookAt(scene.camera.eye, scene.camera.at, scene.camera.up);
      const mv = mat4.multiply(mat4.create(), view, modelMatrix(scene.transform));
      expect(finite(view) && finite(mv) && finite(normalMatrix(mv))).toBe(true);
      for (let v = 0; v < mesh.positions.length / 3; v += Math.max(1, Math.floor(mesh.positions.length / 3 / 200))) {
        const p = [...mesh.positions.subarray(v * 3, v * 3 + 3)];
        const n = [...vn.subarray(v * 3, v * 3 + 3)];
        if (n.every((x) => x === 0)) continue; // an isolated vertex: no surface to light
        const R = lighting([], scene.lights.filter((L) => !(L.position && L.position.every((x, k) => x === p[k]))), scene.material, p, n, [0, 0, 1]);
        expect(finite(R), `light terms at vertex ${v}`).toBe(true);
      }
      // What a phone's mediump would do (emulated): recorded for every case, asserted where the
      // case is about it.
      const mp = mediumpVerdict(scene, mesh, vn);
      expect(mp.mediump.count).toBeGreaterThan(0);
      if (c.mediump === 'fine') expect(mp.mediump.verdict).toBe('fine');
      if (c.mediump === 'breaks') expect(mp.mediump.verdict).not.toBe('fine');
      // GPU: every mode, with NaN marking on.
      const [w, h] = c.size ?? [64, 64];
      resizeHeadless(gl, w, h);
      for (const mode of ['flat', 'gouraud', 'phong']) {
        const img = await renderScene(scene, { width: w, height: h, mode, gl, mesh, pitfalls: { debugNaN: true } });
        let marked = 0;
        for (let i = 3; i < img.data.length; i += 4) if (img.data[i] === 0) marked++;
        expect(marked, `${mode}: ${marked} pixels computed a NaN or an overflow`).toBe(0);
        // And a picture: the surface shows against the background, unless the case is dark by design.
        const bg = scene.background.map((x) => Math.round(x * 255));
        let drawn = 0;
        for (let i = 0; i < img.data.length; i += 4) if (Math.abs(img.data[i] - bg[0]) + Math.abs(img.data[i + 1] - bg[1]) + Math.abs(img.data[i + 2] - bg[2]) > 3) drawn++;
        if (!c.dark) expect(drawn, `${mode}: nothing visible`).toBeGreaterThan(0);
      }
    });
  }
});

describe('the NaN marker itself', () => {
  it('marks pixels when the lighting does go NaN (the guarded equation will not, so force one)', async () => {
    // The marker must be shown to work, or every "no NaN" above could pass with a dead marker:
    // a triangle whose vertex normals are NaN (given directly, bypassing the normals code) must
    // come out marked.
    const scene = readScene({});
    const mesh = { positions: new Float32Array([-1, -1, 0, 1, -1, 0, 0, 1, 0.5]), cells: new Uint32Array([0, 1, 2]), normals: new Float32Array(9).fill(NaN) };
    resizeHeadless(gl, 32, 32);
    const img = await renderScene(scene, { width: 32, height: 32, mode: 'phong', gl, mesh, pitfalls: { debugNaN: true } });
    let marked = 0;
    for (let i = 3; i < img.data.length; i += 4) if (img.data[i] === 0) marked++;
    expect(marked).toBeGreaterThan(10);
  });
});

describe('a mirroring transform', () => {
  it('keeps the outside facing the viewer: the mirrored sphere is the mirror image of the sphere lit from the mirrored side', async () => {
    const S = 96;
    resizeHeadless(gl, S, S);
    const lightAt = (x) => [{ type: 'point', position: [x, 1.5, 3], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0, 0] }];
    const mirrored = readScene({ transform: { scale: [-1, 1, 1] }, lights: lightAt(2) });
    const plain = readScene({ lights: lightAt(-2) });
    const a = await renderScene(mirrored, { width: S, height: S, mode: 'phong', gl });
    const b = await renderScene(plain, { width: S, height: S, mode: 'phong', gl });
    let worst = 0, over = 0;
    for (let y = 0; y < S; y++) {
      for (let x = 0; x < S; x++) {
        const i = (y * S + x) * 4, j = (y * S + (S - 1 - x)) * 4;
        const d = Math.max(...[0, 1, 2].map((k) => Math.abs(a.data[i + k] - b.data[j + k])));
        worst = Math.max(worst, d);
        if (d > 2) over++;
      }
    }
    // Only silhouette pixels may differ (the rasterizer's tie-breaking is not mirror-symmetric).
    expect(over).toBeLessThan(S * 0.5);
    // Culling the wrong side would show the inside: dark where the outside is lit.
    const lit = (img) => img.data.filter((v, i) => i % 4 === 0 && v > 100).length;
    expect(lit(a)).toBeGreaterThan(200);
    expect(Math.abs(lit(a) - lit(b))).toBeLessThan(lit(b) * 0.05);
  });
});
