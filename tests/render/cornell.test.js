// The Cornell box's room (tests/fixtures/cornell-box.obj: five walls, normals into the room,
// the front open) seen from outside, behind its back wall, with the light on the camera's side:
// one-sided lighting leaves the wall the camera sees at its ambient term (its normal faces
// away); material.twoSided lights it, on the GPU and in the JS reference alike.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createHeadlessContext, destroyHeadless } from '../../src/headless/headless-gl.js';
import { renderScene, loadSceneMesh } from '../../src/headless/render-figure.js';
import { readScene } from '../../src/scene/scene.js';
import { referenceImage } from '../../src/reference/reference.js';
import { pixelDelta, silhouetteMask } from '../../src/reference/errors.js';

const FIXTURES = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', 'fixtures');
const SIZE = 96;
let gl;
beforeAll(() => { gl = createHeadlessContext(SIZE, SIZE); });
afterAll(() => destroyHeadless(gl));

const room = (twoSided) => readScene({
  mesh: { obj: 'cornell-box.obj', fit: true },
  camera: { eye: [0.4, 0.3, 3], at: [0, 0, 0], up: [0, 1, 0] },
  material: { ka: [0.1, 0.1, 0.1], kd: [0.7, 0.6, 0.5], ks: [0.2, 0.2, 0.2], alpha: 8, twoSided },
  lights: [{ type: 'point', position: [1, 1.5, 3], Ia: [0.2, 0.2, 0.2], Id: [0.9, 0.9, 0.9], Is: [0.5, 0.5, 0.5] }],
  background: [0, 0, 0.3],
});

// The covered pixels' mean brightness (0-255), the background's blue left out.
function meanOfSurface({ data }) {
  let sum = 0, n = 0;
  for (let k = 0; k < data.length; k += 4) {
    if (data[k] === 0 && data[k + 1] === 0 && Math.abs(data[k + 2] - 77) <= 1) continue;
    sum += (data[k] + data[k + 1] + data[k + 2]) / 3;
    n++;
  }
  return { mean: sum / n, pixels: n };
}

describe('the Cornell box seen from outside', () => {
  it('loads as an open mesh with its walls\' normals into the room', async () => {
    const mesh = await loadSceneMesh(room(false), FIXTURES);
    expect(mesh.closed).toBe(false);
    expect(mesh.cells.length / 3).toBe(10); // five quads
    expect(mesh.warningCount ?? 0).toBe(0);
  });

  for (const mode of ['flat', 'gouraud', 'phong']) {
    it(`${mode}: is dark one-sided (ambient only) and lit with twoSided`, async () => {
      const one = room(false), two = room(true);
      const mesh = await loadSceneMesh(one, FIXTURES);
      const a = meanOfSurface(await renderScene(one, { width: SIZE, height: SIZE, mode, gl, mesh }));
      const b = meanOfSurface(await renderScene(two, { width: SIZE, height: SIZE, mode, gl, mesh }));
      expect(a.pixels).toBeGreaterThan(2000);
      // One-sided, the back wall gets ka Ia (0.1 * 0.2 * 255 = 5) and no diffuse term.
      expect(a.mean).toBeLessThan(8);
      expect(b.mean).toBeGreaterThan(60);
    });
  }

  it('twoSided in the JS reference as on the GPU: within 1/255 on 99.9% of the interior', async () => {
    const scene = room(true);
    const mesh = await loadSceneMesh(scene, FIXTURES);
    for (const mode of ['gouraud', 'phong']) {
      const image = await renderScene(scene, { width: SIZE, height: SIZE, mode, gl, mesh });
      const ref = referenceImage(scene, mesh, { width: SIZE, height: SIZE, mode, precision: 'float32' });
      const delta = pixelDelta(image, ref);
      const edge = silhouetteMask(ref.coverage, SIZE, SIZE);
      let interior = 0, within = 0;
      for (let k = 0; k < delta.length; k++) if (ref.coverage[k] && !edge[k]) { interior++; if (delta[k] <= 1) within++; }
      expect(interior).toBeGreaterThan(2000);
      expect(within / interior, mode).toBeGreaterThanOrEqual(0.999);
    }
  });
});
