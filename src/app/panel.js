// The lil-gui panel, a view of the state like any other: its controls are bound to a mutable
// mirror of the state (`model`), every edit is a commit, and every commit (from anywhere: keys,
// orbit, Back) is copied back into the mirror and shown. Folders whose shape depends on the
// state (the lights, the mesh's parameters) are rebuilt when that shape changes.
import GUI from 'lil-gui';
import { SHADING_MODES, LIGHT_TYPES, SPECULAR_MODELS, WEIGHTINGS } from '../scene/scene.js';
import { MAX_LIGHTS, PITFALL_NAMES } from '../shading/program-features.js';
import { ELLIPSOID_RADII } from '../mesh/ellipsoid.js';
import { VIEW_LAYOUTS, DIFFERENCES, DIFFERENCE_PAIRS, WIREFRAMES, NORMAL_LINES, modeChange, specularChange, layoutFixesMode, layoutFixesSpecular, moveLight } from './state.js';
import { PRESETS, PITFALL_EXPLANATIONS, PITFALL_LABELS } from './presets.js';
import { pitfallNote } from './pitfall-notes.js';

const isObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

// Copy `source` into `target` keeping every object and array `target` already has (lil-gui's
// controllers hold references to them).
function assignInto(target, source) {
  for (const key of Object.keys(target)) if (!(key in source)) delete target[key];
  for (const key of Object.keys(source)) {
    const s = source[key], t = target[key];
    if (isObject(s) && isObject(t)) assignInto(t, s);
    else if (Array.isArray(s) && Array.isArray(t) && s.length === t.length) assignArray(t, s);
    else target[key] = s && typeof s === 'object' ? structuredClone(s) : s;
  }
}

function assignArray(t, s) {
  s.forEach((x, k) => {
    if (isObject(x) && isObject(t[k])) assignInto(t[k], x);
    else if (Array.isArray(x) && Array.isArray(t[k]) && x.length === t[k].length) assignArray(t[k], x);
    else t[k] = x && typeof x === 'object' ? structuredClone(x) : x;
  });
}

const meshName = (spec) => (spec.obj ?? (spec.shape === 'teapot' && spec.tessellation ? 'teapot (Bézier patches)' : spec.shape));
const NO_PRESET = '(choose a scene)';

// Where a spot points: along its own axis, or at a target it keeps as it moves (scene.js aim).
const AIMS = Object.freeze({ none: 'its own axis (u)', center: 'the mesh\'s centre', point: 'the probed point' });
const aimName = (L) => (L.aim === undefined ? AIMS.none : L.aim === 'center' ? AIMS.center : AIMS.point);
const fmt = (v) => v.map((x) => Number(x.toFixed(3))).join(', ');

export function createPanel({ store, host, actions, meshChoices }) {
  const model = { scene: structuredClone(store.state.scene), view: structuredClone(store.state.view) };
  const ui = { preset: NO_PRESET, mesh: '', segments: 32, rings: 16, tessellation: 8, hardEdges: false, creaseAngle: 30, newLightType: 'point', lightsOn: [], aims: [] };
  let shownPreset = null; // the preset whose note is shown, while the scene is still it
  const choices = [...meshChoices];
  const gui = new GUI({ container: host, title: 'Shading lab' });
  const commitScene = (patch, source) => store.commit({ scene: patch }, { source: `panel:${source}` });
  const commitView = (patch, source) => store.commit({ view: patch }, { source: `panel:${source}` });
  const pitfallNotes = {};
  let lightsFolder, lightFolders = [], addCtl, structure = '';

  // ---- Scenes: presets that teach one thing each, and scene files.
  const scenes = gui.addFolder('Scenes');
  scenes.add(ui, 'preset', [NO_PRESET, ...PRESETS.map((p) => p.name)]).name('scene').onChange((name) => {
    const p = PRESETS.find((x) => x.name === name);
    if (p) actions.loadPreset(p.id);
  });
  const teaches = document.createElement('p');
  teaches.className = 'lil-note';
  teaches.id = 'preset-note';
  scenes.$children.append(teaches);
  scenes.add({ open: () => actions.pickSceneFile() }, 'open').name('open scene file…');
  scenes.add({ save: () => actions.saveSceneFile() }, 'save').name('save scene file');

  // ---- Mesh
  const meshFolder = gui.addFolder('Mesh');
  let meshCtl = meshFolder.add(ui, 'mesh', choices).name('mesh');
  const segCtl = meshFolder.add(ui, 'segments', 3, 256, 1).name('segments');
  const ringCtl = meshFolder.add(ui, 'rings', 2, 128, 1).name('rings');
  const tessCtl = meshFolder.add(ui, 'tessellation', 1, 32, 1).name('patch tessellation');
  const showShapeControls = () => {
    const rings = ['sphere', 'ellipsoid'].includes(ui.mesh);
    segCtl.show(rings || ui.mesh === 'torus');
    ringCtl.show(rings);
    tessCtl.show(ui.mesh === 'teapot (Bézier patches)');
  };
  const meshSpec = () => {
    const m = ui.mesh;
    if (m === 'sphere') return { shape: 'sphere', segments: ui.segments, rings: ui.rings, radius: 1, fit: false };
    if (m === 'ellipsoid') return { shape: 'ellipsoid', radii: [...ELLIPSOID_RADII], segments: ui.segments, rings: ui.rings, fit: false };
    if (m === 'torus') return { shape: 'torus', radius: 1, tube: 0.25, segments: ui.segments, sides: Math.max(3, Math.round(ui.segments / 2)), fit: false };
    if (m === 'teapot (Bézier patches)') return { shape: 'teapot', tessellation: ui.tessellation, fit: true };
    if (m.endsWith('.obj')) return { obj: m, fit: true };
    return { shape: m, fit: m === 'teapot' || m === 'bunny' };
  };
  // A new shape is framed by the camera; new parameters of the same shape keep the view.
  const requestMesh = (frame) => { showShapeControls(); actions.changeMesh(meshSpec(), { frame }); };
  meshCtl.onChange(() => requestMesh(true));
  segCtl.onFinishChange(() => requestMesh(false));
  ringCtl.onFinishChange(() => requestMesh(false));
  tessCtl.onFinishChange(() => requestMesh(false));
  meshFolder.add({ open: () => actions.pickObjFile() }, 'open').name('open an OBJ file… (or drop one)');
  meshFolder.add(model.scene.normals, 'weighting', WEIGHTINGS).name('vertex normal weights').onChange((v) => commitScene({ normals: { weighting: v } }, 'weighting'));
  const hardCtl = meshFolder.add(ui, 'hardEdges').name('hard edges (crease)');
  const creaseCtl = meshFolder.add(ui, 'creaseAngle', 1, 179, 1).name('crease angle (deg)');
  const applyCrease = () => commitScene({ normals: { creaseAngle: ui.hardEdges ? ui.creaseAngle : null } }, 'crease');
  hardCtl.onChange(applyCrease);
  creaseCtl.onFinishChange(applyCrease);
  meshFolder.add(model.view, 'normalLines', NORMAL_LINES).name('draw normals').onChange((v) => commitView({ normalLines: v }, 'normalLines'));
  meshFolder.add(model.view, 'wireframe', WIREFRAMES).name('wireframe').onChange((v) => commitView({ wireframe: v }, 'wireframe'));

  // A mode asked for is drawn: in a split of fixed modes (or a map between two) the choice
  // opens the single view (state.js modeChange), and the note under the menu says so first.
  const shadingCtl = gui.add(model.scene, 'shading', SHADING_MODES).name('shading').onChange((v) => store.commit(modeChange(store.state, v), { source: 'panel:shading' }));
  const shadingNote = document.createElement('p');
  shadingNote.className = 'lil-note';
  shadingNote.id = 'shading-note';
  shadingCtl.domElement.after(shadingNote);

  // ---- Transform: a non-uniform scale is what makes M^-T differ from M.
  const tf = gui.addFolder('Transform');
  ['x', 'y', 'z'].forEach((axis, i) => tf.add(model.scene.transform.scale, String(i), 0.1, 3, 0.01).name(`scale.${axis}`).onChange(() => commitScene({ transform: { scale: [...model.scene.transform.scale] } }, 'scale')));
  ['x', 'y', 'z'].forEach((axis, i) => tf.add(model.scene.transform.rotate, String(i), -180, 180, 1).name(`rotate.${axis} (deg)`).onChange(() => commitScene({ transform: { rotate: [...model.scene.transform.rotate] } }, 'rotate')));
  tf.close();

  // ---- Material
  const mat = gui.addFolder('Material');
  const M = model.scene.material;
  mat.addColor(M, 'ka').name('ka (ambient)').onChange(() => commitScene({ material: { ka: [...M.ka] } }, 'ka'));
  mat.addColor(M, 'kd').name('kd (diffuse)').onChange(() => commitScene({ material: { kd: [...M.kd] } }, 'kd'));
  mat.addColor(M, 'ks').name('ks (specular)').onChange(() => commitScene({ material: { ks: [...M.ks] } }, 'ks'));
  mat.add(M, 'alpha', 0.5, 1024, 0.5).name('α (shininess)').onChange((v) => commitScene({ material: { alpha: v } }, 'alpha'));
  const specularCtl = mat.add(M, 'specular', SPECULAR_MODELS).name('specular model').onChange((v) => store.commit(specularChange(store.state, v), { source: 'panel:specular' }));
  const specularNote = document.createElement('p');
  specularNote.className = 'lil-note';
  specularNote.id = 'specular-note';
  specularCtl.domElement.after(specularNote);
  // Blinn-Phong's n.h falls off about half as fast as Phong's r.v: 4α gives a similar highlight.
  mat.add({ x4: () => commitScene({ material: { alpha: Math.min(1024, store.state.scene.material.alpha * 4) } }, 'x4') }, 'x4').name('α × 4 (Phong α → Blinn-Phong)');
  mat.add({ d4: () => commitScene({ material: { alpha: Math.max(0.5, store.state.scene.material.alpha / 4) } }, 'd4') }, 'd4').name('α ÷ 4 (Blinn-Phong → Phong α)');

  // ---- Lights
  lightsFolder = gui.addFolder('Lights');
  lightsFolder.add(ui, 'newLightType', LIGHT_TYPES).name('new light type');
  addCtl = lightsFolder.add({ add: () => actions.addLight(ui.newLightType) }, 'add').name('add light');

  // An aimed spot moved from here turns to keep its aim (state.js moveLight); its axis set by
  // hand is its own again (the aim goes).
  function vectorControls(folder, k, field, label, min, max) {
    const vec = model.scene.lights[k][field];
    ['x', 'y', 'z'].forEach((axis, i) => folder.add(vec, String(i), min, max, 0.01).name(`${label}.${axis}`).onChange(() => {
      const source = { source: `panel:light${k}.${field}` };
      if (field === 'position') store.commit(moveLight(k, vec), source);
      else store.commit((d) => { d.scene.lights[k][field] = [...vec]; delete d.scene.lights[k].aim; d.view.selectedLight = k; }, source);
    }));
  }
  // A spot's aim: a menu, and under it what it is aimed at and a button that aims it at the
  // point the probe reads (a click or tap on the surface), shown while the probe is open.
  const aimNotes = [];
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
      note(text, 'No surface under the probe: click or tap the surface first, then aim.');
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
    const f = lightsFolder.addFolder(`${k + 1}: ${L.type}`);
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
  function rebuildLights() {
    lightFolders.forEach((f) => f.destroy());
    aimNotes.length = 0;
    lightFolders = model.scene.lights.map((_, k) => lightControls(k));
    addCtl.enable(model.scene.lights.length < MAX_LIGHTS);
  }

  // ---- Camera
  const cam = gui.addFolder('Camera');
  const C = model.scene.camera;
  ['x', 'y', 'z'].forEach((axis, i) => cam.add(C.eye, String(i), -20, 20, 0.01).name(`eye.${axis}`).onChange(() => commitScene({ camera: { eye: [...C.eye] } }, 'eye')));
  ['x', 'y', 'z'].forEach((axis, i) => cam.add(C.at, String(i), -5, 5, 0.01).name(`at.${axis}`).onChange(() => commitScene({ camera: { at: [...C.at] } }, 'at')));
  const fovCtl = cam.add(C.projection, 'fovy', 5, 150, 1).name('fovy (degrees)').onChange((v) => commitScene({ camera: { projection: { fovy: v } } }, 'fovy'));
  cam.add({ reset: () => actions.resetCamera() }, 'reset').name('reset camera');
  cam.close();

  // ---- View
  const V = model.view;
  const viewFolder = gui.addFolder('View');
  viewFolder.add(V, 'layout', Object.keys(VIEW_LAYOUTS)).name('views').onChange((v) => commitView({ layout: v }, 'layout'));
  viewFolder.add(V, 'difference', DIFFERENCES).name('difference map').onChange((v) => commitView({ difference: v }, 'difference'));
  viewFolder.add(V, 'markers').name('light markers').onChange((v) => commitView({ markers: v }, 'markers'));
  viewFolder.add(V, 'glsl').name('show generated GLSL').onChange((v) => commitView({ glsl: v }, 'glsl'));
  viewFolder.add(V, 'plots').name('falloff plots').onChange((v) => commitView({ plots: v }, 'plots'));
  // The plots fold away from where they are (on a phone they took 152 px of the 407 px sheet).
  const plotsToggle = document.createElement('button');
  plotsToggle.type = 'button';
  plotsToggle.id = 'plots-toggle';
  plotsToggle.setAttribute('aria-controls', 'plots');
  plotsToggle.addEventListener('click', () => commitView({ plots: !store.state.view.plots }, 'plots'));
  document.getElementById('plots')?.before(plotsToggle);
  viewFolder.addColor(model.scene, 'background').name('background').onChange(() => commitScene({ background: [...model.scene.background] }, 'background'));
  viewFolder.add({ save: () => actions.screenshot() }, 'save').name('save PNG (s)');
  viewFolder.add({ help: () => commitView({ help: !store.state.view.help }, 'help') }, 'help').name('keyboard shortcuts (?)');
  viewFolder.add({ hide: () => commitView({ chrome: false }, 'chrome') }, 'hide').name('picture only, for projecting (f)');

  // ---- Auto: the cheapest mode (and, for a sphere, tessellation) within an error budget, measured.
  const auto = gui.addFolder('Auto');
  auto.add(V, 'budget', 0.5, 20, 0.5).name('error budget (/255, p99)').onChange((v) => commitView({ budget: v }, 'budget'));
  auto.add({ choose: () => actions.runAuto() }, 'choose').name('choose the cheapest');
  auto.close();

  // ---- Pitfalls: the lecture's warnings, switched on to see what they do. Each says what it
  // breaks; when it changes no pixel of the current scene, the note says so and offers a scene
  // where it does.
  const pit = gui.addFolder('Pitfalls');
  for (const name of PITFALL_NAMES) {
    const c = pit.add(V.pitfalls, name).name(PITFALL_LABELS[name]).onChange((v) => commitView({ pitfalls: { [name]: v } }, `pitfall.${name}`));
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
      const o = pitfallNote(name, store.state, pitfallNotes[name].effect).offer;
      if (o.preset) actions.loadPreset(o.preset, { pitfalls: { [name]: true } }); else store.commit(o.change);
    });
    offer.textContent = pitfallNote(name, store.state).offer.label;
    note.append(text, none, offer);
    c.domElement.after(note);
    pitfallNotes[name] = { note, none, offer, effect: undefined };
  }
  pit.close();

  function structureOf(state) {
    return JSON.stringify([state.scene.lights.map((L) => L.type), state.scene.camera.projection.type]);
  }

  function sync(state) {
    assignInto(model.scene, structuredClone(state.scene));
    assignInto(model.view, structuredClone(state.view));
    const m = state.scene.mesh;
    ui.mesh = meshName(m);
    if (!choices.includes(ui.mesh)) { choices.push(ui.mesh); meshCtl = meshCtl.options(choices).name('mesh').onChange(() => requestMesh(true)); }
    if (m.segments) ui.segments = m.segments;
    if (m.rings) ui.rings = m.rings;
    if (m.tessellation) ui.tessellation = m.tessellation;
    ui.hardEdges = state.scene.normals.creaseAngle !== null;
    if (ui.hardEdges) ui.creaseAngle = state.scene.normals.creaseAngle;
    ui.lightsOn.length = 0;
    state.scene.lights.forEach((_, k) => { ui.lightsOn[k] = !state.view.lightsOff.includes(k); });
    plotsToggle.textContent = state.view.plots ? '▾ Falloff plots (hide)' : '▸ Falloff plots (show)';
    plotsToggle.setAttribute('aria-expanded', String(state.view.plots));
    if (shownPreset && !actions.isPreset(shownPreset)) showPreset(null);
    creaseCtl.enable(ui.hardEdges);
    fovCtl.show(state.scene.camera.projection.type === 'perspective');
    const { layout, difference } = state.view;
    note(shadingNote, layoutFixesMode(layout)
      ? `The ${layout} views each draw their own mode (this is the mode of the single view); choosing one shows it alone.`
      : DIFFERENCE_PAIRS[difference] ? `The ${difference} map compares two fixed modes; choosing one switches the map off and shows it.` : '');
    note(specularNote, layoutFixesSpecular(layout) ? `The ${layout} views each draw their own specular model; choosing one shows it alone.` : '');
    showShapeControls();
    const s = structureOf(state);
    if (s !== structure) { structure = s; rebuildLights(); }
    showAims(state);
    refreshDisplays();
  }

  // Each spot's aim: the menu, and its target under it.
  function showAims(state) {
    state.scene.lights.forEach((L, k) => {
      const n = aimNotes[k];
      if (L.type !== 'spot' || !n) return;
      ui.aims[k] = aimName(L);
      const target = L.aim === 'center' ? `the mesh's centre (${fmt(state.scene.transform.translate)})` : L.aim ? `(${fmt(L.aim)})` : null;
      note(n.text, target ? `Aimed at ${target}: its axis u follows as it moves.` : '');
      n.toProbe.hidden = !state.view.probe;
      n.note.hidden = n.text.hidden && n.toProbe.hidden;
    });
  }

  // A note's text, written only when it changes (an empty one is hidden).
  function note(el, text) {
    if (el.textContent !== text) el.textContent = text;
    el.hidden = !text;
  }

  // Show each controller's value when it changed since it was last shown: a commit (a drag, a
  // key) changes one or two values, and writing all ~100 controllers' inputs and sliders each
  // frame was 20 ms of the main thread (and reset a number half typed into another field).
  const shown = new WeakMap();
  function refreshDisplays() {
    for (const c of gui.controllersRecursive()) {
      const v = c.getValue();
      const key = v !== null && typeof v === 'object' ? JSON.stringify(v) : v;
      if (shown.has(c) && shown.get(c) === key) continue;
      shown.set(c, key);
      c.updateDisplay();
    }
  }

  // Copy the state into the panel once per animation frame at most (a drag commits faster).
  let scheduled = false;
  store.subscribe(() => {
    if (scheduled) return;
    scheduled = true;
    requestAnimationFrame(() => { scheduled = false; sync(store.state); });
  });
  function showPreset(preset) {
    shownPreset = preset;
    ui.preset = preset ? preset.name : NO_PRESET;
    teaches.textContent = preset ? preset.teaches : '';
    teaches.hidden = !preset;
    gui.controllersRecursive().forEach((c) => c.updateDisplay());
  }

  sync(store.state);

  return {
    gui,
    /** Show the preset's one-line lesson (or nothing); it goes when the scene stops being the preset. */
    setPresetNote: (preset) => showPreset(preset),
    /** effects: { pitfall: true (changes pixels) | false (changes none) | undefined (unknown, or off) }. */
    setPitfallEffects(effects, size = null) {
      for (const name of PITFALL_NAMES) {
        const n = pitfallNotes[name];
        const said = pitfallNote(name, store.state, effects[name], size);
        n.effect = effects[name];
        n.none.hidden = !said.text;
        n.offer.hidden = !said.text;
        n.note.dataset.effect = effects[name] === undefined ? '' : effects[name] ? 'changes' : 'none';
        if (said.text) n.none.textContent = said.text;
        n.offer.textContent = said.offer.label;
      }
    },
    /** Open the folder titled `title` (a preset, a message pointing at it). */
    openFolder(title) { gui.foldersRecursive().find((f) => f._title === title)?.open(); },
    refresh() { sync(store.state); },
  };
}
