// frameOf against values worked out independently: gl-matrix's own lookAt, perspective, ortho
// and normalFromMat4 (not src/camera/camera.js), and lights moved to eye space by hand.
import { describe, it, expect } from 'vitest';
import { mat3, mat4, vec3, vec4 } from 'gl-matrix';
import { frameOf, createFrame } from '../../src/shading/frame.js';
import { NO_PITFALLS, programSignature, sceneFeatures } from '../../src/shading/program-features.js';
import { readScene } from '../../src/scene/scene.js';
import { rng } from '../helpers/rng.js';
import { randomScene } from '../helpers/scenes.js';

const DEG = Math.PI / 180;

function expected(scene, width, height) {
  const t = scene.transform;
  const model = mat4.create();
  mat4.translate(model, model, t.translate);
  mat4.rotateZ(model, model, t.rotate[2] * DEG);
  mat4.rotateY(model, model, t.rotate[1] * DEG);
  mat4.rotateX(model, model, t.rotate[0] * DEG);
  mat4.scale(model, model, t.scale);
  const { eye, at, up, projection: p } = scene.camera;
  const view = mat4.lookAt(new Float64Array(16), eye, at, up);
  const modelView = mat4.multiply(new Float64Array(16), view, model);
  const projection = p.type === 'orthographic'
    ? mat4.ortho(new Float64Array(16), p.left, p.right, p.bottom, p.top, p.near, p.far)
    : mat4.perspective(new Float64Array(16), p.fovy * DEG, width / height, p.near, p.far);
  return { model, view, modelView, projection, normal: mat3.normalFromMat4(new Float64Array(9), modelView) };
}

const near = (got, want, tol, what) => {
  expect(got.length, what).toBe(want.length);
  for (let k = 0; k < want.length; k++) expect(Math.abs(got[k] - want[k]), `${what}[${k}]: ${got[k]} vs ${want[k]}`).toBeLessThan(tol * Math.max(1, Math.abs(want[k])));
};

describe('frameOf', () => {
  it('matches gl-matrix\'s matrices and hand-moved eye-space lights on 40 seeded scenes', () => {
    const rand = rng(10);
    for (let s = 0; s < 40; s++) {
      const scene = randomScene(rand);
      const width = 200 + Math.floor(rand() * 600), height = 150 + Math.floor(rand() * 500);
      const f = frameOf(scene, { width, height });
      const e = expected(scene, width, height);
      near(f.modelView, e.modelView, 1e-5, `scene ${s} modelView`);
      near(f.projection, e.projection, 1e-5, `scene ${s} projection`);
      near(f.normalMatrix, e.normal, 1e-4, `scene ${s} normalMatrix`);
      expect(f.frontFace).toBe(mat4.determinant(e.model) < 0 ? 'cw' : 'ccw');
      expect(f.lights.list.length).toBe(scene.lights.length);
      let ambient = [0, 0, 0];
      scene.lights.forEach((L, k) => {
        const S = f.lights.list[k];
        expect(S.type).toBe(L.type);
        if (L.position) {
          const q = vec4.transformMat4([], [...L.position, 1], e.view);
          near(S.position, q.slice(0, 3), 1e-5, `scene ${s} light ${k} position`);
        }
        if (L.direction) {
          const d = vec3.normalize([], vec3.transformMat3([], L.direction, mat3.fromMat4([], e.view)));
          near(S.direction, d, 1e-5, `scene ${s} light ${k} direction`);
        }
        if (L.type === 'spot') expect(S.cosCutoff).toBeCloseTo(Math.cos(L.cutoff * DEG), 12);
        if (L.type === 'ambient') ambient = ambient.map((a, c) => a + L.Ia[c]);
      });
      near(f.lights.ambient, ambient, 1e-6, `scene ${s} ambient`);
      // Grouped as the program consumes them, in scene order within each type.
      for (const type of ['point', 'spot', 'directional']) {
        expect(f.lights[type].map((S) => S.index)).toEqual(scene.lights.map((L, k) => (L.type === type ? k : -1)).filter((k) => k >= 0));
      }
      // The sources: lit lights in program order, position (w = 1) or towards a directional light (w = 0).
      const lit = [...f.lights.point, ...f.lights.spot, ...f.lights.directional];
      expect(f.lights.lit).toBe(lit.length);
      lit.forEach((S, j) => {
        const src = f.lights.sources.subarray(4 * j, 4 * j + 4);
        if (S.type === 'directional') near(src, [-S.direction[0], -S.direction[1], -S.direction[2], 0], 1e-6, 'source');
        else near(src, [...S.position, 1], 1e-6, 'source');
      });
      expect(f.program.signature).toBe(programSignature(sceneFeatures(scene), scene.shading, false, NO_PITFALLS));
    }
  });

  it('turns the front face clockwise under a mirroring transform, and culls only closed meshes', () => {
    const mirrored = readScene({ transform: { scale: [-1, 1, 1] } });
    expect(frameOf(mirrored, { width: 10, height: 10 }).frontFace).toBe('cw');
    expect(frameOf(readScene({}), { width: 10, height: 10 }).frontFace).toBe('ccw');
    expect(frameOf(readScene({}), { width: 10, height: 10, closed: false }).cull).toBe(false);
    expect(frameOf(readScene({}), { width: 10, height: 10, closed: true }).cull).toBe(true);
  });

  it('gives M\'s own 3x3 as the normal matrix under the "normals by M" pitfall, M^-T otherwise', () => {
    const scene = readScene({ transform: { scale: [2, 0.5, 1], rotate: [20, 30, 0] } });
    const e = expected(scene, 100, 100);
    const f = frameOf(scene, { width: 100, height: 100, pitfalls: { ...NO_PITFALLS, modelMatrixNormals: true } });
    near(f.normalMatrix, mat3.fromMat4([], e.modelView), 1e-6, 'M');
    // and that is not M^-T here: a non-uniform scale makes them differ.
    const g = frameOf(scene, { width: 100, height: 100 });
    expect(Math.max(...g.normalMatrix.map((x, k) => Math.abs(x - f.normalMatrix[k])))).toBeGreaterThan(0.1);
  });

  it('names a different program for each pitfall that changes the shaders, and the same for the one that does not', () => {
    const scene = readScene({});
    const sig = (pitfalls, mode = 'phong') => frameOf(scene, { width: 8, height: 8, mode, pitfalls: { ...NO_PITFALLS, ...pitfalls } }).program.signature;
    const base = sig({});
    expect(new Set([base, sig({ noRenormalize: true }), sig({ noMax: true }), sig({ noSpecularGuard: true })]).size).toBe(4);
    expect(sig({ modelMatrixNormals: true })).toBe(base); // a CPU-side change: same program
    expect(sig({ noRenormalize: true }, 'gouraud')).toBe(sig({}, 'gouraud')); // only Phong interpolates n
  });

  it('fills the frame it is given: the same arrays every call, and the defines object reused', () => {
    const out = createFrame();
    const scene = readScene({ lights: [{ type: 'point', position: [1, 2, 3] }, { type: 'directional', direction: [0, -1, 0] }] });
    const a = frameOf(scene, { width: 64, height: 48 }, out);
    const { modelView, normalMatrix, projection } = a;
    const slot = a.lights.list[0];
    const defines = a.program.defines;
    const moved = { ...scene, camera: { ...scene.camera, eye: [1, 1, 4] } };
    const b = frameOf(moved, { width: 64, height: 48 }, out);
    expect(b).toBe(out);
    expect(b.modelView).toBe(modelView);
    expect(b.normalMatrix).toBe(normalMatrix);
    expect(b.projection).toBe(projection);
    expect(b.lights.list[0]).toBe(slot);
    expect(b.program.defines).toBe(defines);
    // ... and the values did change with the camera.
    near(b.modelView, expected(moved, 64, 48).modelView, 1e-5, 'moved modelView');
  });

  it('refuses a viewport with no pixels', () => {
    expect(() => frameOf(readScene({}), { width: 0, height: 10 })).toThrow(/width and height/);
  });
});
