// The panel's Pitfalls folder: the lecture's warnings, switched on to see what they do. Each
// says what it breaks; when it changes no pixel of the current scene, the note says so and
// offers a scene where it does (pitfall-notes.js).
import { PITFALL_NAMES } from '../shading/program-features.js';
import { PITFALL_EXPLANATIONS, PITFALL_LABELS } from './presets.js';
import { pitfallNote } from './pitfall-notes.js';

export function pitfallsFolder({ store, gui, model, actions, commitView }) {
  const folder = gui.addFolder('Pitfalls');
  const notes = {};
  for (const name of PITFALL_NAMES) {
    const c = folder.add(model.view.pitfalls, name).name(PITFALL_LABELS[name]).onChange((v) => commitView({ pitfalls: { [name]: v } }, `pitfall.${name}`));
    const note = document.createElement('div');
    note.className = 'lil-note pitfall-note';
    note.dataset.pitfall = name;
    const text = document.createElement('p');
    text.textContent = PITFALL_EXPLANATIONS[name];
    const none = document.createElement('p');
    none.className = 'no-effect';
    none.hidden = true;
    const offer = document.createElement('button');
    offer.type = 'button';
    offer.className = 'offer';
    offer.hidden = true;
    offer.addEventListener('click', () => {
      const o = pitfallNote(name, store.state, notes[name].effect).offer;
      if (o.preset) actions.loadPreset(o.preset, { pitfalls: { [name]: true } }); else store.commit(o.change);
    });
    offer.textContent = pitfallNote(name, store.state).offer.label;
    note.append(text, none, offer);
    c.domElement.after(note);
    notes[name] = { note, none, offer, effect: undefined };
  }
  folder.close();

  return {
    /** effects: { pitfall: true (changes pixels) | false (changes none) | undefined (unknown, or off) }. */
    setEffects(effects, size = null) {
      for (const name of PITFALL_NAMES) {
        const n = notes[name];
        const said = pitfallNote(name, store.state, effects[name], size);
        n.effect = effects[name];
        n.none.hidden = !said.text;
        n.offer.hidden = !said.text;
        n.note.dataset.effect = effects[name] === undefined ? '' : effects[name] ? 'changes' : 'none';
        if (said.text) n.none.textContent = said.text;
        n.offer.textContent = said.offer.label;
      }
    },
  };
}
