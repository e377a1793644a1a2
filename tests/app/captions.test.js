// Each pane's caption names what is drawn there. The expectations below are written from the
// lecture (Angel & Shreiner ch. 6, ../shared/seed/lighting-lecture.txt), not from the caption
// code. Per light k, with i·n = cos θ:
//
//   R = Σ_k f_k(d) · ( ka·Ia_k + kd·Id_k·max(i·n, 0) + ks·Is_k·max(r·v, 0)^α · [i·n > 0] )
//
//   - Blinn-Phong replaces r·v by n·h, h = (i + v)/|i + v|.
//   - f(d) = 1/(a + b·d + c·d²); the lecture's vertex shader attenuates the light's ambient part
//     too (Ia_pp0 = Ia / d²), and so does the lab (shaders/lights.glsl, docs/lighting.md), so
//     with falloff ka·Ia sits inside f(d)·( … ).
//   - [i·n > 0] is the guard costhetag0: 1 where the light is in front of the surface (the
//     slide's caption says the opposite; docs/lecture.md, slip 1).
//   - flat lights each face once with its face normal n_f; Gouraud lights the vertices and
//     interpolates colours; Phong interpolates n, renormalizes it and lights every pixel.
//   - The pitfalls: no renormalization exists only where a normal is interpolated and used per
//     pixel (Phong); normals by M instead of M^-T and no max(…, 0) change every mode; no guard
//     changes only a scene that has a specular term.
import { describe, it, expect } from 'vitest';
import { paneCaption, MODE_CAPTIONS, PITFALL_CAPTIONS } from '../../src/app/captions.js';
import { panes, VIEW_DEFAULTS } from '../../src/app/state.js';
import { readScene } from '../../src/scene/scene.js';
import { PITFALL_NAMES, SHADING_MODES } from '../../src/shading/program-features.js';

const NAMES = { flat: 'Flat', gouraud: 'Gouraud', phong: 'Phong' };

// How a caption must mention each pitfall that is on and changes the pane (and never otherwise).
const MENTIONS = {
  noRenormalize: /not renormalized/,
  modelMatrixNormals: /normals by M\b.*M\^-T/,
  noMax: /no max\(/,
  noSpecularGuard: /no i·n > 0 guard/,
};
const applies = (p, { mode, specular }) => ({
  noRenormalize: mode === 'phong',
  modelMatrixNormals: true,
  noMax: true,
  noSpecularGuard: specular,
})[p];

const FALLOFFS = {
  none: [{ type: 'point', position: [2, 2, 3], attenuation: [1, 0, 0] }, { type: 'directional', direction: [0, -1, -1] }],
  'inverse square': [{ type: 'point', position: [2, 2, 3], attenuation: [0, 0, 1] }],
  'linear, on a spot light': [{ type: 'ambient' }, { type: 'spot', position: [0, 2, 2], direction: [0, -1, -1], attenuation: [1, 0.5, 0] }],
};

const subsets = (names) => names.reduce((all, p) => all.flatMap((s) => [s, [...s, p]]), [[]]);
const escape = (s) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

/** Check one caption against the lecture's formula for this combination. */
function check(caption, { mode, model, alpha, ks, falloff, on }, label) {
  const { name, formula: f } = caption;
  const specular = ks > 0;
  const N = mode === 'flat' ? 'n_f' : 'n';
  const has = (s, yes = true) => (yes ? expect(f, `${label}: "${s}" in\n${f}`).toContain(s) : expect(f, `${label}: no "${s}" in\n${f}`).not.toContain(s));

  expect(name, label).toBe(NAMES[mode]);

  // Where the reflection is evaluated, and with which normal.
  if (mode === 'flat') expect(f, label).toMatch(/one colour per face.*centroid.*face normal n_f/);
  if (mode === 'gouraud') expect(f, label).toMatch(/each vertex.*interpolated/);
  if (mode === 'phong') {
    expect(f, label).toMatch(/per pixel/);
    if (on.includes('noRenormalize')) expect(f, label).not.toMatch(/interpolated and renormalized/);
    else expect(f, label).toMatch(/n interpolated and renormalized/);
  }
  if (mode !== 'flat') has('n_f', false);

  // Diffuse: kd·Id·max(i·n, 0), or without the max.
  if (on.includes('noMax')) { has(`kd·Id·(i·${N})`); has(`max(i·${N}, 0)`, false); } else has(`kd·Id·max(i·${N}, 0)`);

  // Specular: the model's cosine to the power α (to 4 significant digits), with or without the guard.
  const phongTerm = 'ks·Is·max(r·v, 0)^', blinnTerm = `ks·Is·max(${N}·h, 0)^`;
  if (specular) {
    const term = model === 'phong' ? phongTerm : blinnTerm;
    has(term);
    has(model === 'phong' ? blinnTerm : phongTerm, false);
    const shown = Number(f.slice(f.indexOf(term) + term.length).match(/^[0-9.]+/)[0]);
    expect(Math.abs(shown - alpha) / alpha, `${label}: exponent ${shown} for α = ${alpha}`).toBeLessThan(5e-4);
    if (on.includes('noSpecularGuard')) has(`0 where i·${N}`, false);
    else { has(`0 where i·${N} ≤ 0`); has(`0 where i·${N} > 0`, false); }
  } else {
    has('ks·Is', false);
    has(', 0)^', false);
    has('guard', false);
  }
  // h only where Blinn-Phong's specular is drawn.
  if (specular && model === 'blinn-phong') has('h = (i + v)/|i + v|');
  else { has('h =', false); has('·h', false); }

  // Falloff: named, and applied to everything the light carries, its ambient part too.
  if (falloff) {
    has('f(d) = 1/(a + b·d + c·d²)');
    expect(f, `${label}: ka·Ia inside f(d)·( … ) in\n${f}`).toMatch(new RegExp(`Σ f\\(d\\)·\\(ka·Ia \\+ ${escape(`kd·Id·${on.includes('noMax') ? '(' : 'max('}`)}`));
  } else {
    has('f(d)', false);
    has('ka·Ia');
  }

  // Each pitfall that is on and changes this pane is named; no other.
  let named = 0;
  for (const p of PITFALL_NAMES) {
    const shown = on.includes(p) && applies(p, { mode, specular });
    if (shown) named++;
    expect(MENTIONS[p].test(f), `${label}: ${p} ${shown ? 'named' : 'not named'} in\n${f}`).toBe(shown);
  }
  expect((f.match(/pitfall/g) ?? []).length, `${label}: one "pitfall" per pitfall shown in\n${f}`).toBe(named);
}

describe('paneCaption', () => {
  it('names mode, specular model, α, falloff and each pitfall, for every combination', () => {
    let n = 0;
    for (const mode of SHADING_MODES) {
      for (const model of ['phong', 'blinn-phong']) {
        for (const [fname, lights] of Object.entries(FALLOFFS)) {
          for (const [alpha, ks] of [[32, [1, 1, 1]], [0.5, [0, 0, 0.2]], [123.456, [0, 0, 0]]]) {
            const scene = readScene({ material: { alpha, ks, specular: model }, lights, shading: mode });
            for (const on of subsets(PITFALL_NAMES)) {
              const pitfalls = { ...VIEW_DEFAULTS.pitfalls, debugNaN: false, ...Object.fromEntries(on.map((p) => [p, true])) };
              const label = `${mode} ${model} α=${alpha} ks=${ks} falloff ${fname} [${on.join(', ')}]`;
              check(paneCaption({ scene, mode, pitfalls }), { mode, model, alpha, ks: Math.max(...ks), falloff: fname !== 'none', on }, label);
              n++;
            }
          }
        }
      }
    }
    expect(n).toBe(3 * 2 * 3 * 3 * 16);
  });

  it('takes the title it is given over the mode\'s name, and the pane\'s mode over the scene\'s', () => {
    const scene = readScene({ shading: 'flat' });
    const c = paneCaption({ scene, mode: 'phong', pitfalls: VIEW_DEFAULTS.pitfalls }, { title: 'Phong, correct' });
    expect(c.name).toBe('Phong, correct');
    expect(c.formula).toMatch(/per pixel/);
    expect(c.formula).not.toContain('n_f');
  });

  it('has a caption for every mode and a phrase for every pitfall', () => {
    expect(Object.keys(MODE_CAPTIONS).sort()).toEqual([...SHADING_MODES].sort());
    expect(Object.keys(PITFALL_CAPTIONS).sort()).toEqual([...PITFALL_NAMES].sort());
  });
});

describe('the captions of the panes', () => {
  const state = (scene, view) => ({ scene: readScene(scene), view: { ...VIEW_DEFAULTS, ...view } });

  it('in every layout, name each pane\'s own mode, model, α and pitfalls', () => {
    for (const model of ['phong', 'blinn-phong']) {
      for (const on of subsets(PITFALL_NAMES)) {
        const pitfalls = { ...VIEW_DEFAULTS.pitfalls, ...Object.fromEntries(on.map((p) => [p, true])) };
        const s = { material: { alpha: 20, specular: model }, lights: FALLOFFS['inverse square'], shading: 'phong' };
        const ps = panes(state(s, { layout: 'flat | Gouraud | Phong', pitfalls }));
        ps.forEach((p, k) => check(p.caption, { mode: SHADING_MODES[k], model, alpha: 20, ks: 1, falloff: true, on }, `${model} pane ${k} [${on}]`));
        // Phong against Blinn-Phong: each pane its own model, Blinn-Phong with 4α.
        const [a, b] = panes(state({ ...s, shading: 'gouraud' }, { layout: 'Phong | Blinn-Phong (4α)', pitfalls }));
        check({ ...a.caption, name: 'Gouraud' }, { mode: 'gouraud', model: 'phong', alpha: 20, ks: 1, falloff: true, on }, `Phong pane [${on}]`);
        check({ ...b.caption, name: 'Gouraud' }, { mode: 'gouraud', model: 'blinn-phong', alpha: 80, ks: 1, falloff: true, on }, `Blinn-Phong pane [${on}]`);
        // Correct against with pitfalls: the first names none.
        const [c, w] = panes(state(s, { layout: 'correct | with pitfalls', pitfalls }));
        check({ ...c.caption, name: 'Phong' }, { mode: 'phong', model, alpha: 20, ks: 1, falloff: true, on: [] }, `correct pane [${on}]`);
        check({ ...w.caption, name: 'Phong' }, { mode: 'phong', model, alpha: 20, ks: 1, falloff: true, on }, `with-pitfalls pane [${on}]`);
      }
    }
  });

  it('speak of falloff only while a light that falls off is switched on', () => {
    const s = { lights: [{ type: 'point', position: [2, 2, 3] }, { type: 'point', position: [-2, 2, 3], attenuation: [0, 0, 1] }] };
    const [lit] = panes(state(s, {}));
    check(lit.caption, { mode: 'phong', model: 'phong', alpha: 10, ks: 1, falloff: true, on: [] }, 'both on');
    const [off] = panes(state(s, { lightsOff: [1] }));
    check(off.caption, { mode: 'phong', model: 'phong', alpha: 10, ks: 1, falloff: false, on: [] }, 'the falling-off light off');
  });
});
