// The parts of src/app/views.js that are pure: what the status line says (announcement) and the
// probe (probeOf, probeText), run in Node on a real CPU mesh. layoutView, fillHelp, programView
// and plotsView write into the page's elements and are left to tests/e2e.
import { describe, it, expect } from 'vitest';
import { announcement, probeOf, probeText, probeAnchor, probeRayPoint, pngName } from '../../src/app/views.js';
import { VIEW_DEFAULTS } from '../../src/app/state.js';
import { createMeshes } from '../../src/app/meshes.js';
import { readScene } from '../../src/scene/scene.js';

const state = (scene = {}, view = {}) => ({ scene: readScene(scene), view: { ...VIEW_DEFAULTS, ...view, pitfalls: { ...VIEW_DEFAULTS.pitfalls, ...view.pitfalls } } });

describe('announcement', () => {
  it('says what the picture is about when it changes', () => {
    const a = state();
    expect(announcement(a, null)).toBe(null);
    expect(announcement(state({ shading: 'gouraud' }), a)).toBe('Gouraud shading.');
    expect(announcement(state({ material: { specular: 'blinn-phong' } }), a)).toBe('Blinn-Phong specular.');
    expect(announcement(state({}, { layout: 'Gouraud | Phong', pitfalls: { noMax: true } }), a)).toMatch(/^views: Gouraud \| Phong, .*max.* on\.$/);
    const off = announcement(state({}, { lightsOff: [0] }), a);
    expect(off).toMatch(/0 of 1 light on/); // the count agrees with its number
  });

  it('says nothing for what moves every frame or only shows more: the camera, α, the probe, the selected light', () => {
    const a = state();
    expect(announcement(state({ camera: { eye: [0, 1, 3], at: [0, 0, 0], up: [0, 1, 0] } }), a)).toBe(null);
    expect(announcement(state({ material: { alpha: 40 } }), a)).toBe(null);
    expect(announcement(state({}, { probe: { pane: 0, u: 0.5, v: 0.5 }, selectedLight: 0, glsl: true }), a)).toBe(null);
  });
});

describe('the probe', () => {
  const size = { width: 200, height: 100 };
  async function probed(scene, view) {
    const s = state(scene, view);
    const meshes = createMeshes({ readText: async () => { throw new Error('no files'); } });
    await meshes.load(s.scene.mesh);
    return { s, mesh: meshes.prepared(s.scene) };
  }

  it('finds the surface under a pixel of the pane it was taken in, and nothing off it', async () => {
    const { s, mesh } = await probed({ mesh: { shape: 'sphere' }, shading: 'flat' }, { layout: 'Gouraud | Phong', probe: { pane: 1, u: 0.5, v: 0.5 } });
    const p = probeOf(s, mesh, size);
    expect(p.pane.mode).toBe('phong');
    expect(p.px).toBe(150); // the middle of the right-hand pane
    expect(p.py).toBe(50);
    expect(p.result).not.toBe(null);
    expect(probeText(s, p)).toMatch(/^Phong, triangle \d+, pixel \(150, 50\)/);
    const corner = { ...s, view: { ...s.view, probe: { pane: 0, u: 0, v: 0 } } };
    const q = probeOf(corner, mesh, size);
    expect(q.result).toBe(null);
    expect(probeText(corner, q)).toMatch(/^No surface under this pixel \(0, 0\)/);
    // No probe, no mesh, a difference map, a pane that is not there: no probe.
    expect(probeOf({ ...s, view: { ...s.view, probe: null } }, mesh, size)).toBe(null);
    expect(probeOf(s, null, size)).toBe(null);
    expect(probeOf({ ...s, view: { ...s.view, difference: 'flat vs Phong' } }, mesh, size)).toBe(null);
    expect(probeOf({ ...s, view: { ...s.view, probe: { pane: 2, u: 0.5, v: 0.5 } } }, mesh, size)).toBe(null);
  });

  it('numbers the lights as the panel does, switched-off ones keeping their numbers', async () => {
    const lights = [{ type: 'point', position: [2, 2, 3] }, { type: 'ambient' }, { type: 'directional', direction: [0, 0, -1] }];
    const { s, mesh } = await probed({ mesh: { shape: 'sphere' }, lights }, { probe: { pane: 0, u: 0.5, v: 0.5 } });
    const all = probeText(s, probeOf(s, mesh, size));
    expect(all).toMatch(/light 1 \(point\)/);
    expect(all).toMatch(/light 2 \(ambient\)/);
    expect(all).toMatch(/light 3 \(directional\)/);
    const off = { ...s, view: { ...s.view, lightsOff: [0] } };
    const text = probeText(off, probeOf(off, mesh, size));
    expect(text).not.toMatch(/\(point\)/);
    expect(text).toMatch(/light 2 \(ambient\)/);
    expect(text).toMatch(/light 3 \(directional\)/);
    expect(text).not.toMatch(/light 1 /);
  });

  it('names the pitfalls drawn in the probed pane, and none in the correct one', async () => {
    const { s, mesh } = await probed({ mesh: { shape: 'sphere' } }, { layout: 'correct | with pitfalls', pitfalls: { noMax: true }, probe: { pane: 1, u: 0.5, v: 0.5 } });
    expect(probeText(s, probeOf(s, mesh, size))).toMatch(/\nwith no max\(…, 0\) on the diffuse term\n/);
    const c = { ...s, view: { ...s.view, probe: { pane: 0, u: 0.5, v: 0.5 } } };
    expect(probeText(c, probeOf(c, mesh, size))).not.toMatch(/\nwith /);
  });
});

describe('a probe beside the mesh keeps its place when the picture changes size', () => {
  it('its ray point goes back to the same (u, v) at the size it was read at, and to the same ray at another', () => {
    for (const projection of [{ type: 'perspective', fovy: 45, near: 0.1, far: 100 }, { type: 'orthographic', left: -2, right: 2, bottom: -1.5, top: 1.5, near: 0.1, far: 100 }]) {
      const s = state({ camera: { eye: [0, 0, 4], at: [0, 0, 0], up: [0, 1, 0], projection } }, { probe: { pane: 0, u: 0.5, v: 0.35 } });
      const tall = { width: 390, height: 766 }, short = { width: 390, height: 359 };
      const p = probeRayPoint(s, tall);
      const back = probeAnchor(s, tall, 0, p);
      expect(back.u).toBeCloseTo(0.5, 6);
      expect(back.v).toBeCloseTo(0.35, 6);
      // In the shorter picture the same ray lies farther from the middle (the scene is shown larger there).
      const moved = probeAnchor(s, short, 0, p);
      expect(moved.u).toBeCloseTo(0.5, 6);
      expect(moved.v, projection.type).toBeLessThan(0.3);
      // Any point of that ray reads the same there.
      const far = p.map((x) => 3 * x);
      expect(projection.type === 'perspective' ? probeAnchor(s, short, 0, far).v : moved.v).toBeCloseTo(moved.v, 6);
    }
  });
});

describe('the PNG\'s name', () => {
  it('names each pane of a split, and a map by its two sides', () => {
    expect(pngName(state({ shading: 'gouraud' }))).toBe('shading-lab-gouraud.png');
    expect(pngName(state({}, { layout: 'Gouraud | Phong' }))).toBe('shading-lab-gouraud-phong.png');
    expect(pngName(state({}, { layout: 'correct | with pitfalls' }))).toBe('shading-lab-phong-correct-phong-with-pitfalls.png');
    expect(pngName(state({ shading: 'flat' }, { difference: 'with pitfalls vs without' }))).toBe('shading-lab-difference-flat-with-vs-without-pitfalls.png');
    expect(pngName(state({}, { layout: 'Gouraud | Phong', difference: 'flat vs Gouraud' }))).toBe('shading-lab-difference-flat-vs-gouraud.png');
  });
});
