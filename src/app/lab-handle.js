// window.lab: a handle on the running app for the console and the end-to-end tests. Every
// getter reads the live state, renderer and context, so the handle stays valid across a lost
// context.
import { readScene } from '../scene/scene.js';
import { SHADER_FILES } from '../gpu/shaders.js';
import { readImage } from '../gpu/pixels.js';
import { panes as panesOf } from './state.js';

export function labHandle({ store, glc, canvas, meshes, picture, difference, actions, probe, ready }) {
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
    get probe() { return probe.result; },
    get lastFrameMs() { return picture.lastFrameMs; },
    /** The probe at a point of the canvas (client coordinates), as a click would show it. */
    probeAt(clientX, clientY) {
      const r = canvas.getBoundingClientRect();
      const n = store.state.view.difference === 'off' ? panesOf(store.state).length : 1;
      const x = clientX - r.left;
      const k = Math.min(n - 1, Math.floor((x / r.width) * n));
      const w = r.width / n;
      probe.open({ pane: k, u: (x - k * w) / w, v: (clientY - r.top) / r.height });
      picture.now();
      return probe.result;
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
