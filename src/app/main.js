// The browser app: a canvas, the shared renderer, a lil-gui panel and a mouse-driven look-at
// camera. Frames are drawn on demand (after any change), not continuously.
import { createRenderer } from '../renderer.js';
import { readScene, DEFAULT_SCENE } from '../scene.js';
import { loadMesh } from '../mesh/load.js';
import { orbit, zoom } from '../orbit.js';
import { buildPanel } from './panel.js';
import { fitCanvas } from './canvas.js';
import { MODE_CAPTIONS } from './captions.js';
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
  const scene = readScene(structuredClone(DEFAULT_SCENE), { source: 'default scene' });
  const state = { size: { width: 1, height: 1 }, gpu: null, meshSpec: scene.mesh, fixedSize: null, pending: false, lastFrameMs: 0, loading: null };

  function frame() {
    state.pending = false;
    const size = fitCanvas(state.size, canvas, state.fixedSize);
    const t0 = performance.now();
    try {
      renderer.draw(state.gpu, scene, size);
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
    const job = (async () => {
      const mesh = await loadMesh(spec, { readText });
      const gpu = renderer.upload(mesh);
      if (state.gpu) renderer.release(state.gpu);
      state.gpu = gpu;
      state.meshSpec = spec;
      scene.mesh = spec;
      hideMessage();
    })();
    state.loading = job;
    try {
      await job;
    } catch (err) {
      // The model on screen stays; the selector goes back to it.
      showMessage(`Cannot load ${spec.obj ?? spec.shape}`, err);
      panel?.setMesh(previous);
    }
    requestRender();
  }

  let home = structuredClone(scene.camera);
  const makePanel = () => buildPanel({
    scene,
    meshChoices: ['sphere', 'cube', 'teapot', 'bunny', ...objChoices],
    onChange: requestRender,
    onMeshChange: setMesh,
    onResetCamera: () => {
      scene.camera.eye.splice(0, 3, ...home.eye);
      scene.camera.at.splice(0, 3, ...home.at);
      requestRender();
    },
  });
  let panel = makePanel();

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
