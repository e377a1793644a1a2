// What the state means for the picture (src/app/state.js): the drawn scene, why it is dark, the
// panes of each layout (scene, mode, pitfalls, rectangle), a tall pane's field of view, glare.
import { describe, it, expect } from 'vitest';
import {
  VIEW_DEFAULTS, VIEW_LAYOUTS, LINK_VIEW_KEYS, DIFFERENCES, DIFFERENCE_PAIRS,
  drawPitfalls, anyPitfall, drawnScene, darkness, fitView, panes, paneRect, glare, withScenePitfalls,
  modeChange, specularChange, markerLights, aimChange, moveLight, sceneView, isPresetScene,
} from '../../src/app/state.js';
import { readScene, LAYOUTS } from '../../src/scene/scene.js';
import { presetById } from '../../src/app/presets.js';
import { PITFALL_NAMES, SHADING_MODES } from '../../src/shading/program-features.js';

const deg = (r) => (r * 180) / Math.PI;
const rad = (d) => (d * Math.PI) / 180;

const scene = (over = {}) => readScene({
  lights: [
    { type: 'ambient', Ia: [0.1, 0.1, 0.1] },
    { type: 'point', position: [2, 2, 3] },
    { type: 'directional', direction: [0, -1, 0] },
  ],
  material: { alpha: 12 },
  shading: 'gouraud',
  ...over,
});
const state = (view = {}, s = scene()) => ({ scene: s, view: { ...VIEW_DEFAULTS, ...view } });

describe('the view defaults', () => {
  it('name every link key, with every pitfall off and every light on', () => {
    for (const key of LINK_VIEW_KEYS) expect(VIEW_DEFAULTS, key).toHaveProperty(key);
    expect(Object.keys(VIEW_DEFAULTS.pitfalls).sort()).toEqual([...PITFALL_NAMES].sort());
    expect(Object.values(VIEW_DEFAULTS.pitfalls).every((v) => v === false)).toBe(true);
    expect(VIEW_DEFAULTS.lightsOff).toEqual([]);
    expect(Object.isFrozen(VIEW_DEFAULTS.pitfalls)).toBe(true); // every view's switches start from this one value
    expect(VIEW_DEFAULTS.layout in VIEW_LAYOUTS).toBe(true);
    expect(DIFFERENCES[0]).toBe('off');
    for (const [name, pair] of Object.entries(DIFFERENCE_PAIRS)) {
      expect(DIFFERENCES).toContain(name);
      for (const m of pair) expect(SHADING_MODES).toContain(m);
    }
  });

  it('drawPitfalls gives the renderer every pitfall, debugNaN off; anyPitfall sees each one', () => {
    expect(drawPitfalls(VIEW_DEFAULTS.pitfalls)).toEqual({ noRenormalize: false, modelMatrixNormals: false, noMax: false, noSpecularGuard: false, debugNaN: false });
    expect(drawPitfalls({ noMax: true }).noMax).toBe(true);
    expect(anyPitfall(VIEW_DEFAULTS.pitfalls)).toBe(false);
    for (const p of PITFALL_NAMES) expect(anyPitfall({ ...VIEW_DEFAULTS.pitfalls, [p]: true }), p).toBe(true);
  });
});

describe('withScenePitfalls', () => {
  it('turns a scene file\'s pitfalls into the view\'s toggles, keeping those already on, and leaves one switch each', () => {
    const s = scene({ pitfalls: { noRenormalize: true, noMax: true } });
    const view = { ...VIEW_DEFAULTS, pitfalls: { ...VIEW_DEFAULTS.pitfalls, noSpecularGuard: true } };
    const both = withScenePitfalls(s, view);
    expect(both.view.pitfalls).toEqual({ noRenormalize: true, modelMatrixNormals: false, noMax: true, noSpecularGuard: true });
    expect(both.scene.pitfalls).toEqual(VIEW_DEFAULTS.pitfalls);
    expect(both.scene.lights).toBe(s.lights);
    expect(s.pitfalls.noMax).toBe(true); // the inputs untouched
    expect(view.pitfalls.noMax).toBe(false);
    // What the panes draw is what the file asked for.
    expect(panes(both)[0].pitfalls).toMatchObject({ noRenormalize: true, noMax: true, noSpecularGuard: true });
    // A scene without pitfalls changes nothing.
    const plain = scene();
    expect(withScenePitfalls(plain, view)).toEqual({ scene: plain, view });
  });
});

describe('drawnScene and darkness', () => {
  it('drop the switched-off lights by index and leave the scene itself alone', () => {
    const s = scene();
    expect(drawnScene(s, { lightsOff: [] })).toBe(s);
    const d = drawnScene(s, { lightsOff: [0, 2] });
    expect(d.lights.map((L) => L.type)).toEqual(['point']);
    expect(s.lights).toHaveLength(3);
    expect(d.material).toBe(s.material);
  });

  it('say why the picture has no shading: no light, all off, ambient only; null when lit', () => {
    expect(darkness(scene({ lights: [] }), { lightsOff: [] })).toMatch(/^No lights/);
    const all = darkness(scene(), { lightsOff: [0, 1, 2] });
    expect(all).toMatch(/All 3 lights are switched off/);
    expect(darkness(scene(), { lightsOff: [1, 2] })).toMatch(/^Ambient light only/);
    expect(darkness(scene({ lights: [{ type: 'ambient' }] }), { lightsOff: [] })).toMatch(/^Ambient light only/);
    expect(darkness(scene(), { lightsOff: [] })).toBe(null);
    expect(darkness(scene(), { lightsOff: [0, 1] })).toBe(null); // the directional light still shades
    expect(darkness(scene(), { lightsOff: [0, 2] })).toBe(null);
  });
});

describe('fitView', () => {
  it('keeps a perspective scene as it is in a pane at least as wide as tall', () => {
    const s = scene();
    expect(fitView(s, 1)).toBe(s);
    expect(fitView(s, 2.5)).toBe(s);
  });

  it('widens an orthographic box about its centre to the pane\'s aspect, never cropping it; a pane of its aspect draws it exactly', () => {
    const box = { left: -1, right: 3, bottom: 0, top: 2 }; // 4 × 2, centre (1, 1)
    const o = scene({ camera: { eye: [0, 0, 3], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'orthographic', ...box, near: 0.5, far: 9 } } });
    expect(fitView(o, 2)).toBe(o);
    for (const aspect of [0.4, 1, 1.999, 2.001, 3.5]) {
      const f = fitView(o, aspect).camera.projection;
      const w = f.right - f.left, h = f.top - f.bottom;
      // Round: world units per pixel the same across and up.
      expect(w / h, `aspect ${aspect}`).toBeCloseTo(aspect, 12);
      // The box given is inside, and one of its sides is kept: it is widened, never cropped or grown both ways.
      expect(f.left).toBeLessThanOrEqual(box.left);
      expect(f.right).toBeGreaterThanOrEqual(box.right);
      expect(f.bottom).toBeLessThanOrEqual(box.bottom);
      expect(f.top).toBeGreaterThanOrEqual(box.top);
      expect(Math.min(w - 4, h - 2)).toBeCloseTo(0, 12);
      // About its centre.
      expect((f.left + f.right) / 2).toBeCloseTo(1, 12);
      expect((f.bottom + f.top) / 2).toBeCloseTo(1, 12);
      expect([f.type, f.near, f.far]).toEqual(['orthographic', 0.5, 9]);
    }
    // A tall pane: the width is kept, the height grows (4 wide at aspect 0.4: 10 tall).
    expect(fitView(o, 0.4).camera.projection).toMatchObject({ left: -1, right: 3, bottom: -4, top: 6 });
    expect(o.camera.projection).toMatchObject(box); // the input untouched
  });

  it('in a tall pane keeps the horizontal field of view the scene has vertically', () => {
    for (const aspect of [0.9, 0.5, 0.3]) {
      const s = scene();
      const f = fitView(s, aspect).camera.projection;
      // Half-width of the view at unit distance is tan(fovy'/2)·aspect: it must be tan(45°/2).
      expect(Math.tan(rad(f.fovy / 2)) * aspect, `aspect ${aspect}`).toBeCloseTo(Math.tan(rad(22.5)), 12);
      expect(f.near).toBe(s.camera.projection.near);
      expect(s.camera.projection.fovy).toBe(45); // the input untouched
    }
    // Never past 170° however thin the pane.
    expect(fitView(scene(), 0.01).camera.projection.fovy).toBe(170);
  });
});

describe('panes', () => {
  it('has one pane per view of each layout, each drawing its own mode', () => {
    const expected = {
      single: ['gouraud'],
      'flat | Gouraud': ['flat', 'gouraud'],
      'Gouraud | Phong': ['gouraud', 'phong'],
      'flat | Gouraud | Phong': ['flat', 'gouraud', 'phong'],
      'Phong | Blinn-Phong (4α)': ['gouraud', 'gouraud'], // the scene's mode, two specular models
      'correct | with pitfalls': ['gouraud', 'gouraud'],
    };
    expect(Object.keys(VIEW_LAYOUTS).sort()).toEqual(Object.keys(expected).sort());
    for (const [layout, modes] of Object.entries(expected)) {
      const ps = panes(state({ layout }));
      expect(ps.map((p) => p.mode), layout).toEqual(modes);
      for (const p of ps) expect(p.caption.name, layout).toMatch(/^(Flat|Gouraud|Phong)/);
    }
    // An unknown layout (an old link) is the single view.
    expect(panes(state({ layout: 'quad' })).map((p) => p.kind)).toEqual(['scene']);
  });

  it('draws Phong against Blinn-Phong with four times the exponent, whatever the scene says', () => {
    for (const specular of ['phong', 'blinn-phong']) {
      const [a, b] = panes(state({ layout: 'Phong | Blinn-Phong (4α)' }, scene({ material: { alpha: 12, specular } })));
      expect(a.scene.material).toMatchObject({ specular: 'phong', alpha: 12 });
      expect(b.scene.material).toMatchObject({ specular: 'blinn-phong', alpha: 48 });
      expect(a.caption.name).toBe('Gouraud shading, specular r·v (Phong)');
      expect(b.caption.name).toBe('Gouraud shading, specular n·h (Blinn-Phong, 4α)');
      expect(b.caption.formula).toMatch(/\^48\b/);
    }
  });

  it('gives every pane the view\'s pitfalls but the "correct" one, which has none', () => {
    const on = { ...VIEW_DEFAULTS.pitfalls, noMax: true, modelMatrixNormals: true };
    for (const layout of Object.keys(VIEW_LAYOUTS)) {
      for (const p of panes(state({ layout, pitfalls: on }))) {
        if (p.kind === 'correct') expect(anyPitfall(p.pitfalls), layout).toBe(false);
        else expect(p.pitfalls, `${layout} ${p.kind}`).toMatchObject({ noMax: true, modelMatrixNormals: true, noRenormalize: false, noSpecularGuard: false, debugNaN: false });
      }
    }
    const [correct, withPit] = panes(state({ layout: 'correct | with pitfalls', pitfalls: on }));
    expect([correct.kind, withPit.kind]).toEqual(['correct', 'scene']);
    expect(correct.caption.name).toBe('Gouraud, correct');
    expect(withPit.caption.name).toBe('Gouraud, with the pitfalls');
    expect(correct.caption.formula).not.toMatch(/pitfall/);
    expect(withPit.caption.formula).toMatch(/pitfall: no max/);
  });

  it('draws every pane without the switched-off lights', () => {
    for (const p of panes(state({ layout: 'flat | Gouraud | Phong', lightsOff: [1] }))) {
      expect(p.scene.lights.map((L) => L.type)).toEqual(['ambient', 'directional']);
    }
  });

  it('with a size, splits the width into adjacent panes and fits each tall pane\'s view', () => {
    const size = { width: 1001, height: 600 };
    const ps = panes(state({ layout: 'flat | Gouraud | Phong' }), size);
    let x = 0;
    for (const p of ps) {
      expect(p.rect.x).toBe(x);
      x += p.rect.width;
      // 333 or 334 px wide, 600 tall: aspect < 1, so the vertical field of view grows.
      expect(p.scene.camera.projection.fovy).toBeCloseTo(deg(2 * Math.atan(Math.tan(rad(22.5)) / (p.rect.width / 600))), 10);
    }
    expect(x).toBe(1001);
    const [wide] = panes(state(), { width: 800, height: 600 });
    expect(wide.rect).toEqual({ x: 0, width: 800 });
    expect(wide.scene.camera.projection.fovy).toBe(45);
  });
});

describe('modeChange and specularChange', () => {
  // Applied as the store's commit merges a patch (objects key by key).
  const apply = (st, c) => ({ scene: { ...st.scene, ...c.scene, material: { ...st.scene.material, ...c.scene.material } }, view: { ...st.view, ...c.view } });

  it('a mode asked for is the mode drawn: in every layout and difference map, every pane draws it', () => {
    for (const layout of Object.keys(VIEW_LAYOUTS)) {
      for (const difference of DIFFERENCES) {
        for (const mode of SHADING_MODES) {
          const st = state({ layout, difference });
          const next = apply(st, modeChange(st, mode));
          expect(next.scene.shading).toBe(mode);
          // A map that compares two fixed modes would not show it: it goes off.
          expect(DIFFERENCE_PAIRS[next.view.difference], `${layout}, ${difference}`).toBe(undefined);
          const ps = panes(next);
          expect(ps.map((p) => p.mode), `${layout}, ${difference}, ${mode}`).toEqual(ps.map(() => mode));
          // What the user had stays when it already shows the mode.
          if (!['flat | Gouraud', 'Gouraud | Phong', 'flat | Gouraud | Phong'].includes(layout)) expect(next.view.layout).toBe(layout);
          if (!DIFFERENCE_PAIRS[difference]) expect(next.view.difference).toBe(difference);
        }
      }
    }
  });

  it('a specular model asked for is drawn: the Phong | Blinn-Phong split gives way to the single view', () => {
    for (const layout of Object.keys(VIEW_LAYOUTS)) {
      for (const specular of ['phong', 'blinn-phong']) {
        const st = state({ layout }, scene({ material: { specular: specular === 'phong' ? 'blinn-phong' : 'phong', alpha: 12 } }));
        const next = apply(st, specularChange(st, specular));
        expect(next.scene.material.specular).toBe(specular);
        for (const p of panes(next)) expect(p.scene.material.specular, `${layout} ${p.kind}`).toBe(specular);
        expect(next.view.layout).toBe(layout === 'Phong | Blinn-Phong (4α)' ? 'single' : layout);
      }
    }
  });
});

describe('markerLights', () => {
  it('gives each light its hue at full brightness, a switched-off one none, and leaves the scene alone', () => {
    const s = scene({ lights: [
      { type: 'ambient', Ia: [0.1, 0.1, 0.1] },
      { type: 'point', position: [1, 1, 1], Id: [0.25, 0.1, 0.05] },       // dim and warm
      { type: 'directional', direction: [0, -1, 0], Id: [0.2, 0.4, 0.8] }, // cool
      { type: 'point', position: [-1, 1, 1], Id: [0.9, 0.9, 0.9] },
      { type: 'point', position: [0, 1, 1], Id: [0, 0, 0] },
    ] });
    const m = markerLights(s, { lightsOff: [3] });
    expect(m[0]).toBe(s.lights[0]);
    expect(m[1].Id).toEqual([1, 0.4, 0.2]);
    expect(m[2].Id).toEqual([0.25, 0.5, 1]);
    expect(m[3].Id).toEqual([0, 0, 0]); // off
    expect(m[4].Id).toEqual([0, 0, 0]); // black stays black
    expect(m[1].position).toEqual([1, 1, 1]);
    expect(s.lights[1].Id).toEqual([0.25, 0.1, 0.05]);
  });
});

describe('paneRect', () => {
  it('tiles any width with no gap, no overlap and widths that differ by at most 1', () => {
    for (const n of [1, 2, 3]) {
      for (const width of [1, 2, 99, 100, 101, 1280, 1919]) {
        const rects = Array.from({ length: n }, (_, k) => paneRect(k, n, width));
        expect(rects[0].x).toBe(0);
        for (let k = 1; k < n; k++) expect(rects[k].x).toBe(rects[k - 1].x + rects[k - 1].width);
        expect(rects.reduce((s, r) => s + r.width, 0)).toBe(width);
        const ws = rects.map((r) => r.width);
        expect(Math.max(...ws) - Math.min(...ws)).toBeLessThanOrEqual(1);
      }
    }
  });
});

describe('glare', () => {
  // Vertices on the unit sphere's axes.
  const P = new Float32Array([1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1]);
  const withLights = (lights) => scene({ lights });

  it('reports the light whose falloff multiplies it most, over 2, at its nearest vertex', () => {
    // 1/d² at 0.5 from (0, 0, 1): factor 4. 1/(d) at 0.2 from (1, 0, 0): factor 5.
    const s = withLights([
      { type: 'point', position: [0, 0, 1.5], attenuation: [0, 0, 1] },
      { type: 'point', position: [1.2, 0, 0], attenuation: [0, 1, 0] },
    ]);
    const g = glare(s, { lightsOff: [] }, P);
    expect(g.k).toBe(1);
    expect(g.distance).toBeCloseTo(0.2, 6);
    expect(g.factor).toBeCloseTo(5, 5);
    // With light 1 off, light 0 is the one.
    const g0 = glare(s, { lightsOff: [1] }, P);
    expect(g0.k).toBe(0);
    expect(g0.distance).toBeCloseTo(0.5, 6);
    expect(g0.factor).toBeCloseTo(4, 5);
  });

  it('says nothing of lights without falloff, far lights, directional and ambient lights', () => {
    expect(glare(withLights([{ type: 'point', position: [0, 0, 1.01] }]), { lightsOff: [] }, P)).toBe(null); // [1, 0, 0]
    expect(glare(withLights([{ type: 'point', position: [0, 0, 1.8], attenuation: [0, 0, 1] }]), { lightsOff: [] }, P)).toBe(null); // 1/0.64 < 2
    expect(glare(withLights([{ type: 'directional', direction: [0, 0, -1] }, { type: 'ambient' }]), { lightsOff: [] }, P)).toBe(null);
    // A spot light falls off too.
    const spot = glare(withLights([{ type: 'spot', position: [0, 1.1, 0], direction: [0, -1, 0], attenuation: [0, 0, 1] }]), { lightsOff: [] }, P);
    expect(spot.factor).toBeCloseTo(100, 3);
  });
});

describe('aiming a spot (issue 18)', () => {
  const scene = () => readScene({ transform: { translate: [0, 0, -1] }, lights: [{ type: 'spot', position: [0, 2, -1], direction: [0, 0, -1], cutoff: 20 }, { type: 'point', position: [0, 0, 1] }] });
  const commitTo = (s, fn) => { const d = structuredClone(s); fn(d); return d; };

  it('aims it at the mesh\'s centre and keeps it there as it moves; a point light has no aim', () => {
    const st = { scene: scene(), view: { ...VIEW_DEFAULTS } };
    const aimed = commitTo(st, aimChange(0, 'center'));
    expect(aimed.scene.lights[0]).toMatchObject({ aim: 'center', direction: [0, -1, 0] });
    const moved = commitTo(aimed, moveLight(0, [3, 0, -1]));
    expect(moved.scene.lights[0]).toMatchObject({ position: [3, 0, -1], direction: [-1, 0, 0] });
    // Unaimed, moving keeps the axis (the cone leaves the mesh, as before).
    const free = commitTo(commitTo(moved, aimChange(0, null)), moveLight(0, [0, 5, 5]));
    expect(free.scene.lights[0].aim).toBeUndefined();
    expect(free.scene.lights[0].direction).toEqual([-1, 0, 0]);
    expect(commitTo(st, aimChange(1, 'center')).scene.lights[1]).toEqual(st.scene.lights[1]);
    expect(readScene(moved.scene)).toEqual(moved.scene);
  });

  it('aims it at a point, and never at its own position', () => {
    const st = { scene: scene(), view: { ...VIEW_DEFAULTS } };
    expect(commitTo(st, aimChange(0, [1, 2, 3])).scene.lights[0]).toMatchObject({ aim: [1, 2, 3], direction: [0.242536, 0, 0.970143] }); // (1, 0, 4) / sqrt(17)
    expect(commitTo(st, aimChange(0, [0, 2, -1])).scene.lights[0]).toEqual(st.scene.lights[0]);
  });
});

describe('a scene file\'s view and a preset\'s scene (issue 18)', () => {
  it('has the scene file\'s menus, in the link\'s keys less the pitfalls', () => {
    expect(Object.keys(VIEW_LAYOUTS)).toEqual([...LAYOUTS]);
    expect(Object.values(VIEW_LAYOUTS).every((kinds) => kinds.length > 0)).toBe(true);
    expect(sceneView({ ...VIEW_DEFAULTS, wireframe: 'edges', lightsOff: [2] })).toEqual({ layout: 'single', difference: 'off', lightsOff: [2], markers: true, wireframe: 'edges', normalLines: 'none' });
  });

  it('is still a preset after orbiting or another mode, not after another mesh, light or material', () => {
    const p = readScene(presetById('lost-highlight').scene);
    expect(isPresetScene(p, { ...p, camera: { ...p.camera, eye: [1, 2, 3] }, shading: 'phong' })).toBe(true);
    expect(isPresetScene(p, { ...p, mesh: { shape: 'sphere', segments: 12, rings: 6, radius: 1, fit: false } })).toBe(false);
    expect(isPresetScene(p, { ...p, lights: [] })).toBe(false);
    expect(isPresetScene(p, { ...p, material: { ...p.material, alpha: 4 } })).toBe(false);
  });
});
