// The panel's Lights folder: a sub-folder per light (rebuilt when the lights' types change),
// with a spot's aim, and the button that adds one.
import { LIGHT_TYPES } from '../scene/scene.js';
import { MAX_LIGHTS } from '../shading/program-features.js';
import { moveLight } from './state.js';
import { showNote } from './panel-model.js';

// Where a spot points: along its own axis, or at a target it keeps as it moves (scene.js aim).
const AIMS = Object.freeze({ none: 'its own axis (u)', center: 'the mesh\'s centre', point: 'the probed point' });
const aimName = (L) => (L.aim === undefined ? AIMS.none : L.aim === 'center' ? AIMS.center : AIMS.point);
const fmt = (v) => v.map((x) => Number(x.toFixed(3))).join(', ');

export function lightsFolder({ store, gui, model, ui, actions, commitView, refreshDisplays }) {
  Object.assign(ui, { newLightType: 'point', lightsOn: [], aims: [] });
  const folder = gui.addFolder('Lights');
  folder.add(ui, 'newLightType', LIGHT_TYPES).name('new light type');
  const addCtl = folder.add({ add: () => actions.addLight(ui.newLightType) }, 'add').name('add light');
  let lightFolders = [];
  const aimNotes = [];

  // An aimed spot moved from here turns to keep its aim (state.js moveLight); its axis set by
  // hand is its own again (the aim goes).
  function vectorControls(f, k, field, label, min, max) {
    const vec = model.scene.lights[k][field];
    ['x', 'y', 'z'].forEach((axis, i) => f.add(vec, String(i), min, max, 0.01).name(`${label}.${axis}`).onChange(() => {
      const source = { source: `panel:light${k}.${field}` };
      if (field === 'position') store.commit(moveLight(k, vec), source);
      else store.commit((d) => { d.scene.lights[k][field] = [...vec]; delete d.scene.lights[k].aim; d.view.selectedLight = k; }, source);
    }));
  }
  // A spot's aim: a menu, and under it what it is aimed at and a button that aims it at the
  // point the probe reads (a click or tap on the surface), shown while the probe is open.
  function aimControls(f, k) {
    ui.aims[k] = aimName(model.scene.lights[k]);
    const aimNote = document.createElement('div');
    aimNote.className = 'lil-note aim-note';
    const text = document.createElement('p');
    const toProbe = document.createElement('button');
    toProbe.type = 'button';
    toProbe.className = 'offer';
    toProbe.textContent = 'Aim at the point the probe reads';
    aimNote.append(text, toProbe);
    const aim = (to) => {
      if (actions.aimLight(k, to)) return;
      aimNote.hidden = false;
      showNote(text, 'No surface under the probe: click or tap the surface first, then aim.');
      ui.aims[k] = aimName(store.state.scene.lights[k]);
      refreshDisplays();
    };
    toProbe.addEventListener('click', () => aim('probe'));
    const c = f.add(ui.aims, String(k), Object.values(AIMS)).name('aim at').onChange((v) => aim(v === AIMS.center ? 'center' : v === AIMS.point ? 'probe' : null));
    c.domElement.after(aimNote);
    aimNotes[k] = { note: aimNote, text, toProbe };
  }
  function lightControls(k) {
    const L = model.scene.lights[k];
    const f = folder.addFolder(`${k + 1}: ${L.type}`);
    const edit = (field) => (v) => store.commit((d) => { d.scene.lights[k][field] = Array.isArray(v) ? [...v] : v; d.view.selectedLight = k; }, { source: `panel:light${k}.${field}` });
    if (L.position) vectorControls(f, k, 'position', 'p0 (world)', -5, 5);
    if (L.type === 'spot') aimControls(f, k);
    if (L.direction) vectorControls(f, k, 'direction', L.type === 'spot' ? 'u, axis' : 'direction of travel', -1, 1);
    if (L.type === 'spot') {
      f.add(L, 'exponent', 0, 200, 0.5).name('e (cos^e)').onChange(edit('exponent'));
      f.add(L, 'cutoff', 0, 180, 0.5).name('cutoff (degrees)').onChange(edit('cutoff'));
    }
    for (const c of ['Ia', 'Id', 'Is']) if (L[c]) f.addColor(L, c).name(c).onChange(() => edit(c)(L[c]));
    if (L.attenuation) ['a', 'b', 'c'].forEach((name, i) => f.add(L.attenuation, String(i), 0, 4, 0.01).name(`attenuation ${name}`).onChange(() => edit('attenuation')(L.attenuation)));
    f.add(ui.lightsOn, String(k)).name('switched on').onChange(() => actions.switchLight(k, ui.lightsOn[k]));
    f.add({ remove: () => actions.removeLight(k) }, 'remove').name('remove this light');
    f.domElement.addEventListener('pointerdown', () => { if (store.state.view.selectedLight !== k) commitView({ selectedLight: k }, 'select'); });
    return f;
  }
  function rebuild() {
    lightFolders.forEach((f) => f.destroy());
    aimNotes.length = 0;
    lightFolders = model.scene.lights.map((_, k) => lightControls(k));
    addCtl.enable(model.scene.lights.length < MAX_LIGHTS);
  }
  // Each spot's aim: the menu, and its target under it.
  function showAims(state) {
    state.scene.lights.forEach((L, k) => {
      const n = aimNotes[k];
      if (L.type !== 'spot' || !n) return;
      ui.aims[k] = aimName(L);
      const target = L.aim === 'center' ? `the mesh's centre (${fmt(state.scene.transform.translate)})` : L.aim ? `(${fmt(L.aim)})` : null;
      showNote(n.text, target ? `Aimed at ${target}: its axis u follows as it moves.` : '');
      n.toProbe.hidden = !state.view.probe;
      n.note.hidden = n.text.hidden && n.toProbe.hidden;
    });
  }

  let structure = '';
  return {
    sync(state) {
      ui.lightsOn.length = 0;
      state.scene.lights.forEach((_, k) => { ui.lightsOn[k] = !state.view.lightsOff.includes(k); });
      const s = JSON.stringify([state.scene.lights.map((L) => L.type), state.scene.camera.projection.type]);
      if (s !== structure) { structure = s; rebuild(); }
      showAims(state);
    },
  };
}
