// Every part of the scene that changes what is drawn is named in the pane's caption (the lead's
// list, beyond tests/app/captions.test.js): a spot light's cone (the lecture's
// I·cos^e θ, zero outside the cutoff; shaders/lights.glsl), a light given in eye space (fixed to
// the camera), a two-sided material (n turned toward the viewer), and whether Gouraud clamps its
// corners' colours before it blends them (gouraud.clampVertexColor; shaders/gouraud.vert). The
// expected words are written here from those sources, not from the caption code.
import { describe, it, expect } from 'vitest';
import { paneCaption } from '../../../src/app/captions.js';
import { panes, VIEW_DEFAULTS } from '../../../src/app/state.js';
import { PRESETS } from '../../../src/app/presets.js';
import { readScene } from '../../../src/scene/scene.js';
import { SHADING_MODES, NO_PITFALLS } from '../../../src/shading/program-features.js';

const caption = (scene, mode = 'phong') => paneCaption({ scene: readScene(scene), mode, pitfalls: NO_PITFALLS }).formula;
const spot = (over = {}) => ({ type: 'spot', position: [0, 2, 2], direction: [0, -1, -1], exponent: 6, cutoff: 14, ...over });

describe('a spot light in the caption', () => {
  it('names its cos^e factor and its cutoff, in every mode, with and without falloff', () => {
    for (const mode of SHADING_MODES) {
      const plain = caption({ lights: [spot()] }, mode);
      expect(plain, mode).toMatch(/spot light 1: f × cos\^6 θ_s, cos θ_s = u·\(p − p0\)\/\|p − p0\|, 0 past 14°/);
      // The factor multiplies everything the spot carries, its ambient part too.
      expect(plain, mode).toMatch(/R = Σ f·\(ka·Ia \+ kd·Id·max\(/);
      const falling = caption({ lights: [spot({ attenuation: [1, 0.5, 0] })] }, mode);
      expect(falling, mode).toMatch(/R = Σ f\(d\)·\(ka·Ia/);
      expect(falling, mode).toMatch(/f\(d\) = 1\/\(a \+ b·d \+ c·d²\)/);
      expect(falling, mode).toMatch(/spot light 1: f\(d\) × cos\^6 θ_s/);
    }
  });

  it('says a cutoff past 90° ends behind the spot (the shader draws nothing where cos θ_s ≤ 0), and f = 1 for the other lights', () => {
    const wide = caption({ lights: [{ type: 'ambient' }, spot({ cutoff: 180, exponent: 2.5 })] });
    expect(wide).toMatch(/spot light 2: f × cos\^2\.5 θ_s.*0 past 90° \(behind the spot\)/);
    expect(wide).toMatch(/f = 1 for the other lights/);
    // With a spot only there are no other lights to speak of.
    expect(caption({ lights: [spot()] })).not.toMatch(/other lights/);
    // No spot, no cone.
    expect(caption({ lights: [{ type: 'point', position: [1, 1, 1] }] })).not.toMatch(/θ_s|spot/);
  });

  it('numbers each spot as the panel does, a light switched off before it keeping its number', () => {
    const s = readScene({ lights: [{ type: 'point', position: [1, 1, 1] }, spot(), spot({ exponent: 9 })] });
    const [p] = panes({ scene: s, view: { ...VIEW_DEFAULTS, lightsOff: [0], pitfalls: VIEW_DEFAULTS.pitfalls } });
    expect(p.caption.formula).toMatch(/spot light 2: f × cos\^6 θ_s/);
    expect(p.caption.formula).toMatch(/spot light 3: f × cos\^9 θ_s/);
    expect(p.caption.formula).not.toMatch(/spot light 1/);
  });

  it('in the "several lights" and "a spot light" presets', () => {
    for (const id of ['several-lights', 'spot']) {
      const preset = PRESETS.find((q) => q.id === id);
      const scene = readScene(preset.scene);
      const k = scene.lights.findIndex((L) => L.type === 'spot');
      const L = scene.lights[k];
      for (const p of panes({ scene, view: { ...VIEW_DEFAULTS, ...preset.view, pitfalls: VIEW_DEFAULTS.pitfalls } })) {
        expect(p.caption.formula, `${id} ${p.kind}`).toContain(`spot light ${k + 1}: f × cos^${L.exponent} θ_s`);
        expect(p.caption.formula, `${id} ${p.kind}`).toContain(`0 past ${L.cutoff}°`);
      }
    }
  });
});

describe('the rest of what is drawn', () => {
  it('a light given in eye space is fixed to the camera; a world-space light is not said to be', () => {
    const eye = caption({ lights: [{ type: 'ambient' }, { type: 'directional', space: 'eye', direction: [-1, -1, -1] }, { type: 'point', position: [1, 1, 1] }] });
    expect(eye).toMatch(/light 2 fixed to the camera \(given in eye space\)/);
    expect(eye).not.toMatch(/light 3 fixed/);
    const two = caption({ lights: [{ type: 'point', space: 'eye', position: [1, 1, 1] }, { type: 'point', space: 'eye', position: [-1, 1, 1] }] });
    expect(two).toMatch(/lights 1 and 2 fixed to the camera/);
    expect(caption({ lights: [{ type: 'point', position: [1, 1, 1] }] })).not.toMatch(/camera|eye space/);
  });

  it('a two-sided material turns n toward the viewer; a one-sided one is not said to', () => {
    for (const mode of SHADING_MODES) {
      const n = mode === 'flat' ? 'n_f' : 'n';
      expect(caption({ material: { twoSided: true } }, mode), mode).toContain(`two-sided: ${n} turned toward the viewer where ${n}·v < 0`);
      expect(caption({}, mode), mode).not.toMatch(/two-sided/);
    }
  });

  it('Gouraud says whether its corners are clamped before they are blended (the textbook\'s demos blend them unclamped)', () => {
    const clamped = caption({}, 'gouraud');
    expect(clamped).toMatch(/each vertex colour is clamped to \[0, 1\], then interpolated/);
    const open = caption({ gouraud: { clampVertexColor: false } }, 'gouraud');
    expect(open).toMatch(/interpolated unclamped/);
    expect(open).not.toMatch(/clamped to \[0, 1\]/);
    // Flat and Phong light per face or pixel and clamp that: nothing to say about corners.
    for (const mode of ['flat', 'phong']) expect(caption({ gouraud: { clampVertexColor: false } }, mode), mode).not.toMatch(/clamp/);
  });

  it('Gouraud names its normal as the lecture does (n = n_v) before it uses i·n', () => {
    const g = caption({}, 'gouraud');
    expect(g.indexOf('n = n_v')).toBeGreaterThanOrEqual(0);
    expect(g.indexOf('n = n_v')).toBeLessThan(g.indexOf('i·n'));
  });

  it('each textbook preset: its eye-space light and its unclamped Gouraud corners are named', () => {
    for (const preset of PRESETS.filter((p) => p.id.startsWith('textbook-'))) {
      const scene = readScene(preset.scene);
      const [p] = panes({ scene, view: { ...VIEW_DEFAULTS, ...preset.view, pitfalls: VIEW_DEFAULTS.pitfalls } });
      const f = p.caption.formula;
      if (scene.lights.some((L) => L.space === 'eye' && L.type !== 'ambient')) expect(f, preset.id).toMatch(/fixed to the camera/);
      if (p.mode === 'gouraud') expect(f, preset.id).toMatch(scene.gouraud.clampVertexColor ? /clamped to \[0, 1\]/ : /interpolated unclamped/);
      if (scene.material.twoSided) expect(f, preset.id).toMatch(/two-sided/);
    }
  });

  it('the Phong | Blinn-Phong panes say which is the shading and which the specular model', () => {
    const [a, b] = panes({ scene: readScene({ shading: 'phong' }), view: { ...VIEW_DEFAULTS, layout: 'Phong | Blinn-Phong (4α)', pitfalls: VIEW_DEFAULTS.pitfalls } });
    expect(a.caption.name).toBe('Phong shading, specular r·v (Phong)');
    expect(b.caption.name).toBe('Phong shading, specular n·h (Blinn-Phong, 4α)');
  });
});
