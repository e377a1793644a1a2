// The browser app: a canvas, the shared renderer, a lil-gui panel and a mouse-driven look-at
// camera. Frames are drawn on demand (after any change), not continuously.
import { createRenderer } from '../renderer.js';
import { createOverlay } from '../overlay.js';
import { lightMarkers } from '../markers.js';
import { readScene, DEFAULT_SCENE } from '../scene.js';
import { loadMesh } from '../mesh/load.js';
import { orbit, zoom } from '../orbit.js';
import { buildPanel } from './panel.js';
import { fitCanvas } from './canvas.js';
import { MODE_CAPTIONS } from './captions.js';
import { plotAttenuation, plotSpot } from './plots.js';
import { readImage } from '../image.js';

// OBJ files under models/ are bundled as text (no network request at run time).
const OBJ_FILES = import.meta.glob('/models/*.obj', { query: '?raw', import: 'default' });
const objChoices = Object.keys(OBJ_FILES).map((p) => p.slice(1)).sort();
const readText = async (p) => {
  const load = OBJ_FILES[`/${p.replace(/^\.?\//, '')}`];
  if (!load) throw new Error(`${p}: no such model (the app has: ${objChoices.join(', ') || 'none'})`);
  return load();
};

const $ = (id) => document.getElementById(id);

function showMessage(title, err) {
  $('message-title').textContent = title;
  $('message-text').textContent = err ? (err.message ?? String(err)) : '';
  $('message').hidden = false;
}
function hideMessage() { $('message').hidden = true; }
$('message-close').addEventListener('click', hideMessage);

function start() {
  const canvas = $('view');
  const gl = canvas.getContext('webgl', { antialias: true, preserveDrawingBuffer: false });
  if (!gl) {
    $('mode-name').textContent = 'No WebGL';
    showMessage('This browser has no WebGL', new Error('The shading lab draws with WebGL 1. Enable hardware acceleration (or WebGL) in the browser settings, or try another browser.'));
    return null;
  }
  const renderer = createRenderer(gl);
  const overlay = createOverlay(gl);
  const scene = readScene(structuredClone(DEFAULT_SCENE), { source: 'default scene' });
  const view = { markers: true, compareSpecular: false, glsl: false, plots: true, selectedLight: 0 };
  const state = { size: { width: 1, height: 1 }, gpu: null, meshSpec: scene.mesh, fixedSize: null, pending: false, lastFrameMs: 0, shownProgram: null };

  function updateLightViews() {
    overlay.setMarkers(lightMarkers(scene.lights));
    const L = scene.lights[view.selectedLight] ?? scene.lights.find((l) => l.attenuation);
    const show = view.plots && L && (L.attenuation || L.type === 'spot');
    $('plots').hidden = !show;
    if (!show) return;
    const distance = L.position ? Math.hypot(...L.position.map((x, k) => x - scene.camera.at[k])) : null;
    $('plot-attenuation').hidden = !L.attenuation;
    if (L.attenuation) plotAttenuation($('plot-attenuation'), L.attenuation, { dMax: Math.max(4, Math.ceil((distance ?? 0) * 1.5)), distance });
    $('plot-spot').hidden = L.type !== 'spot';
    if (L.type === 'spot') plotSpot($('plot-spot'), L.exponent, L.cutoff);
  }

  function showProgram() {
    $('program').hidden = !view.glsl;
    if (!view.glsl) return;
    const current = renderer.programFor(scene.shading, scene);
    const all = renderer.programs();
    $('program-summary').textContent = `Generated program: ${scene.shading}, ${all.length} program${all.length === 1 ? '' : 's'} compiled so far`;
    if (state.shownProgram === current.key && $('program-list').childElementCount === all.length) return;
    state.shownProgram = current.key;
    const list = $('program-list');
    list.replaceChildren(...all.map((p) => {
      const row = document.createElement('div');
      row.textContent = `${p.key === current.key ? '▶ ' : ''}${p.key.replace('|', ': ')} — compile ${p.compileMs.toFixed(1)} ms, link ${p.linkMs.toFixed(1)} ms`;
      return row;
    }));
    $('glsl-vertex').textContent = current.source.vertex;
    $('glsl-fragment').textContent = current.source.fragment;
  }

  function frame() {
    state.pending = false;
    const size = fitCanvas(state.size, canvas, state.fixedSize);
    const t0 = performance.now();
    try {
      if (view.compareSpecular) {
        // Left: Phong's r.v with alpha; right: Blinn-Phong's n.h with 4 alpha.
        const half = Math.floor(size.width / 2);
        const left = { ...scene, material: { ...scene.material, specular: 'phong' } };
        const right = { ...scene, material: { ...scene.material, specular: 'blinn-phong', alpha: 4 * scene.material.alpha } };
        renderer.draw(state.gpu, left, { x: 0, y: 0, width: half, height: size.height });
        if (view.markers) overlay.draw(scene, { x: 0, y: 0, width: half, height: size.height });
        renderer.draw(state.gpu, right, { x: half, y: 0, width: size.width - half, height: size.height });
        if (view.markers) overlay.draw(scene, { x: half, y: 0, width: size.width - half, height: size.height });
        $('split-left').textContent = `Phong: max(r·v, 0)^${scene.material.alpha}`;
        $('split-right').textContent = `Blinn-Phong: max(n·h, 0)^${4 * scene.material.alpha}`;
      } else {
        renderer.draw(state.gpu, scene, size);
        if (view.markers) overlay.draw(scene, size);
      }
      $('split-labels').hidden = !view.compareSpecular;
      showProgram();
    } catch (err) {
      showMessage('Cannot draw this scene', err);
      return;
    }
    state.lastFrameMs = performance.now() - t0;
    const cap = MODE_CAPTIONS[scene.shading];
    $('mode-name').textContent = `${cap.name}:`;
    $('formula').textContent = cap.formula;
    $('stats').textContent = state.gpu ? `${state.gpu.triangleCount} triangles, ${state.gpu.vertexCount} vertices` : '';
  }
  function requestRender() {
    if (!state.pending) {
      state.pending = true;
      requestAnimationFrame(frame);
    }
  }
  /** Draw now, synchronously (for readPixels in the same task). */
  function renderNow() { state.pending = false; frame(); }

  async function setMesh(spec) {
    const previous = state.meshSpec;
    try {
      const mesh = await loadMesh(spec, { readText });
      const gpu = renderer.upload(mesh);
      if (state.gpu) renderer.release(state.gpu);
      state.gpu = gpu;
      state.meshSpec = spec;
      scene.mesh = spec;
      hideMessage();
    } catch (err) {
      // The model on screen stays; the selector goes back to it.
      showMessage(`Cannot load ${spec.obj ?? spec.shape}`, err);
      panel.setMesh(previous);
    }
    requestRender();
  }

  let home = structuredClone(scene.camera);
  const makePanel = () => buildPanel({
    scene,
    view,
    meshChoices: ['sphere', 'cube', 'teapot', 'bunny', ...objChoices],
    onChange: () => { updateLightViews(); requestRender(); },
    onMeshChange: setMesh,
    onLightsChange: () => { updateLightViews(); requestRender(); },
    onSelectLight: (k) => { view.selectedLight = k; },
    onResetCamera: () => {
      scene.camera.eye.splice(0, 3, ...home.eye);
      scene.camera.at.splice(0, 3, ...home.at);
      requestRender();
    },
  });
  let panel = makePanel();
  updateLightViews();

  // Mouse: drag to orbit about `at`, wheel to zoom.
  let drag = null;
  canvas.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag = { x: e.clientX, y: e.clientY };
    const cam = scene.camera;
    orbit(cam.eye, cam.eye, cam.at, cam.up, -dx * 0.01, dy * 0.01);
    requestRender();
  });
  const endDrag = () => { drag = null; };
  canvas.addEventListener('pointerup', endDrag);
  canvas.addEventListener('pointercancel', endDrag);
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const cam = scene.camera;
    zoom(cam.eye, cam.eye, cam.at, Math.exp(e.deltaY * 0.001));
    requestRender();
  }, { passive: false });
  window.addEventListener('resize', requestRender);

  const ready = setMesh(scene.mesh);

  // A handle for the console and for the end-to-end tests.
  return {
    scene,
    view,
    renderer,
    ready,
    requestRender,
    renderNow,
    setMesh,
    /** Replace the whole scene (JSON text or object), keeping the panel bound to it. */
    async loadScene(input) {
      const next = readScene(input, { source: 'scene' });
      for (const key of Object.keys(next)) {
        if (key !== 'mesh') scene[key] = next[key];
      }
      home = structuredClone(next.camera);
      await setMesh(next.mesh);
      panel.destroy();
      panel = makePanel();
      updateLightViews();
      renderNow();
    },
    /** Fix the drawing buffer at width x height CSS pixels (null: follow the window). */
    setSize(width, height) { state.fixedSize = width ? { width, height } : null; renderNow(); },
    /** Draw and read the canvas back: { width, height, data } with row 0 at the top. */
    snapshot() {
      renderNow();
      return readImage(gl);
    },
    get lastFrameMs() { return state.lastFrameMs; },
  };
}

window.lab = start();
