// What a switched-on pitfall's note says beyond what it breaks, true in every mode: where no
// pane draws a mode the pitfall affects (no renormalization under Gouraud), that it shows only
// in those modes, with an offer to switch to one; where it is drawn but changes no pixel of
// this scene (measured, explain.js), that, with the preset where it shows. Pure.
import { panes as panesOf, DIFFERENCE_PAIRS, modeChange } from './state.js';
import { MODE_CAPTIONS } from './captions.js';
import { PITFALL_MODES, PITFALL_PRESETS, presetById, modesInWords } from './presets.js';

/** The shading modes the view draws with its pitfalls on (a map of two modes draws none). */
export function modesWithPitfalls(state) {
  const d = state.view.difference;
  if (DIFFERENCE_PAIRS[d]) return [];
  if (d !== 'off') return [state.scene.shading];
  return [...new Set(panesOf(state).filter((p) => p.kind !== 'correct').map((p) => p.mode))];
}

/**
 * The note of pitfall `name` in `state`, given what was measured (`effect`: true, false or
 * undefined; `size` the picture measured): { text (null: nothing to add), offer: { label, and
 * preset (an id to open with the pitfall on) or change (a commit) } }.
 */
export function pitfallNote(name, state, effect, size = null) {
  const preset = presetById(PITFALL_PRESETS[name]);
  const presetOffer = { label: `Open “${preset.name}”, where it shows`, preset: preset.id };
  if (!state.view.pitfalls[name]) return { text: null, offer: presetOffer };
  const modes = PITFALL_MODES[name];
  const drawn = modesWithPitfalls(state);
  if (!drawn.some((m) => modes.includes(m))) {
    const d = state.view.difference;
    const target = modes.includes(state.scene.shading) ? state.scene.shading : modes[modes.length - 1];
    const here = DIFFERENCE_PAIRS[d] ? `the ${d} map compares the two modes without the pitfalls` : `this view draws ${modesInWords(drawn)}`;
    return {
      text: `It shows only in ${modesInWords(modes)}, and ${here}: here it changes nothing.`,
      offer: { label: `Show it in ${MODE_CAPTIONS[target].name}`, change: modeChange(state, target) },
    };
  }
  if (effect === false) {
    // What was measured: the picture as drawn, every pixel of it.
    const measured = size ? ` inside the surface as drawn (${size.width} × ${size.height}: none by more than the 1/255 of rounding; antialiased edges may move by a few 1/255)` : '';
    return { text: `In this scene it changes no pixel${measured}.`, offer: presetOffer };
  }
  return { text: null, offer: presetOffer };
}
