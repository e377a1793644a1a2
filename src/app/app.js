// The browser app, put together: one store (store.js) holding the scene and the view, and the
// views derived from it — the picture (picture.js), the captions under it, the URL, the lil-gui
// panel, the probe, the generated GLSL, the plots, the status line — plus the input that turns
// pointers and keys into commits (input.js, shortcuts.js) and the actions that load meshes,
// presets, files and links (actions.js). The WebGL context and what lives in it (context.js)
// may be lost and restored at any time; the state is not in it.
import { readScene, DEFAULT_SCENE } from '../scene/scene.js';
import { SHADER_FILES } from '../gpu/shaders.js';
import { readImage } from '../gpu/pixels.js';
import { createStore } from './store.js';
import { VIEW_DEFAULTS, VIEW_LAYOUTS, WIREFRAMES, panes as panesOf, withScenePitfalls, modeChange, specularChange } from './state.js';
import { stateFromHash } from './url-state.js';
import { createMeshes } from './meshes.js';
import { createGL } from './context.js';
import { createPicture } from './picture.js';
import { createDifference } from './difference.js';
import { createCaptionsView } from './captions-view.js';
import { createPanel } from './panel.js';
import { createUrlView } from './url-view.js';
import { createExplainer } from './explain.js';
import { createActions } from './actions.js';
import { bindInput } from './input.js';
import { bindShortcuts } from './shortcuts.js';
import { layoutView, fillHelp, probeOf, probeAnchor, probeRayPoint, probeText, programView, plotsView, announcement } from './views.js';

// OBJ files under models/ (and those the textbook presets name) are bundled as text (no
// network request at run time).
const OBJ_FILES = import.meta.glob(['/models/*.obj', '/scenes/textbook/*.obj'], { query: '?raw', import: 'default' });
const objChoices = Object.keys(OBJ_FILES).map((p) => p.slice(1)).filter((p) => p.startsWith('models/')).sort();
// Files the user opened or dropped, by name (their text stays in memory, nowhere else).
const userFiles = new Map();
const readText = async (p) => {
  if (userFiles.has(p)) return userFiles.get(p);
  const load = OBJ_FILES[`/${p.replace(/^\.?\//, '')}`];
  if (!load) throw new Error(`${p}: no such model (the app has: ${[...objChoices, ...userFiles.keys()].join(', ') || 'none'}; open the file first)`);
  return load();
};

const $ = (id) => document.getElementById(id);
const NARROW = window.matchMedia('(max-width: 720px)');

// One message at a time, with the name of what showed it: whatever succeeds later takes back
// only its own message (a mesh that loads hides "Cannot load", never a bad link's error).
let messageFrom = null;
function showMessage(title, err, from = null) {
  $('message-title').textContent = title;
  $('message-text').textContent = err ? (err.message ?? String(err)) : '';
  $('message').hidden = false;
  messageFrom = from;
}
/** Hide the message: any message (the user dismissed it), or only one that `from` showed. */
function hideMessage(from) {
  if (from !== undefined && from !== messageFrom) return;
  $('message').hidden = true;
  messageFrom = null;
}
$('message-close').addEventListener('click', () => hideMessage());

function start() {
  const canvas = $('view');
  const glc = createGL(canvas, { onRestored: () => restored() });
  if (!glc) {
    $('mode-name').textContent = 'No WebGL';
    showMessage('This browser has no WebGL', new Error('The shading lab draws with WebGL 1. Enable hardware acceleration (or WebGL) in the browser settings, or try another browser.'));
    return null;
  }

  // The state: from the link when it holds one (a bad link says why and falls back).
  let link = null;
  try {
    link = stateFromHash(location.hash);
  } catch (err) {
    showMessage('This link holds a scene that cannot be read', err);
  }
  const scene = link?.scene ?? readScene(structuredClone(DEFAULT_SCENE), { source: 'default scene' });
  const store = createStore(withScenePitfalls(scene, { ...structuredClone(VIEW_DEFAULTS), ...(link?.view ?? {}), panelOpen: !NARROW.matches }));

  const meshes = createMeshes({ readText });
  let errorShown = false;
  const onError = (title, err) => {
    if (title) { errorShown = true; showMessage(title, err, 'picture'); } else if (errorShown) { errorShown = false; hideMessage('picture'); }
  };
  let frameInfo = null;
  const difference = createDifference({ onResult: () => { picture.paintHeat(); refreshText(); }, onProgress: () => refreshText(), onStale: () => picture.request() });
  const picture = createPicture({
    store, glc, meshes, difference, canvas, heatCanvas: $('heat'), overlayCanvas: $('overlay'), onError,
    onFrame: (info) => { frameInfo = info; refreshText(); refreshProbe(); programView(store.state, glc.renderer); },
    onResize: (size) => keepProbeOnPoint(size),
  });
  const captions = createCaptionsView({ store });
  function refreshText() { captions.update(store.state, { difference, frame: frameInfo, meshes, wireframeDrawn: picture.wireframeDrawn }); }

  let probeResult = null;
  // The surface point the probe last read (beside the mesh, a point on its ray), and under what
  // it was read: when only the canvas's size changed since (the tap opened the controls, the
  // window was resized), the probe moves to where that point is now instead of reading
  // whatever now lies under its old (u, v).
  let probeAnchorAt = null;
  const anchorKey = (st, size) => JSON.stringify([st.view.probe, st.view.layout, st.view.difference, st.scene.camera, size.width, size.height]);
  function keepProbeOnPoint(size) {
    const st = store.state, a = probeAnchorAt;
    if (!st.view.probe || !a?.point) return;
    if (anchorKey(st, a.size) !== a.key) return; // the probe, camera or layout changed too: it reads its pixel
    const moved = probeAnchor(st, size, st.view.probe.pane, a.point);
    if (moved) store.commit({ view: { probe: moved } }, { source: 'probe' });
  }
  function refreshProbe() {
    const st = store.state;
    $('probe').hidden = !st.view.probe;
    if (!st.view.probe) { probeResult = null; probeAnchorAt = null; return; }
    try {
      const size = picture.size;
      const p = probeOf(st, meshes.current, size);
      probeResult = p?.result ?? null;
      probeAnchorAt = { key: anchorKey(st, size), size, point: probeResult?.point ?? probeRayPoint(st, size) };
      $('probe-text').textContent = st.view.difference !== 'off' ? 'The probe reads the shaded picture: switch the difference map off to probe.' : probeText(st, p);
    } catch (err) {
      $('probe-text').textContent = `The probe failed here: ${err.message}`;
    }
  }
  /**
   * A tap or click probes: read the point under it at the picture's present size first, then
   * open the controls where the numbers are (the picture may shrink; the probe follows its point).
   */
  function openProbe(probe) {
    store.commit({ view: { probe } }, { source: 'probe' });
    refreshProbe();
    if (!store.state.view.panelOpen) store.commit({ view: { panelOpen: true } }, { source: 'probe' });
    $('probe').scrollTop = 0;
  }
  $('probe-close').addEventListener('click', () => store.commit({ view: { probe: null } }));
  // The whole formulas: a click on a caption (or Enter on it), the Formulas button; they are in
  // the panel, which opens for them.
  const toggleFormulas = () => {
    const on = !store.state.view.formulas;
    store.commit({ view: on ? { formulas: true, panelOpen: true } : { formulas: false } });
    if (on) $('formulas').scrollIntoView({ block: 'nearest' });
  };
  $('captions').addEventListener('click', (e) => { if (e.target.closest('.pane-caption')) toggleFormulas(); });
  $('captions').addEventListener('keydown', (e) => {
    if ((e.key === 'Enter' || e.key === ' ') && e.target.closest('.pane-caption')) { e.preventDefault(); toggleFormulas(); }
  });
  $('formulas-toggle').addEventListener('click', toggleFormulas);
  $('formulas-close').addEventListener('click', () => store.commit({ view: { formulas: false } }));
  // What only the status region said (zoom limits), shown for a moment beside the stats too.
  let noticeTimer = 0;
  function notice(text) {
    $('status').textContent = text;
    $('notice').textContent = text;
    $('notice').hidden = false;
    clearTimeout(noticeTimer);
    noticeTimer = setTimeout(() => { $('notice').hidden = true; }, 2500);
  }
  $('auto-close').addEventListener('click', () => { $('auto-result').hidden = true; });
  $('help-close').addEventListener('click', () => store.commit({ view: { help: false } }));
  $('panel-toggle').addEventListener('click', () => store.commit({ view: { panelOpen: !store.state.view.panelOpen } }));
  $('chrome-hint').addEventListener('click', () => store.commit({ view: { chrome: true } }));

  const files = { obj: $('file'), scene: $('scene-file') };
  let panel = null;
  const actions = createActions({ store, meshes, glc, picture, showMessage, hideMessage, getPanel: () => panel, userFiles, files });
  panel = createPanel({ store, host: $('gui-host'), actions, meshChoices: ['sphere', 'ellipsoid', 'torus', 'cube', 'teapot', 'teapot (Bézier patches)', 'bunny', ...objChoices] });
  createExplainer({ store, glc, meshes, onEffects: (e, size) => panel.setPitfallEffects(e, size) });
  createUrlView({ store, onLink: (hash) => actions.applyLink(hash) });
  fillHelp();

  // The views that are cheap and follow every commit at once.
  let lastSaid = '';
  let lastMap = store.state.view.difference !== 'off' ? store.state.view.difference : 'Gouraud vs Phong'; // what d switches on
  // The ? list takes the focus when it opens (its rows scroll with the keys) and gives it back
  // where it was when it closes, unless the user has put it elsewhere meanwhile.
  let focusBeforeHelp = null;
  store.subscribe((state, previous) => {
    if (state.view.difference !== 'off') lastMap = state.view.difference;
    const helpHadFocus = $('help').contains(document.activeElement);
    layoutView(state);
    if (previous && state.view.help !== previous.view.help) {
      if (state.view.help) {
        focusBeforeHelp = document.activeElement;
        $('help').focus();
      } else {
        if (helpHadFocus || document.activeElement === document.body) (focusBeforeHelp?.isConnected ? focusBeforeHelp : canvas).focus();
        focusBeforeHelp = null;
      }
    }
    plotsView(state);
    refreshText();
    $('probe').hidden = !state.view.probe; // its numbers follow with the next frame
    const said = announcement(state, previous);
    if (said && said !== lastSaid) { lastSaid = said; $('status').textContent = said; }
  });
  layoutView(store.state);
  plotsView(store.state);

  for (const input of Object.values(files)) input.addEventListener('change', (e) => { actions.openFile(e.target.files[0]); e.target.value = ''; });
  window.addEventListener('dragover', (e) => { e.preventDefault(); });
  window.addEventListener('drop', (e) => { e.preventDefault(); actions.openFile(e.dataTransfer?.files?.[0]); });

  bindInput({
    canvas, store, meshes,
    panesCount: () => (store.state.view.difference === 'off' ? VIEW_LAYOUTS[store.state.view.layout].length : 1),
    onProbe: (probe) => openProbe(probe),
    onLimit: (limit) => notice(limit === 'near' ? 'Closest zoom: the eye is just outside the mesh.' : 'Farthest zoom: 20 times the mesh\'s radius.'),
  });
  const toggle = (key) => () => store.commit({ view: { [key]: !store.state.view[key] } });
  bindShortcuts(window, {
    mode: (m) => store.commit(modeChange(store.state, m)),
    toggleSpecular: () => store.commit(specularChange(store.state, store.state.scene.material.specular === 'phong' ? 'blinn-phong' : 'phong')),
    cycleLayout: () => { const keys = Object.keys(VIEW_LAYOUTS); store.commit({ view: { layout: keys[(keys.indexOf(store.state.view.layout) + 1) % keys.length] } }); },
    toggleDifference: () => store.commit({ view: { difference: store.state.view.difference === 'off' ? lastMap : 'off' } }),
    toggleMarkers: toggle('markers'),
    cycleWireframe: () => store.commit({ view: { wireframe: WIREFRAMES[(WIREFRAMES.indexOf(store.state.view.wireframe) + 1) % WIREFRAMES.length] } }),
    toggleGlsl: toggle('glsl'),
    togglePanel: toggle('panelOpen'),
    toggleChrome: toggle('chrome'),
    resetCamera: () => actions.resetCamera(),
    screenshot: () => actions.screenshot(),
    help: toggle('help'),
    // The topmost overlay first: help, an error, picture-only mode, the probe, the formulas, Auto's table, the drawer.
    escape() {
      const v = store.state.view;
      if (v.help) { store.commit({ view: { help: false } }); return true; }
      if (!$('message').hidden) { hideMessage(); return true; }
      if (!v.chrome) { store.commit({ view: { chrome: true } }); return true; }
      if (v.probe) { store.commit({ view: { probe: null } }); return true; }
      if (v.formulas) { store.commit({ view: { formulas: false } }); return true; }
      if (!$('auto-result').hidden) { $('auto-result').hidden = true; return true; }
      if (v.panelOpen && NARROW.matches) { store.commit({ view: { panelOpen: false } }); return true; }
      return false;
    },
  });
  window.addEventListener('resize', () => picture.request());
  document.addEventListener('visibilitychange', () => { if (!document.hidden) picture.request(); });

  function restored() {
    picture.request();
  }

  const ready = actions.changeMesh(scene.mesh, { frame: false });

  // A handle for the console and for the end-to-end tests. Every getter reads the live state,
  // renderer and context, so the handle stays valid across a lost context.
  return {
    get scene() { return store.state.scene; },
    get view() { return store.state.view; },
    get state() { return store.state; },
    commit: (change, meta) => store.commit(change, meta),
    get renderer() { return glc.renderer; },
    ready,
    requestRender: () => picture.request(),
    renderNow: () => picture.now(),
    setMesh: (spec) => actions.changeMesh(spec, { frame: false }),
    changeMesh: (spec, opts) => actions.changeMesh(spec, opts),
    /** Replace the whole scene (JSON text or object); the link's view part stays. */
    loadScene: (input) => actions.applyScene(readScene(input, { source: 'scene' }), store.state.view),
    loadPreset: (id, opts) => actions.loadPreset(id, opts),
    /** Replace one shader file (an edit): a compile error is shown and the last good program keeps drawing. */
    setShaderFile(name, text) { glc.setShaderFiles({ ...glc.renderer.files, [name]: text }); picture.request(); },
    resetShaders() { glc.setShaderFiles(SHADER_FILES); picture.request(); },
    saveScreenshot: () => actions.screenshot(),
    sceneFileText: () => actions.sceneFileText(),
    openSceneText: (text, name = 'scene.json') => actions.openSceneText(text, name),
    /** Fix the drawing buffer at width x height CSS pixels (null: follow the window). */
    setSize(width, height) { picture.setSize(width, height); },
    /** Draw and read the canvas back: { width, height, data } with row 0 at the top. */
    snapshot: () => picture.snapshot(),
    /** The difference map on screen: { image, max, mean, differing, scale, what }, or null. */
    get heat() { return difference.heat; },
    /** How many answers the difference worker has sent back so far (stale ones too). */
    get differenceAnswers() { return difference.answers; },
    get probe() { return probeResult; },
    get lastFrameMs() { return picture.lastFrameMs; },
    /** The probe at a point of the canvas (client coordinates), as a click would show it. */
    probeAt(clientX, clientY) {
      const r = canvas.getBoundingClientRect();
      const n = store.state.view.difference === 'off' ? panesOf(store.state).length : 1;
      const x = clientX - r.left;
      const k = Math.min(n - 1, Math.floor((x / r.width) * n));
      const w = r.width / n;
      openProbe({ pane: k, u: (x - k * w) / w, v: (clientY - r.top) / r.height });
      picture.now();
      return probeResult;
    },
    openFile: (file) => actions.openFile(file),
    get meshNote() { return meshes.current?.notes.join('; ') ?? ''; },
    /** The CPU mesh on screen: { positions, cells, normals, faceNormals, closed, bounds, ... }. */
    get mesh() { return meshes.current; },
    runAuto: () => actions.runAuto(),
    /** Resolves when the mesh loads, the difference map and the frame asked for so far are done. */
    async settled() {
      await actions.settled();
      await new Promise((r) => requestAnimationFrame(() => r()));
      await difference.settled();
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r())));
    },
    readImage: () => readImage(glc.gl),
  };
}

window.lab = start();
