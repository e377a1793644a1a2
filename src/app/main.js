// The browser app: a canvas, the shared renderer, a lil-gui panel and a mouse-driven look-at
// camera. Frames are drawn on demand (after any change), not continuously.
import { createRenderer } from '../renderer.js';
import { createOverlay } from '../overlay.js';
import { lightMarkers } from '../markers.js';
import { readScene, DEFAULT_SCENE } from '../scene.js';
import { loadMesh } from '../mesh/load.js';
import { withNormals } from '../mesh/prepare.js';
import { OBJ_SIZE_LIMIT } from '../mesh/obj.js';
import { analyticNormal } from '../mesh/analytic.js';
import { normalError } from '../mesh/normal-error.js';
import { normalLines } from '../normal-overlay.js';
import { orbit, zoom } from '../orbit.js';
import { buildPanel, VIEW_LAYOUTS } from './panel.js';
import { differenceHeatmap } from './heatmap.js';
import { referenceImage } from '../reference/reference.js';
import { chooseCheapest } from './auto.js';
import { probe } from '../probe.js';
import { pixelRay } from '../rays.js';
import { SHADER_FILES } from '../shaders.js';
import { NO_PITFALLS } from '../program-features.js';
import { fitCanvas } from './canvas.js';
import { MODE_CAPTIONS } from './captions.js';
import { plotAttenuation, plotSpot } from './plots.js';
import { readImage } from '../image.js';
import { sceneToHash, sceneFromHash } from './url-state.js';
import { bindShortcuts, SHORTCUTS } from './shortcuts.js';

// OBJ files under models/ are bundled as text (no network request at run time).
const OBJ_FILES = import.meta.glob('/models/*.obj', { query: '?raw', import: 'default' });
const objChoices = Object.keys(OBJ_FILES).map((p) => p.slice(1)).sort();
// Files the user opened or dropped, by name (their text stays in memory, nowhere else).
const userFiles = new Map();
const readText = async (p) => {
  if (userFiles.has(p)) return userFiles.get(p);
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
  let renderer = createRenderer(gl);
  let overlay = createOverlay(gl);
  let normalsOverlay = createOverlay(gl);
  // The scene: from the link when it holds one (a bad link says why and falls back).
  let initial = null;
  try {
    initial = sceneFromHash(location.hash);
  } catch (err) {
    showMessage('This link holds a scene that cannot be read', err);
  }
  const scene = initial ?? readScene(structuredClone(DEFAULT_SCENE), { source: 'default scene' });
  const view = {
    layout: 'single', difference: 'off', markers: true, glsl: false, plots: true, selectedLight: 0, normalLines: 'none',
    pitfalls: { ...NO_PITFALLS }, budget: 2,
  };
  const state = { size: { width: 1, height: 1 }, gpu: null, mesh: null, raw: null, meshNote: '', normalsKey: '', normalsMesh: null, shaderError: false, meshSpec: scene.mesh, fixedSize: null, pending: false, lastFrameMs: 0, shownProgram: null, lost: false, urlTimer: 0, lastPush: 0 };

  // The light markers (rebuilt only when a light changes) and the falloff plots of the selected
  // light (they also follow the camera's `at`, the distance they mark).
  function updateLightViews({ markers = true } = {}) {
    if (markers) overlay.setMarkers(lightMarkers(scene.lights));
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
    const current = renderer.programFor(scene.shading, scene, { pitfalls: view.pitfalls });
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

  // One sub-view of the layout: which scene variant and mode it draws, and its caption.
  function subview(kind) {
    const m = scene.material;
    if (kind === 'phong-specular') return { scene: { ...scene, material: { ...m, specular: 'phong' } }, mode: scene.shading, label: `Phong: max(r·v, 0)^${m.alpha}` };
    if (kind === 'blinn-specular') return { scene: { ...scene, material: { ...m, specular: 'blinn-phong', alpha: 4 * m.alpha } }, mode: scene.shading, label: `Blinn-Phong: max(n·h, 0)^${4 * m.alpha}` };
    const mode = kind === 'scene' ? scene.shading : kind;
    return { scene, mode, label: `${MODE_CAPTIONS[mode].name}: ${MODE_CAPTIONS[mode].formula}` };
  }

  // Draw a layout of n side-by-side views into the canvas.
  function drawLayout(kinds, size, pitfalls) {
    const n = kinds.length;
    kinds.forEach((kind, k) => {
      const x = Math.floor((k * size.width) / n), w = Math.floor(((k + 1) * size.width) / n) - x;
      const v = subview(kind);
      renderer.draw(state.gpu, v.scene, { x, y: 0, width: w, height: size.height, mode: v.mode, pitfalls });
      if (view.normalLines !== 'none') normalsOverlay.draw(scene, { x, y: 0, width: w, height: size.height });
      if (view.markers) overlay.draw(scene, { x, y: 0, width: w, height: size.height });
    });
  }

  // The difference map: |A - B| of two full-size renders, read back and coloured on the CPU.
  const DIFFERENCE_PAIRS = {
    'Gouraud vs Phong': ['gouraud', 'phong'], 'flat vs Phong': ['flat', 'phong'], 'flat vs Gouraud': ['flat', 'gouraud'],
  };
  // The exact reference for the current scene and size, kept until either changes (it is
  // computed in JavaScript: a ray cast for a sphere, a float64 rasterization otherwise).
  function exactReference(size) {
    const key = `${sceneToHash(scene)}|${size.width}x${size.height}`;
    if (state.reference?.key !== key) state.reference = { key, image: referenceImage(scene, state.mesh, { width: size.width, height: size.height }) };
    return state.reference.image;
  }

  function drawDifference(size) {
    if (view.difference === 'mode vs exact reference') {
      renderer.draw(state.gpu, scene, { ...size, pitfalls: view.pitfalls });
      const heat = differenceHeatmap(readImage(gl), exactReference(size));
      paintHeat(heat, size, `|${scene.shading} − exact|`);
      return heat;
    }
    const pair = DIFFERENCE_PAIRS[view.difference];
    const [a, b] = pair ?? [scene.shading, scene.shading];
    renderer.draw(state.gpu, scene, { ...size, mode: a, pitfalls: pair ? NO_PITFALLS : view.pitfalls });
    const imgA = readImage(gl);
    renderer.draw(state.gpu, scene, { ...size, mode: b });
    const imgB = readImage(gl);
    const heat = differenceHeatmap(imgA, imgB);
    paintHeat(heat, size, `|${a}${pair ? '' : ' with pitfalls'} − ${b}|`);
    return heat;
  }

  function paintHeat(heat, size, what) {
    const c = $('heat');
    c.width = size.width; c.height = size.height;
    c.getContext('2d').putImageData(new ImageData(heat.image.data, size.width, size.height), 0, 0);
    $('heat-legend').textContent = `${what}: max ${heat.max}/255, mean ${heat.mean.toFixed(2)}/255, ${heat.differing} pixels differ · black 0 → red → yellow → white ${heat.scale}/255`;
  }

  async function runAuto() {
    $('auto-result').textContent = 'Measuring…';
    $('auto-result').hidden = false;
    await new Promise((r) => setTimeout(r, 0));
    const result = chooseCheapest({ gl, renderer, scene, current: state.gpu, budget: view.budget });
    if (result.choice) {
      scene.shading = result.choice.mode;
      if (result.choice.segments) {
        await setMesh({ shape: 'sphere', segments: result.choice.segments, rings: result.choice.segments / 2, radius: scene.mesh.radius, fit: false });
        panel.setMesh(scene.mesh);
      }
      panel.refresh();
    }
    const table = result.rows.map((r) => `${r.mode.padEnd(8)}${r.segments ? String(r.segments).padStart(4) : '   -'}  ${r.ms.toFixed(2).padStart(7)} ms  p99 ${String(r.p99).padStart(3)}  max ${String(r.max).padStart(3)}`);
    $('auto-result').textContent = `Auto: ${result.reason}\n\nmode   segs     frame   error (/255, at 160²)\n${table.join('\n')}`;
    requestRender();
    return result;
  }

  const onePixel = new Uint8Array(4);
  function frame() {
    state.pending = false;
    const size = fitCanvas(state.size, canvas, state.fixedSize);
    const t0 = performance.now();
    try {
      const kinds = VIEW_LAYOUTS[view.layout];
      const diffOn = view.difference !== 'off';
      if (diffOn) state.heat = drawDifference(size);
      else drawLayout(kinds, size, view.pitfalls);
      // Close the frame with a one-pixel read, so the time shown is the GPU's too.
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, onePixel);
      state.lastFrameMs = performance.now() - t0;
      $('heat').hidden = !diffOn;
      $('heat-legend').hidden = !diffOn;
      const labels = diffOn ? [] : kinds.length > 1 ? kinds.map((k) => subview(k).label) : [];
      $('split-note').hidden = diffOn || view.layout !== 'Phong | Blinn-Phong (4α)';
      $('split-labels').hidden = labels.length === 0;
      $('split-labels').replaceChildren(...labels.map((text) => { const el = document.createElement('span'); el.textContent = text; return el; }));
      showProgram();
    } catch (err) {
      state.shaderError = err.name === 'ShaderError';
      showMessage(state.shaderError ? 'A shader did not compile (the last good program is still drawing)' : 'Cannot draw this scene', err);
      return;
    }
    if (state.shaderError) { state.shaderError = false; hideMessage(); }
    const cap = MODE_CAPTIONS[scene.shading];
    $('mode-name').textContent = `${cap.name}:`;
    $('formula').textContent = cap.formula;
    $('stats').textContent = state.gpu ? `${state.gpu.triangleCount} triangles, ${state.gpu.vertexCount} vertices${state.meshNote} · frame ${state.lastFrameMs.toFixed(1)} ms` : '';
  }

  // The pixel probe: a click (not a drag) on the canvas.
  function probeAt(clientX, clientY) {
    if (!state.gpu) return null;
    const rect = canvas.getBoundingClientRect();
    const kinds = VIEW_LAYOUTS[view.layout];
    const n = view.difference === 'off' ? kinds.length : 1;
    const k = Math.min(n - 1, Math.floor(((clientX - rect.left) / rect.width) * n));
    const v = n > 1 ? subview(kinds[k]) : { scene, mode: scene.shading };
    const w = rect.width / n;
    const ray = pixelRay(v.scene, w, rect.height, clientX - rect.left - k * w, clientY - rect.top);
    const gpu = state.gpu;
    const r = probe(v.scene, gpu.mesh, gpu.normals, gpu.faceNormals(), ray, v.mode);
    showProbe(r);
    return r;
  }
  function showProbe(r) {
    const f = (a) => `(${[...a].map((x) => x.toFixed(3)).join(', ')})`;
    const lines = [];
    if (!r) lines.push('No surface under this pixel.');
    else {
      lines.push(`${MODE_CAPTIONS[r.mode].name}, triangle ${r.triangle}, evaluated at ${f(r.evaluatedAt)}`);
      lines.push(`N = ${f(r.normal)}   V = ${f(r.view)}`);
      r.lights.forEach((L, k) => {
        if (L.type === 'ambient') { lines.push(`light ${k + 1} (ambient): ka·Ia = ${f(L.ambient)}`); return; }
        lines.push(`light ${k + 1} (${L.type}): L = ${f(L.i)}  cos θ = ${L.costheta.toFixed(3)}  ${scene.material.specular === 'blinn-phong' ? `H = ${f(L.h)}` : `R = ${f(L.r)}`}  factor ${L.attenuation.toFixed(3)}`);
        lines.push(`    ambient ${f(L.ambient)}  diffuse ${f(L.diffuse)}  specular ${f(L.specular)}`);
      });
      if (r.vertexColors) lines.push(`Gouraud interpolates ${r.vertexColors.map(f).join(', ')} with weights ${f(r.barycentric)}`);
      lines.push(`colour = ${f(r.color)} (×255: ${r.color.map((x) => Math.round(x * 255)).join(', ')})`);
    }
    $('probe-text').textContent = lines.join('\n');
    $('probe').hidden = false;
  }
  $('probe-close').addEventListener('click', () => { $('probe').hidden = true; });

  // The scene goes into the URL a moment after each change: one history entry per burst of
  // edits (a drag is one entry), so Back and Forward step between views, not between frames.
  function scheduleUrl() {
    clearTimeout(state.urlTimer);
    state.urlTimer = setTimeout(() => {
      const hash = sceneToHash(scene);
      if (hash === location.hash) return;
      const now = performance.now();
      if (now - state.lastPush > 1000) history.pushState(null, '', hash); else history.replaceState(null, '', hash);
      state.lastPush = now;
    }, 250);
  }

  function requestRender() {
    scheduleUrl();
    // Nothing is drawn for a hidden tab or a lost context; visibilitychange and
    // webglcontextrestored ask again.
    if (document.hidden || state.lost) return;
    if (!state.pending) {
      state.pending = true;
      requestAnimationFrame(frame);
    }
  }
  /** Draw now, synchronously (for readPixels in the same task). */
  function renderNow() { state.pending = false; if (!state.lost) frame(); }

  // What the caption says of the mesh: welded and split vertices, and for shapes with a
  // closed-form normal, how far the vertex normals are from it.
  function describeMesh(mesh, spec) {
    const parts = [];
    if (mesh.welded) parts.push(`${mesh.welded} welded`);
    if (mesh.split) parts.push(`${mesh.split} split at creases`);
    const truth = analyticNormal(spec);
    if (truth && !spec.fit) {
      const e = normalError(mesh.normals, mesh.positions, truth);
      parts.push(`${scene.normals.weighting} normals ${e.mean.toFixed(3)}° mean, ${e.max.toFixed(3)}° max off the true normal`);
    }
    if (mesh.warningCount) parts.push(`${mesh.warningCount} warning${mesh.warningCount === 1 ? '' : 's'} (first: line ${mesh.warnings[0].line}: ${mesh.warnings[0].reason})`);
    return parts.length ? ` (${parts.join('; ')})` : '';
  }

  // New normals for the mesh on screen (weighting or crease changed): no reload from source.
  function refreshNormals() {
    if (!state.raw) return;
    try {
      const mesh = withNormals(state.raw, scene.normals);
      const gpu = renderer.upload(mesh);
      renderer.release(state.gpu);
      state.gpu = gpu;
      state.mesh = mesh;
      state.meshNote = describeMesh(mesh, state.meshSpec);
      updateNormalLines();
    } catch (err) {
      showMessage('Cannot compute these normals', err);
    }
    requestRender();
  }

  function updateNormalLines() {
    if (!state.mesh || view.normalLines === 'none') return;
    // New normals make a new mesh object: the lines follow the mesh, the choice and the transform.
    const key = `${view.normalLines}|${JSON.stringify(scene.transform)}`;
    if (key === state.normalsKey && state.normalsMesh === state.mesh) return;
    state.normalsKey = key;
    state.normalsMesh = state.mesh;
    normalsOverlay.setMarkers(normalLines(state.mesh, scene.transform, view.normalLines));
  }

  async function setMesh(spec) {
    const previous = state.meshSpec;
    try {
      const raw = await loadMesh(spec, { readText });
      const mesh = withNormals(raw, scene.normals);
      const gpu = renderer.upload(mesh);
      state.raw = raw;
      state.mesh = mesh;
      state.meshNote = describeMesh(mesh, spec);
      if (state.gpu) renderer.release(state.gpu);
      state.gpu = gpu;
      state.meshSpec = spec;
      scene.mesh = spec;
      updateNormalLines();
      hideMessage();
    } catch (err) {
      // The model on screen stays; the selector goes back to it.
      showMessage(`Cannot load ${spec.obj ?? spec.shape}`, err);
      panel.setMesh(previous);
    }
    requestRender();
  }

  let home = structuredClone(scene.camera);
  const panelCallbacks = {
    onResetCamera: () => {
      scene.camera.eye.splice(0, 3, ...home.eye);
      scene.camera.at.splice(0, 3, ...home.at);
      requestRender();
    },
  };
  const makePanel = () => buildPanel({
    scene,
    view,
    onScreenshot: () => saveScreenshot(),
    onAuto: () => runAuto(),
    onHelp: () => { $('help').hidden = !$('help').hidden; },
    meshChoices: ['sphere', 'ellipsoid', 'torus', 'cube', 'teapot', 'teapot (Bézier patches)', 'bunny', ...objChoices, ...userFiles.keys()],
    onChange: () => { updateLightViews({ markers: false }); updateNormalLines(); requestRender(); },
    onMeshChange: setMesh,
    onNormalsChange: refreshNormals,
    onOpenFile: () => $('file').click(),
    onLightsChange: () => { updateLightViews(); requestRender(); },
    onSelectLight: (k) => { view.selectedLight = k; },
    onResetCamera: () => panelCallbacks.onResetCamera(),
  });
  let panel = makePanel();
  updateLightViews();

  // Mouse: drag to orbit about `at`, wheel to zoom.
  let drag = null;
  canvas.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY, x0: e.clientX, y0: e.clientY };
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
  canvas.addEventListener('pointerup', (e) => {
    // A click that did not move is a probe, not an orbit.
    if (drag && Math.hypot(e.clientX - drag.x0, e.clientY - drag.y0) < 3) probeAt(e.clientX, e.clientY);
    endDrag();
  });
  canvas.addEventListener('pointercancel', endDrag);
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const cam = scene.camera;
    zoom(cam.eye, cam.eye, cam.at, Math.exp(e.deltaY * 0.001));
    requestRender();
  }, { passive: false });
  window.addEventListener('resize', requestRender);
  document.addEventListener('visibilitychange', () => { if (!document.hidden) requestRender(); });

  // A lost context (the GPU reset, too many contexts, WEBGL_lose_context) takes every buffer
  // and program with it: stop drawing, and rebuild all of them when it comes back.
  canvas.addEventListener('webglcontextlost', (e) => {
    e.preventDefault(); // without this the context is never restored
    state.lost = true;
    state.pending = false;
  });
  canvas.addEventListener('webglcontextrestored', () => {
    const files = renderer.files;
    renderer = createRenderer(gl, { files });
    overlay = createOverlay(gl);
    normalsOverlay = createOverlay(gl);
    state.normalsKey = '';
    updateNormalLines();
    state.gpu = state.mesh ? renderer.upload(state.mesh) : null;
    state.shownProgram = null;
    state.lost = false;
    updateLightViews();
    requestRender();
  });

  // Back and Forward: the link's scene, without writing a new history entry.
  window.addEventListener('popstate', async () => {
    try {
      const next = sceneFromHash(location.hash) ?? readScene(structuredClone(DEFAULT_SCENE));
      await applyScene(next);
    } catch (err) {
      showMessage('This link holds a scene that cannot be read', err);
    }
  });

  // Opening and dropping OBJ files: read as text (never into the DOM), parsed like any other;
  // a bad file says which line and why, and the model on screen stays.
  async function openFile(file) {
    if (!file) return;
    if (file.size > OBJ_SIZE_LIMIT) {
      showMessage(`Cannot open ${file.name}`, new Error(`${file.name} is ${(file.size / 1048576).toFixed(1)} MB; the largest OBJ file the lab reads is ${OBJ_SIZE_LIMIT / 1048576} MB.`));
      return;
    }
    if (!/\.obj$/i.test(file.name)) {
      showMessage(`Cannot open ${file.name}`, new Error(`${file.name} is not an .obj file: the lab reads Wavefront OBJ (v and f lines).`));
      return;
    }
    userFiles.set(file.name, await file.text());
    const before = state.meshSpec;
    await setMesh({ obj: file.name, fit: true });
    if (state.meshSpec !== before && state.meshSpec.obj === file.name) panel.addMeshChoice(file.name);
    else userFiles.delete(file.name);
  }
  $('file').addEventListener('change', (e) => { openFile(e.target.files[0]); e.target.value = ''; });
  window.addEventListener('dragover', (e) => { e.preventDefault(); });
  window.addEventListener('drop', (e) => {
    e.preventDefault();
    openFile(e.dataTransfer?.files?.[0]);
  });

  function saveScreenshot() {
    renderNow();
    canvas.toBlob((blob) => {
      const a = document.createElement('a');
      a.href = URL.createObjectURL(blob);
      a.download = `shading-lab-${scene.shading}.png`;
      a.click();
      setTimeout(() => URL.revokeObjectURL(a.href), 1000);
    }, 'image/png');
  }

  const help = $('help');
  $('help-list').replaceChildren(...SHORTCUTS.map(([key, what]) => {
    const row = document.createElement('div');
    const k = document.createElement('kbd');
    k.textContent = key;
    row.append(k, ` ${what}`);
    return row;
  }));
  $('help-close').addEventListener('click', () => { help.hidden = true; });
  bindShortcuts(window, {
    mode: (m) => { scene.shading = m; panel.refresh(); requestRender(); },
    toggleSpecular: () => { scene.material.specular = scene.material.specular === 'phong' ? 'blinn-phong' : 'phong'; panel.refresh(); requestRender(); },
    cycleLayout: () => { const keys = Object.keys(VIEW_LAYOUTS); view.layout = keys[(keys.indexOf(view.layout) + 1) % keys.length]; panel.refresh(); requestRender(); },
    toggleDifference: () => { view.difference = view.difference === 'off' ? 'Gouraud vs Phong' : 'off'; panel.refresh(); requestRender(); },
    toggleMarkers: () => { view.markers = !view.markers; panel.refresh(); requestRender(); },
    toggleGlsl: () => { view.glsl = !view.glsl; panel.refresh(); requestRender(); },
    resetCamera: () => panelCallbacks.onResetCamera(),
    screenshot: saveScreenshot,
    help: () => { help.hidden = !help.hidden; },
  });

  async function applyScene(next) {
    for (const key of Object.keys(next)) {
      if (key !== 'mesh') scene[key] = next[key];
    }
    home = structuredClone(next.camera);
    await setMesh(next.mesh);
    panel.destroy();
    panel = makePanel();
    updateLightViews();
    renderNow();
  }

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
    loadScene: (input) => applyScene(readScene(input, { source: 'scene' })),
    /** Replace one shader file (an edit): a compile error is shown and the last good program keeps drawing. */
    setShaderFile(name, text) {
      renderer.setShaderFiles({ ...renderer.files, [name]: text });
      requestRender();
    },
    resetShaders() { renderer.setShaderFiles(SHADER_FILES); requestRender(); },
    saveScreenshot,
    /** Fix the drawing buffer at width x height CSS pixels (null: follow the window). */
    setSize(width, height) { state.fixedSize = width ? { width, height } : null; renderNow(); },
    /** Draw and read the canvas back: { width, height, data } with row 0 at the top. */
    snapshot() {
      renderNow();
      return readImage(gl);
    },
    get lastFrameMs() { return state.lastFrameMs; },
    /** The probe at a point of the canvas (client coordinates), as a click would show it. */
    probeAt,
    get heat() { return state.heat; },
    openFile,
    get meshNote() { return state.meshNote; },
    runAuto,
  };
}

window.lab = start();
