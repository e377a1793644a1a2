// The probe's text (src/app/views.js probeText) in the lecture's letters — i towards the light,
// n, v, r, h, cos θ = i·n — and Gouraud's corners said to be clamped only where a corner's sum
// leaves [0, 1] and the scene clamps it (gouraud.clampVertexColor), run on a real CPU mesh.
import { describe, it, expect } from 'vitest';
import { probeOf, probeText } from '../../../src/app/views.js';
import { VIEW_DEFAULTS } from '../../../src/app/state.js';
import { createMeshes } from '../../../src/app/meshes.js';
import { readScene } from '../../../src/scene/scene.js';

const size = { width: 160, height: 120 };
async function probeTextOf(scene, view = {}) {
  const s = { scene: readScene(scene), view: { ...VIEW_DEFAULTS, probe: { pane: 0, u: 0.5, v: 0.5 }, ...view, pitfalls: VIEW_DEFAULTS.pitfalls } };
  const meshes = createMeshes({ readText: async () => { throw new Error('no files'); } });
  await meshes.load(s.scene.mesh);
  const p = probeOf(s, meshes.prepared(s.scene), size);
  expect(p.result).not.toBe(null);
  return { text: probeText(s, p), result: p.result };
}
const sphere = (I, over = {}) => ({
  mesh: { shape: 'sphere', segments: 16, rings: 8 }, camera: { eye: [0, 0, 3], at: [0, 0, 0], up: [0, 1, 0] },
  material: { ka: [0.2, 0.2, 0.2], kd: [1, 1, 1], ks: [0, 0, 0] },
  lights: [{ type: 'point', position: [0, 0, 3], Ia: [0, 0, 0], Id: [I, I, I], Is: [0, 0, 0] }], shading: 'gouraud', ...over,
});

describe('the probe\'s text', () => {
  it('uses the lecture\'s letters: n, v, i, cos θ = i·n, r (h with Blinn-Phong), f', async () => {
    const { text } = await probeTextOf({ shading: 'phong' });
    expect(text).toMatch(/\nn = \([^)]+\) {3}v = \(/);
    expect(text).toMatch(/light 1 \(point\): i = \([^)]+\) {2}cos θ = i·n = -?\d\.\d{3} {2}r = \([^)]+\) {2}f = \d/);
    expect(text).not.toMatch(/\b[NLVRH] = /);
    const blinn = await probeTextOf({ shading: 'phong', material: { specular: 'blinn-phong' } });
    expect(blinn.text).toMatch(/cos θ = i·n = -?\d\.\d{3} {2}h = \(/);
  });

  it('says a Gouraud corner is clamped only where its sum is above 1 and the scene clamps it', async () => {
    // Head-on light of 2 on kd = 1: every corner facing it sums to more than 1.
    const bright = await probeTextOf(sphere(2));
    const corners = bright.text.split('\n').filter((l) => /^ {2}vertex \d/.test(l));
    expect(corners).toHaveLength(3);
    for (const [k, line] of corners.entries()) {
      const sum = bright.result.vertexTerms[k].reduce((s, L) => s + L.ambient[0] + L.diffuse[0] + L.specular[0], 0);
      expect(sum, line).toBeGreaterThan(1);
      expect(line).toMatch(/clamped to \[0, 1\] at the vertex\)$/);
      expect(line).toMatch(/^ {2}vertex \d: \(1\.000, 1\.000, 1\.000\) = /);
    }
    // The same corners with gouraud.clampVertexColor: false are blended as they are.
    const open = await probeTextOf(sphere(2, { gouraud: { clampVertexColor: false } }));
    for (const line of open.text.split('\n').filter((l) => /^ {2}vertex \d/.test(l))) {
      expect(line).toMatch(/not clamped: blended as it is; each pixel is clamped\)$/);
      expect(line).not.toMatch(/clamped to \[0, 1\]/);
    }
    // A dim light: nothing to clamp, nothing said.
    const dim = await probeTextOf(sphere(0.5));
    for (const line of dim.text.split('\n').filter((l) => /^ {2}vertex \d/.test(l))) expect(line).not.toMatch(/clamp/);
  });
});
