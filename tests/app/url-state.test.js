import { describe, it, expect } from 'vitest';
import { sceneToHash, sceneFromHash, stateToHash, stateFromHash, linkView, readView } from '../../src/app/url-state.js';
import { VIEW_DEFAULTS, VIEW_LAYOUTS, DIFFERENCES, WIREFRAMES, NORMAL_LINES, LINK_VIEW_KEYS } from '../../src/app/state.js';
import { PITFALL_NAMES } from '../../src/shading/program-features.js';
import { readScene, defaultScene, SceneError } from '../../src/scene/scene.js';

describe('the scene in the URL', () => {
  it('round-trips a scene through the hash', () => {
    const scene = readScene({ mesh: { shape: 'cube' }, shading: 'gouraud', lights: [{ type: 'spot', position: [1, 2, 3], direction: [0, -1, 0], cutoff: 30 }], material: { specular: 'blinn-phong', alpha: 64 } });
    const hash = sceneToHash(scene);
    expect(hash).toMatch(/^#scene=[A-Za-z0-9_-]+$/);
    expect(sceneFromHash(hash)).toEqual(scene);
  });

  it('keeps the default scene within a usable link length', () => {
    expect(sceneToHash(defaultScene()).length).toBeLessThan(1200);
  });

  it('ignores a hash that holds no scene, and names the field of a bad one', () => {
    expect(sceneFromHash('#')).toBe(null);
    expect(sceneFromHash('#other=1')).toBe(null);
    const bad = sceneToHash({ ...defaultScene(), shading: 'toon' });
    expect(() => sceneFromHash(bad)).toThrow(SceneError);
    expect(() => sceneFromHash(bad)).toThrow(/link: shading: expected one of/);
    expect(() => sceneFromHash('#scene=%%%')).toThrow(/link: .*not valid JSON/);
  });
});

// ---- the whole picture in the link: scene and the view's part that changes what is drawn

const b64 = (obj) => Buffer.from(JSON.stringify(obj)).toString('base64url');
const richScene = () => readScene({
  description: 'α = 32 on a 16 × 8 sphere — Gouraud loses the highlight',
  mesh: { shape: 'torus', radius: 1, tube: 0.3, segments: 24, sides: 12 },
  normals: { weighting: 'area' },
  transform: { scale: [1, 0.5, 2], rotate: [10, 20, 30], translate: [0.1, -0.2, 0.3] },
  camera: { eye: [1, 2, 4], at: [0, 0.5, 0], up: [0, 1, 0], projection: { type: 'perspective', fovy: 30, near: 0.5, far: 50 } },
  material: { ka: [0.2, 0.3, 0.4], kd: [0.6, 0.5, 0.4], ks: [0.9, 0.8, 0.7], alpha: 48, specular: 'blinn-phong', twoSided: true },
  lights: [
    { type: 'ambient', Ia: [0.05, 0.1, 0.15] },
    { type: 'point', position: [2, 2, 3], attenuation: [1, 0.2, 0.05] },
    { type: 'spot', space: 'eye', position: [0, 0, 0], direction: [0, 0, -1], exponent: 8, cutoff: 25 },
    { type: 'directional', direction: [-1, -1, -1], Id: [0.3, 0.3, 0.6] },
  ],
  shading: 'flat',
  background: [0.1, 0.2, 0.3],
  pitfalls: { noMax: true },
  gouraud: { clampVertexColor: false },
});
const linkPart = (view) => Object.fromEntries(LINK_VIEW_KEYS.map((k) => [k, view[k]]));

describe('the state in the URL', () => {
  it('round-trips every part of the scene and of the view that changes the picture', () => {
    const scene = richScene();
    const view = {
      ...VIEW_DEFAULTS,
      layout: 'Phong | Blinn-Phong (4α)', difference: 'flat vs Gouraud',
      pitfalls: { ...VIEW_DEFAULTS.pitfalls, noRenormalize: true, noSpecularGuard: true },
      lightsOff: [1, 3], markers: false, wireframe: 'edges + vertices', normalLines: 'both',
    };
    const back = stateFromHash(stateToHash(scene, view));
    expect(back.scene).toEqual(scene);
    expect(back.view).toEqual(linkPart(view));
  });

  it('round-trips each value of each view key alone', () => {
    const scene = richScene();
    const values = {
      layout: Object.keys(VIEW_LAYOUTS), difference: DIFFERENCES, wireframe: WIREFRAMES, normalLines: NORMAL_LINES, markers: [true, false],
      pitfalls: PITFALL_NAMES.map((p) => ({ ...VIEW_DEFAULTS.pitfalls, [p]: true })),
      lightsOff: [[], [0], [3], [0, 1, 2, 3]],
    };
    expect(Object.keys(values).sort()).toEqual([...LINK_VIEW_KEYS].sort());
    for (const [key, list] of Object.entries(values)) {
      for (const v of list) {
        const view = { ...VIEW_DEFAULTS, [key]: v };
        expect(stateFromHash(stateToHash(scene, view)).view, `${key} = ${JSON.stringify(v)}`).toEqual(linkPart(view));
      }
    }
  });

  it('leaves out what does not change the picture, and the view part when it is the default', () => {
    const scene = defaultScene();
    const plain = stateToHash(scene, VIEW_DEFAULTS);
    expect(plain).toBe(sceneToHash(scene));
    expect(plain).not.toContain('view=');
    const extras = { ...VIEW_DEFAULTS, glsl: true, plots: false, selectedLight: 0, probe: { pane: 0, u: 0.5, v: 0.5 }, panelOpen: false, chrome: false, help: true, budget: 5 };
    expect(stateToHash(scene, extras)).toBe(plain);
    expect(linkView({ ...VIEW_DEFAULTS, markers: false, pitfalls: { ...VIEW_DEFAULTS.pitfalls, noMax: true }, lightsOff: [0] })).toEqual({ markers: false, pitfalls: ['noMax'], lightsOff: [0] });
    // A link without a view part opens with the default view.
    expect(stateFromHash(plain).view).toEqual(linkPart(VIEW_DEFAULTS));
  });

  it('rounds numbers to 6 significant digits, and reads the parts in either order, with or without #', () => {
    const scene = readScene({ camera: { eye: [1 / 3, 2 / 3, 3.000000123], at: [0, 0, 0], up: [0, 1, 0] } });
    const back = sceneFromHash(sceneToHash(scene));
    expect(back.camera.eye).toEqual([0.333333, 0.666667, 3]);
    const hash = stateToHash(scene, { ...VIEW_DEFAULTS, layout: 'Gouraud | Phong' });
    const [s, v] = hash.slice(1).split('&');
    expect(stateFromHash(`#${v}&${s}`)).toEqual(stateFromHash(hash));
    expect(stateFromHash(`${s}&${v}`)).toEqual(stateFromHash(hash));
    expect(stateFromHash('#view=e30')).toBe(null); // a view with no scene is no link
  });

  it('names what is wrong in a bad view part, as a SceneError of the link', () => {
    const s = sceneToHash(richScene()); // four lights
    const bad = (view) => () => stateFromHash(`${s}&view=${typeof view === 'string' ? view : b64(view)}`);
    expect(bad('%%%')).toThrow(SceneError);
    expect(bad('%%%')).toThrow(/^link: view: not valid base64url JSON/);
    expect(bad(Buffer.from('{"layout":').toString('base64url'))).toThrow(/^link: view: not valid base64url JSON/);
    expect(bad([1, 2])).toThrow(/^link: view\.: expected an object/);
    expect(bad({ zoom: 2 })).toThrow(/view\.zoom: unknown key; allowed: layout, difference/);
    expect(bad({ glsl: true })).toThrow(/view\.glsl: unknown key/);
    expect(bad({ layout: 'quad' })).toThrow(/view\.layout: expected one of "single", .*got "quad"/);
    expect(bad({ difference: 'all' })).toThrow(/view\.difference: expected one of/);
    expect(bad({ wireframe: true })).toThrow(/view\.wireframe: expected one of/);
    expect(bad({ normalLines: 'all' })).toThrow(/view\.normalLines: expected one of/);
    expect(bad({ markers: 'yes' })).toThrow(/view\.markers: expected true or false/);
    expect(bad({ pitfalls: 'noMax' })).toThrow(/view\.pitfalls: expected a list of pitfall names/);
    expect(bad({ pitfalls: ['noMax', 'noFresnel'] })).toThrow(/view\.pitfalls: unknown pitfall "noFresnel"/);
    expect(bad({ lightsOff: [4] })).toThrow(/view\.lightsOff: expected a list of light indices from 0 to 3/);
    expect(bad({ lightsOff: [-1] })).toThrow(/view\.lightsOff/);
    expect(bad({ lightsOff: [0.5] })).toThrow(/view\.lightsOff/);
    expect(bad({ lightsOff: 1 })).toThrow(/view\.lightsOff/);
    try { bad({ layout: 'quad' })(); } catch (err) { expect([err.field, err.source]).toEqual(['view.layout', 'link']); }
  });

  it('reads a view part leniently only where it is harmless: repeated and unsorted light indices', () => {
    const back = stateFromHash(`${sceneToHash(richScene())}&view=${b64({ lightsOff: [3, 1, 3], pitfalls: ['noMax', 'noMax'] })}`);
    expect(back.view.lightsOff).toEqual([1, 3]);
    expect(back.view.pitfalls).toEqual({ ...VIEW_DEFAULTS.pitfalls, noMax: true });
    expect(readView({}, { lights: 2 })).toEqual(linkPart(VIEW_DEFAULTS));
  });

  it('names the field of a tampered scene part, whatever the view part says', () => {
    const good = stateToHash(richScene(), { ...VIEW_DEFAULTS, layout: 'Gouraud | Phong' });
    const view = good.slice(good.indexOf('&'));
    const scene = { ...richScene(), lights: [{ type: 'point', position: [0, 0, 'x'] }] };
    expect(() => stateFromHash(`${sceneToHash(scene)}${view}`)).toThrow(/^link: lights\[0\]\.position/);
    expect(() => stateFromHash(`#scene=${b64({ mesh: { shape: 'sphere' }, shadng: 'flat' })}${view}`)).toThrow(/link: shadng: unknown key \(did you mean "shading"\?\)/);
  });
});
