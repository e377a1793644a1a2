// What the user can ask for that is more than one commit: a new mesh (loaded first, then
// committed with a camera framed to it), a scene from a preset, a file or a link, lights added
// and removed, Auto, the screenshot and the scene file. Every change still ends in a commit; a
// failure shows what went wrong and commits nothing, so nothing the user had is lost.
import { readScene } from '../scene/scene.js';
import { OBJ_SIZE_LIMIT } from '../mesh/obj.js';
import { lookAtInverse } from '../camera/camera.js';
import { UI_META } from './ui-state.js';
import { lightActions } from './light-actions.js';
import { VIEW_DEFAULTS, LINK_VIEW_KEYS, drawnScene, withScenePitfalls, modeChange, sceneView, isPresetScene } from './state.js';
import { stateFromHash } from './url-state.js';
import { presetById } from './presets.js';
import { frameCamera, worldBounds } from './navigate.js';
import { chooseCheapest } from './auto.js';
import { probeOf, pngName } from './views.js';

// Bytes: a scene file is a few hundred, or, carrying an OBJ (mesh.text, at most OBJ_SIZE_LIMIT),
// about as large as the OBJ; JSON's escapes (\n for each line) add less than the OBJ's size again.
export const SCENE_FILE_LIMIT = 2 * OBJ_SIZE_LIMIT + 1048576;

/** The world point of an eye-space point `p` seen by `camera`. */
function eyeToWorld(camera, p) {
  const M = lookAtInverse(camera.eye, camera.at, camera.up, new Float64Array(16));
  return [0, 1, 2].map((i) => M[i] * p[0] + M[4 + i] * p[1] + M[8 + i] * p[2] + M[12 + i]);
}

function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

// Auto: the cheapest mode (and, for a sphere, tessellation) within the error budget, measured
// and switched to; its table is shown until closed.
async function runAuto({ store, meshes, glc, picture, changeMesh }) {
  store.commit({ view: { autoResult: 'Measuring…' } }, UI_META);
  const mesh = meshes.current;
  const scene = drawnScene(store.state.scene, store.state.view);
  const result = await chooseCheapest({ gl: glc.gl, renderer: glc.renderer, scene, current: glc.gpuFor(mesh), mesh, budget: store.state.view.budget });
  if (result.choice) {
    const c = result.choice;
    if (c.segments) {
      await changeMesh({ shape: 'sphere', segments: c.segments, rings: c.segments / 2, radius: scene.mesh.radius, fit: false }, { frame: false });
    }
    store.commit(modeChange(store.state, c.mode), { source: 'auto' });
  }
  const table = result.rows.map((r) => `${r.mode.padEnd(8)}${r.segments ? String(r.segments).padStart(4) : '   -'}  ${r.ms.toFixed(2).padStart(7)} ms  p99 ${String(r.p99).padStart(3)}  max ${String(r.max).padStart(3)}`);
  store.commit({ view: { autoResult: `Auto: ${result.reason}\n\nmode   segs     frame   error (/255, at 160²)\n${table.join('\n')}` } }, UI_META);
  picture.request();
  return result;
}

/**
 * The scene file of the current scene, the CLI's format: every light, switched off or not, the
 * pitfalls drawn, the view it is shown in, the OBJ the user opened (its text: the file needs
 * no other), and the description only while the scene is still `origin`, the one it describes.
 */
function sceneFileOf(state, origin, userFiles) {
  const { scene, view } = state;
  const { description, ...rest } = scene;
  const out = { ...(description !== undefined && isPresetScene(origin, scene) ? { description } : {}), ...rest };
  const text = scene.mesh.obj !== undefined ? userFiles.get(scene.mesh.obj) : undefined;
  if (text !== undefined) out.mesh = { ...scene.mesh, text };
  out.pitfalls = { ...view.pitfalls };
  out.view = sceneView(view);
  return `${JSON.stringify(out, null, 2)}\n`;
}

/** The world point under the probe, or null: no probe, or no surface under it. */
function probedPointOf(state, mesh, size) {
  if (!state.view.probe) return null;
  const p = probeOf(state, mesh, size);
  const point = p?.result?.point;
  return point ? eyeToWorld(state.scene.camera, point).map((x) => Number(x.toFixed(4))) : null;
}

// Opening and dropping files: read as text (never into the DOM) and parsed like any other; a
// bad file says which line or field and why, and the scene on screen stays.
async function openFile(file, { showMessage, openSceneText, openObj }) {
  if (!file) return;
  if (/\.json$/i.test(file.name)) {
    if (file.size > SCENE_FILE_LIMIT) { showMessage(`Cannot open ${file.name}`, new Error(`${file.name} is ${(file.size / 1048576).toFixed(1)} MB; a scene file is a few hundred bytes of JSON, or as large as the OBJ file it carries (the lab reads up to ${SCENE_FILE_LIMIT / 1048576} MB).`)); return; }
    await openSceneText(await file.text(), file.name);
    return;
  }
  if (file.size > OBJ_SIZE_LIMIT) {
    showMessage(`Cannot open ${file.name}`, new Error(`${file.name} is ${(file.size / 1048576).toFixed(1)} MB; the largest OBJ file the lab reads is ${OBJ_SIZE_LIMIT / 1048576} MB.`));
    return;
  }
  if (!/\.obj$/i.test(file.name)) {
    showMessage(`Cannot open ${file.name}`, new Error(`${file.name} is neither an .obj file (Wavefront OBJ: v and f lines) nor a .json scene file.`));
    return;
  }
  await openObj(file.name, await file.text());
}

// The user's files, by name: a file opened again under the same name, or a scene file's own
// copy, replaces the mesh read from the old text; a new text that did not load gives it back.
function fileKeeper({ store, meshes, picture, userFiles }) {
  // The text of the user's file `name` (undefined: none).
  function keepFile(name, text) {
    if (userFiles.get(name) === text) return;
    if (text === undefined) userFiles.delete(name); else userFiles.set(name, text);
    meshes.forget(name);
  }
  // The new text did not load: the old one back, and the mesh on screen read from it again.
  async function restoreFile(name, had) {
    keepFile(name, had);
    const spec = store.state.scene.mesh;
    if (spec.obj === name && had !== undefined) {
      await meshes.load(spec);
      picture.request();
    }
  }
  return { keepFile, restoreFile };
}

// A scene opened as a whole — a preset, a link (Back, Forward), a scene file's text — each read
// first: one that cannot be read says why and changes nothing.
function sceneOpeners({ store, applyScene, showMessage, hideMessage, getPanel }) {
  async function loadPreset(id, { pitfalls = {} } = {}) {
    const p = presetById(id);
    const scene = readScene(p.scene, { source: p.name });
    const ok = await applyScene(scene, { ...p.view, pitfalls: { ...VIEW_DEFAULTS.pitfalls, ...p.view.pitfalls, ...pitfalls } }, { source: `preset:${id}` }, p);
    if (ok) { getPanel()?.setPresetNote(p); hideMessage(); }
  }

  /** Back, Forward, or a link opened: its state, or a message and the state as it was. */
  async function applyLink(hash) {
    let link;
    try {
      link = stateFromHash(hash);
    } catch (err) {
      showMessage('This link holds a scene that cannot be read', err);
      return;
    }
    if (!link) link = { scene: readScene(presetById('teapot').scene), view: {} };
    await applyScene(link.scene, link.view, { history: 'none' });
    getPanel()?.setPresetNote(null);
  }

  function openSceneText(text, name) {
    let scene;
    try {
      scene = readScene(text, { source: name });
    } catch (err) {
      showMessage(`Cannot open ${name}`, err);
      return Promise.resolve(false);
    }
    getPanel()?.setPresetNote(null);
    return applyScene(scene, store.state.view, { source: `file:${name}` });
  }
  return { loadPreset, applyLink, openSceneText };
}

export function createActions({ store, meshes, glc, picture, showMessage, hideMessage, getPanel, userFiles, files }) {
  let home = structuredClone(store.state.scene.camera);
  // The scene last opened as a whole (a preset, a file, a link), as read: while the state's scene
  // is still that scene (isPresetScene), its preset's note and its description hold.
  let origin = { scene: store.state.scene, preset: null };
  let busy = Promise.resolve();
  const track = (p) => { busy = busy.then(() => p, () => p); return p; };

  const boundsFor = (scene) => {
    const m = meshes.current;
    return m ? worldBounds(m.bounds, scene.transform) : { center: scene.camera.at, radius: 1 };
  };

  const { keepFile, restoreFile } = fileKeeper({ store, meshes, picture, userFiles });

  /** Load a mesh entry, then commit it (framing the camera to it when `frame`). */
  function changeMesh(spec, { frame = true } = {}) {
    return track((async () => {
      try {
        await meshes.load(spec);
        const scene = { ...store.state.scene, mesh: spec };
        const mesh = meshes.prepared(scene);
        const camera = frame ? frameCamera(scene.camera, worldBounds(mesh.bounds, scene.transform)) : scene.camera;
        if (frame) home = structuredClone(camera);
        store.commit((d) => { d.scene.mesh = structuredClone(spec); d.scene.camera = structuredClone(camera); d.view.probe = null; }, { source: 'mesh' });
        hideMessage('mesh'); // an earlier mesh's error, not a bad link's or file's
      } catch (err) {
        // The model on screen stays; the selector goes back to it.
        showMessage(`Cannot load ${spec.obj ?? spec.shape}`, err, 'mesh');
        getPanel()?.refresh();
      }
    })());
  }

  /**
   * Replace the scene (checked already) and the link's part of the view; the mesh is loaded first.
   * A scene file's own `view` replaces the view's (its pitfalls are the scene's own); its OBJ text
   * (mesh.text) is kept with the files the user opened, under its name, and the scene names it.
   */
  function applyScene(read, view = {}, meta = {}, preset = null) {
    const { view: own, ...scene } = read;
    if (own) view = { ...own, pitfalls: VIEW_DEFAULTS.pitfalls };
    const { text, ...mesh } = scene.mesh;
    scene.mesh = mesh;
    return track((async () => {
      const had = userFiles.get(mesh.obj);
      if (text !== undefined) keepFile(mesh.obj, text);
      try {
        await meshes.load(scene.mesh);
      } catch (err) {
        if (text !== undefined) await restoreFile(mesh.obj, had);
        showMessage(`Cannot load ${scene.mesh.obj ?? scene.mesh.shape}`, err, 'mesh');
        return false;
      }
      home = structuredClone(scene.camera);
      origin = { scene, preset };
      store.commit((d) => {
        d.scene = structuredClone(scene);
        for (const key of LINK_VIEW_KEYS) d.view[key] = structuredClone(view[key] ?? VIEW_DEFAULTS[key]);
        d.view.probe = null;
        d.view.selectedLight = 0;
        Object.assign(d, withScenePitfalls(d.scene, d.view));
      }, meta);
      return true;
    })());
  }

  const { loadPreset, applyLink, openSceneText } = sceneOpeners({ store, applyScene, showMessage, hideMessage, getPanel });

  // An OBJ file's text, kept under its name and loaded; one that does not load gives the old text back.
  async function openObj(name, text) {
    const had = userFiles.get(name);
    keepFile(name, text);
    const before = store.state.scene.mesh;
    await changeMesh({ obj: name, fit: true }, { frame: true });
    if (store.state.scene.mesh === before) await restoreFile(name, had);
  }

  /** The scene file of the current scene (sceneFileOf). */
  const sceneFileText = () => sceneFileOf(store.state, origin.scene, userFiles);

  const probedPoint = () => probedPointOf(store.state, meshes.current, picture.size);

  return {
    changeMesh,
    applyScene,
    applyLink,
    loadPreset,
    openFile: (file) => openFile(file, { showMessage, openSceneText, openObj }),
    openSceneText,
    pickSceneFile: () => files.scene.click(),
    pickObjFile: () => files.obj.click(),
    sceneFileText,
    saveSceneFile() { download(new Blob([sceneFileText()], { type: 'application/json' }), `shading-lab-${store.state.scene.mesh.obj ?? store.state.scene.mesh.shape}.json`); },
    ...lightActions({ store, boundsFor, probedPoint }),
    probedPoint,
    /** Whether the scene on screen is still the preset `p` opened (its note holds). */
    isPreset: (p) => origin.preset === p && isPresetScene(origin.scene, store.state.scene),
    resetCamera() { store.commit({ scene: { camera: structuredClone(home) } }, { source: 'reset-camera' }); },
    runAuto: () => runAuto({ store, meshes, glc, picture, changeMesh }),
    screenshot() {
      picture.now();
      const name = pngName(store.state);
      glc.gl.canvas.toBlob((blob) => download(blob, name), 'image/png');
    },
    /** Resolves when every mesh load asked for so far has finished. */
    settled: () => busy,
  };
}
