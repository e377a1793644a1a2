// Does a pitfall that is on change any pixel of the current scene (src/app/explain.js)? Drawn
// for real, with the app's renderer on a headless-gl context (no browser, no DOM): the one thing
// a page's context has that headless-gl's lacks is `gl.canvas`, whose size explain.js reads, so
// the test gives it one. The expectations come from the geometry, not from the pixels:
//   - no renormalization changes Phong only (Gouraud and flat interpolate no normal);
//   - normals by M instead of M^-T change nothing under a uniform scale, and much under a squash;
//   - no max(i·n, 0) changes nothing where every visible point faces the light (a light at the eye);
//   - no specular guard changes nothing without a specular term (ks = 0);
//   - a light behind the sphere shows both of the last two.
import { describe, it, expect, beforeAll, afterAll, vi } from 'vitest';
import { createHeadlessContext, destroyHeadless } from '../../src/headless/headless-gl.js';
import { createRenderer } from '../../src/gpu/renderer.js';
import { createExplainer } from '../../src/app/explain.js';
import { createStore } from '../../src/app/store.js';
import { createMeshes } from '../../src/app/meshes.js';
import { VIEW_DEFAULTS } from '../../src/app/state.js';
import { presetById } from '../../src/app/presets.js';
import { readScene } from '../../src/scene/scene.js';

const W = 192, H = 128;
let gl, renderer;
beforeAll(() => {
  gl = createHeadlessContext(W, H);
  gl.canvas = { width: W, height: H };
  renderer = createRenderer(gl);
});
afterAll(() => destroyHeadless(gl));

async function explainer(scene, view = {}) {
  const meshes = createMeshes({ readText: async (p) => { throw new Error(`${p}: not here`); } });
  await meshes.load(scene.mesh);
  meshes.prepared(scene);
  let gpu = null, gpuMesh = null;
  const glc = {
    gl, renderer, lost: false,
    gpuFor(mesh) { if (gpuMesh !== mesh) { if (gpu) renderer.release(gpu); gpu = renderer.upload(mesh); gpuMesh = mesh; } return gpu; },
  };
  const store = createStore({ scene, view: { ...VIEW_DEFAULTS, ...view, pitfalls: { ...VIEW_DEFAULTS.pitfalls, ...view.pitfalls } } });
  const results = [];
  const ex = createExplainer({ store, glc, meshes, onEffects: (e) => results.push(e) });
  return { ex, store, glc, results };
}
const on = (...names) => Object.fromEntries(names.map((n) => [n, true]));
const preset = (id) => readScene(presetById(id).scene);

describe('createExplainer', () => {
  it('finds that no renormalization changes Phong and nothing in Gouraud or flat', async () => {
    for (const [shading, layout, changes] of [['gouraud', 'single', false], ['flat', 'single', false], ['phong', 'single', true], ['gouraud', 'Gouraud | Phong', true], ['gouraud', 'flat | Gouraud', false]]) {
      const { ex, results } = await explainer({ ...preset('lost-highlight'), shading }, { layout, pitfalls: on('noRenormalize') });
      ex.measure();
      expect(results, `${shading} in ${layout}`).toEqual([{ noRenormalize: changes }]);
    }
  });

  it('finds that normals by M change a squashed sphere and not a round one, in the pane with the pitfalls', async () => {
    const round = await explainer(preset('lost-highlight'), { pitfalls: on('modelMatrixNormals') });
    round.ex.measure();
    expect(round.results).toEqual([{ modelMatrixNormals: false }]);
    const squashed = await explainer(preset('normal-matrix'), presetById('normal-matrix').view);
    squashed.ex.measure();
    expect(squashed.results).toEqual([{ modelMatrixNormals: true }]);
  });

  it('finds no change from max or the guard where they cannot matter, and both behind the sphere', async () => {
    // A light at the eye: every visible point faces it.
    const head = readScene({ mesh: { shape: 'sphere', segments: 32, rings: 16 }, lights: [{ type: 'point', position: [0, 0, 3] }], material: { ks: [0, 0, 0] } });
    const a = await explainer(head, { pitfalls: on('noMax', 'noSpecularGuard') });
    a.ex.measure();
    expect(a.results).toEqual([{ noMax: false, noSpecularGuard: false }]);
    const b = await explainer(preset('light-behind'), presetById('light-behind').view);
    b.ex.measure();
    expect(b.results).toEqual([{ noMax: true, noSpecularGuard: true }]);
  });

  it('reports nothing with no pitfall on or a lost context, and measures a state once', async () => {
    const { ex, results, glc, store } = await explainer(preset('lost-highlight'));
    ex.measure();
    expect(results).toEqual([{}]);
    store.commit({ scene: { shading: 'phong' }, view: { pitfalls: { noRenormalize: true } } });
    ex.measure();
    ex.measure(); // the same state: not drawn again
    expect(results).toEqual([{}, { noRenormalize: true }]);
    ex.reset();
    ex.measure();
    expect(results).toHaveLength(3);
    glc.lost = true;
    ex.reset();
    ex.measure();
    expect(results.at(-1)).toEqual({});
    // It leaves the default framebuffer bound for the picture.
    expect(gl.getParameter(gl.FRAMEBUFFER_BINDING)).toBe(null);
  });

  it('measures once the commits stop for a moment, not on every commit', async () => {
    vi.useFakeTimers();
    try {
      const { store, results } = await explainer({ ...preset('lost-highlight'), shading: 'phong' });
      store.commit({ view: { pitfalls: { noRenormalize: true } } });
      for (let k = 0; k < 5; k++) { vi.advanceTimersByTime(100); store.commit({ scene: { material: { alpha: 30 + k } } }); }
      expect(results).toEqual([]);
      vi.advanceTimersByTime(200);
      expect(results).toEqual([]);
      vi.advanceTimersByTime(100);
      expect(results).toEqual([{ noRenormalize: true }]);
    } finally {
      vi.useRealTimers();
    }
  });
});
