// A pitfall's note is true in every mode: it says which modes the pitfall affects, and where no
// pane draws one of them it says so and offers the mode where it shows, instead of "in this
// scene it changes no pixel" and a preset to open.
import { describe, it, expect } from 'vitest';
import { pitfallNote, modesWithPitfalls } from '../../src/app/pitfall-notes.js';
import { PITFALL_EXPLANATIONS, PITFALL_MODES } from '../../src/app/presets.js';
import { VIEW_DEFAULTS, panes } from '../../src/app/state.js';
import { readScene, DEFAULT_SCENE } from '../../src/scene/scene.js';
import { PITFALL_NAMES } from '../../src/shading/program-features.js';

const stateOf = (shading, view = {}) => ({
  scene: readScene({ ...structuredClone(DEFAULT_SCENE), shading }, { source: 'test' }),
  view: { ...VIEW_DEFAULTS, ...view, pitfalls: { ...VIEW_DEFAULTS.pitfalls, ...view.pitfalls } },
});

describe('pitfall notes', () => {
  it('each explanation starts with the modes the pitfall affects', () => {
    for (const name of PITFALL_NAMES) {
      const lead = PITFALL_MODES[name].length === 3 ? 'In every mode (flat, Gouraud and Phong): ' : 'Phong only: ';
      expect(PITFALL_EXPLANATIONS[name].startsWith(lead), `${name}: ${PITFALL_EXPLANATIONS[name]}`).toBe(true);
    }
    expect(PITFALL_MODES.noRenormalize).toEqual(['phong']);
  });

  it('no renormalization in Gouraud or flat: Phong only, not drawn here, and an offer of Phong that keeps the pitfall on', () => {
    for (const mode of ['gouraud', 'flat']) {
      const state = stateOf(mode, { pitfalls: { noRenormalize: true } });
      // What the explainer measures there: no pixel changes.
      const note = pitfallNote('noRenormalize', state, false, { width: 959, height: 711 });
      expect(note.text).toBe(`It shows only in Phong, and this view draws ${mode === 'flat' ? 'flat' : 'Gouraud'}: here it changes nothing.`);
      expect(note.text).not.toMatch(/lost highlight|changes no pixel/);
      expect(note.offer.label).toBe('Show it in Phong');
      expect(note.offer.change).toEqual({ scene: { shading: 'phong' } });
    }
  });

  it('a split with its own modes: the note follows the panes, and Phong from a flat | Gouraud split shows it alone', () => {
    const split = stateOf('phong', { layout: 'flat | Gouraud', pitfalls: { noRenormalize: true } });
    expect(modesWithPitfalls(split)).toEqual(['flat', 'gouraud']);
    const note = pitfallNote('noRenormalize', split, false);
    expect(note.text).toBe('It shows only in Phong, and this view draws flat and Gouraud: here it changes nothing.');
    expect(note.offer.change).toEqual({ scene: { shading: 'phong' }, view: { layout: 'single' } });
    const after = { ...split, scene: { ...split.scene, shading: 'phong' }, view: { ...split.view, layout: 'single' } };
    expect(panes(after).map((p) => p.mode)).toEqual(['phong']);
    // Gouraud | Phong draws it in its Phong pane: what the measure says is what the note says.
    const gp = stateOf('gouraud', { layout: 'Gouraud | Phong', pitfalls: { noRenormalize: true } });
    expect(pitfallNote('noRenormalize', gp, true).text).toBe(null);
  });

  it('a map of two modes draws no pitfall: the note says so in every mode', () => {
    const map = stateOf('phong', { difference: 'Gouraud vs Phong', pitfalls: { noMax: true } });
    const note = pitfallNote('noMax', map, undefined);
    expect(note.text).toBe('It shows only in flat, Gouraud and Phong, and the Gouraud vs Phong map compares the two modes without the pitfalls: here it changes nothing.');
    expect(note.offer).toMatchObject({ label: 'Show it in Phong', change: { scene: { shading: 'phong' }, view: { difference: 'off' } } });
  });

  it('in a mode it affects: the measured "no pixel" with its preset, or nothing to add', () => {
    const state = stateOf('phong', { pitfalls: { noRenormalize: true, modelMatrixNormals: true } });
    expect(pitfallNote('noRenormalize', state, true).text).toBe(null);
    const none = pitfallNote('modelMatrixNormals', stateOf('gouraud', { pitfalls: { modelMatrixNormals: true } }), false, { width: 959, height: 711 });
    expect(none.text).toMatch(/^In this scene it changes no pixel inside the surface as drawn \(959 × 711: /);
    expect(none.offer).toEqual({ label: 'Open “M vs M^-T (squashed sphere)”, where it shows', preset: 'normal-matrix' });
    // Off: nothing to say, the preset still on offer.
    expect(pitfallNote('noMax', stateOf('flat'), undefined)).toEqual({ text: null, offer: { label: 'Open “light behind the surface”, where it shows', preset: 'light-behind' } });
  });
});
