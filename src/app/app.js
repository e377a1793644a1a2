// The browser app, put together: one store (store.js) holding the scene and the view, and the
// views derived from it — the picture (picture.js), the captions under it, the URL, the lil-gui
// panel, the probe, the overlays, the generated GLSL, the plots, the status line — plus the input
// that turns pointers and keys into commits and the actions that load meshes, presets, files and
// links (actions.js). The WebGL context (context.js) may be lost and restored at any time; the
// state is not in it.
import { readScene, DEFAULT_SCENE } from '../scene/scene.js';
import { createStore } from './store.js';
import { VIEW_DEFAULTS, VIEW_LAYOUTS, withScenePitfalls } from './state.js';
import { messageShown } from './ui-state.js';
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
import { createProbeView } from './probe-view.js';
import { bindOverlayControls } from './overlay-controls.js';
import { keyActions } from './key-actions.js';
import { labHandle } from './lab-handle.js';
import { bindInput } from './input.js';
import { bindShortcuts } from './shortcuts.js';
import { layoutView, overlaysView, fillHelp, programView, plotsView, announcement } from './views.js';

// OBJ files under models/ (and those the textbook presets name) are bundled as text (no
// network request at run time).
const OBJ_FILES = import.meta.glob(['/models/*.obj', '/scenes/textbook/*.obj'], { query: '?raw', import: 'default' });
const objChoices = Object.keys(OBJ_FILES).map((p) => p.slice(1)).filter((p) => p.startsWith('models/')).sort();
const MESH_CHOICES = ['sphere', 'ellipsoid', 'torus', 'cube', 'teapot', 'teapot (Bézier patches)', 'bunny', ...objChoices];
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

/** The page of a browser without WebGL: the message says why, nothing else runs. */
function noWebGL() {
  $('mode-name').textContent = 'No WebGL';
  overlaysView({ ...VIEW_DEFAULTS, ...messageShown('This browser has no WebGL', new Error('The shading lab draws with WebGL 1. Enable hardware acceleration (or WebGL) in the browser settings, or try another browser.')) });
  $('message-close').addEventListener('click', () => { $('message').hidden = true; });
}

/** The state: from the link when it holds one (a bad link says why and falls back). */
function initialState() {
  let link = null, message = null;
  try {
    link = stateFromHash(location.hash);
  } catch (err) {
    message = messageShown('This link holds a scene that cannot be read', err).message;
  }
  const scene = link?.scene ?? readScene(structuredClone(DEFAULT_SCENE), { source: 'default scene' });
  return withScenePitfalls(scene, { ...structuredClone(VIEW_DEFAULTS), ...(link?.view ?? {}), panelOpen: !NARROW.matches, message });
}

/** The views that are cheap and follow every commit at once. */
function followCommits({ store, overlays, refreshText }) {
  let lastSaid = '';
  store.subscribe((state, previous) => {
    const moveFocus = overlays.helpFocus(state, previous);
    layoutView(state);
    moveFocus();
    plotsView(state);
    refreshText();
    const said = announcement(state, previous);
    if (said && said !== lastSaid) { lastSaid = said; $('status').textContent = said; }
  });
  layoutView(store.state);
  plotsView(store.state);
}

/** Files opened or dropped anywhere on the page. */
function bindFiles({ files, actions }) {
  for (const input of Object.values(files)) input.addEventListener('change', (e) => { actions.openFile(e.target.files[0]); e.target.value = ''; });
  window.addEventListener('dragover', (e) => { e.preventDefault(); });
  window.addEventListener('drop', (e) => { e.preventDefault(); actions.openFile(e.dataTransfer?.files?.[0]); });
}

function start() {
  const canvas = $('view');
  const glc = createGL(canvas, { onRestored: () => picture.request() });
  if (!glc) { noWebGL(); return null; }
  const { scene, view } = initialState();
  const store = createStore({ scene, view });
  const overlays = bindOverlayControls({ store, canvas, $ });
  const meshes = createMeshes({ readText });

  // The picture's own message: shown while drawing fails, taken back (only if it is still the
  // picture's, which the state says) once a frame draws.
  const onError = (title, err) => (title ? overlays.showMessage(title, err, 'picture') : overlays.hideMessage('picture'));
  let frameInfo = null;
  const difference = createDifference({ onResult: () => { picture.paintHeat(); refreshText(); }, onProgress: () => refreshText(), onStale: () => picture.request() });
  const picture = createPicture({
    store, glc, meshes, difference, canvas, heatCanvas: $('heat'), overlayCanvas: $('overlay'), onError,
    onFrame: (info) => { frameInfo = info; refreshText(); probe.refresh(); programView(store.state, glc.renderer); },
    onResize: (size) => probe.keepOnPoint(size),
  });
  const probe = createProbeView({ store, meshes, picture, box: $('probe'), text: $('probe-text') });
  const captions = createCaptionsView();
  function refreshText() { captions.update(store.state, { difference, frame: frameInfo, meshes, wireframeDrawn: picture.wireframeDrawn }); }

  const files = { obj: $('file'), scene: $('scene-file') };
  let panel = null;
  const actions = createActions({ store, meshes, glc, picture, showMessage: overlays.showMessage, hideMessage: overlays.hideMessage, getPanel: () => panel, userFiles, files });
  panel = createPanel({ store, host: $('gui-host'), actions, meshChoices: MESH_CHOICES });
  createExplainer({ store, glc, meshes, onEffects: (e, size) => panel.setPitfallEffects(e, size) });
  createUrlView({ store, onLink: (hash) => actions.applyLink(hash) });
  fillHelp();
  followCommits({ store, overlays, refreshText });
  bindFiles({ files, actions });

  bindInput({
    canvas, store, meshes,
    panesCount: () => (store.state.view.difference === 'off' ? VIEW_LAYOUTS[store.state.view.layout].length : 1),
    onProbe: (p) => probe.open(p),
    onLimit: (limit) => overlays.notice(limit === 'near' ? 'Closest zoom: the eye is just outside the mesh.' : 'Farthest zoom: 20 times the mesh\'s radius.'),
  });
  bindShortcuts(window, keyActions({ store, actions, narrow: () => NARROW.matches }));
  window.addEventListener('resize', () => picture.request());
  document.addEventListener('visibilitychange', () => { if (!document.hidden) picture.request(); });

  const ready = actions.changeMesh(scene.mesh, { frame: false });
  return labHandle({ store, glc, canvas, meshes, picture, difference, actions, probe, ready });
}

window.lab = start();
