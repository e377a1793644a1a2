// What the user asks for that is more than one commit (src/app/actions.js): lights added,
// switched off and removed, presets, links, scene files and OBJ
// files — each a commit, or a message and the state as it was. These run in Node with the app's
// real store and real CPU meshes (createMeshes); the parts that need a page (the file picker,
// the screenshot, the scene file's download, Auto's timing on the GPU) are left to tests/e2e.
import { describe, it, expect } from 'vitest';
import { createActions, SCENE_FILE_LIMIT } from '../../src/app/actions.js';
import { createStore } from '../../src/app/store.js';
import { createMeshes } from '../../src/app/meshes.js';
import { VIEW_DEFAULTS, LINK_VIEW_KEYS, drawnScene, panes } from '../../src/app/state.js';
import { stateToHash, sceneToHash } from '../../src/app/url-state.js';
import { presetById } from '../../src/app/presets.js';
import { worldBounds } from '../../src/app/navigate.js';
import { readScene, defaultScene } from '../../src/scene/scene.js';
import { MAX_LIGHTS } from '../../src/shading/program-features.js';

const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

// The app's actions on a real store and real meshes; messages are recorded.
async function setup(scene = defaultScene(), view = {}) {
  const userFiles = new Map();
  const meshes = createMeshes({ readText: async (p) => { if (userFiles.has(p)) return userFiles.get(p); throw new Error(`${p}: no such model`); } });
  await meshes.load(scene.mesh);
  meshes.prepared(scene);
  const store = createStore({ scene, view: { ...structuredClone(VIEW_DEFAULTS), ...view } });
  // The picture prepares the mesh of each new state; here a subscriber does.
  store.subscribe((s) => meshes.prepared(s.scene));
  const messages = [], notes = [];
  const panel = { refresh() {}, setPresetNote: (p) => notes.push(p) };
  const metas = [];
  store.subscribe((s, p, m) => metas.push(m));
  const actions = createActions({
    store, meshes, glc: null, picture: { request() {} }, userFiles, files: null,
    showMessage: (title, err) => messages.push({ title, message: err?.message }),
    hideMessage: () => {},
    getPanel: () => panel,
  });
  return { store, meshes, actions, messages, notes, metas, userFiles };
}

describe('lights from the panel', () => {
  it('adds a light where it is seen and selects it, up to the most the program takes', async () => {
    const { store, actions, meshes } = await setup(readScene({ mesh: { shape: 'sphere' }, lights: [] }));
    const wb = worldBounds(meshes.current.bounds, store.state.scene.transform);
    actions.addLight('point');
    expect(store.state.scene.lights).toHaveLength(1);
    expect(store.state.view.selectedLight).toBe(0);
    const L = store.state.scene.lights[0];
    expect(dist(L.position, wb.center)).toBeGreaterThan(wb.radius);
    for (let k = 1; k < MAX_LIGHTS + 3; k++) actions.addLight(['spot', 'directional', 'ambient'][k % 3]);
    expect(store.state.scene.lights).toHaveLength(MAX_LIGHTS);
    expect(store.state.view.selectedLight).toBe(MAX_LIGHTS - 1);
    expect(() => readScene(store.state.scene)).not.toThrow();
  });

  it('switches a light off and on: off, it is not drawn; the scene still holds it', async () => {
    const { store, actions } = await setup(readScene({ lights: [{ type: 'point', position: [2, 2, 3] }, { type: 'directional', direction: [0, -1, 0] }, { type: 'ambient' }] }));
    actions.switchLight(2, false);
    actions.switchLight(0, false);
    actions.switchLight(0, false);
    expect(store.state.view.lightsOff).toEqual([0, 2]);
    expect(drawnScene(store.state.scene, store.state.view).lights.map((L) => L.type)).toEqual(['directional']);
    expect(store.state.scene.lights).toHaveLength(3);
    actions.switchLight(0, true);
    expect(store.state.view.lightsOff).toEqual([2]);
    expect(drawnScene(store.state.scene, store.state.view).lights.map((L) => L.type)).toEqual(['point', 'directional']);
  });

  it('removes a light and keeps the others\' on/off switches with them', async () => {
    const lights = [0, 1, 2, 3].map((k) => ({ type: 'point', position: [k, 2, 3] }));
    const { store, actions } = await setup(readScene({ lights }), { lightsOff: [0, 2, 3], selectedLight: 3 });
    actions.removeLight(1);
    expect(store.state.scene.lights.map((L) => L.position[0])).toEqual([0, 2, 3]);
    expect(store.state.view.lightsOff).toEqual([0, 1, 2]); // the lights at x = 0, 2, 3 are still off
    expect(store.state.view.selectedLight).toBe(2);
    actions.removeLight(0);
    expect(store.state.view.lightsOff).toEqual([0, 1]);
    expect(drawnScene(store.state.scene, store.state.view).lights).toEqual([]);
  });
});

describe('presets, links and scene files', () => {
  it('opens a preset: its scene as the reader reads it, its view, no probe, the first light selected', async () => {
    const { store, actions, notes } = await setup(defaultScene(), { probe: { pane: 0, u: 0.5, v: 0.5 }, selectedLight: 0, wireframe: 'edges', glsl: true });
    await actions.loadPreset('lost-highlight', { pitfalls: { noRenormalize: true } });
    const p = presetById('lost-highlight');
    expect(store.state.scene).toEqual(readScene(p.scene));
    expect(store.state.view).toMatchObject({ layout: 'Gouraud | Phong', wireframe: 'edges + vertices', difference: 'off', probe: null, selectedLight: 0, glsl: true });
    expect(store.state.view.pitfalls).toEqual({ ...VIEW_DEFAULTS.pitfalls, noRenormalize: true });
    expect(notes.at(-1)).toBe(p);
    // Another preset puts back what this one's view does not set.
    await actions.loadPreset('blinn-phong');
    expect(store.state.view).toMatchObject({ layout: 'Phong | Blinn-Phong (4α)', wireframe: 'off', pitfalls: VIEW_DEFAULTS.pitfalls });
  });

  it('opens a link\'s scene and view, outside the history', async () => {
    const { store, actions, metas } = await setup();
    const scene = readScene({ mesh: { shape: 'cube' }, shading: 'flat', lights: [{ type: 'point', position: [1, 2, 3] }, { type: 'ambient' }] });
    const view = { ...VIEW_DEFAULTS, layout: 'flat | Gouraud', pitfalls: { ...VIEW_DEFAULTS.pitfalls, noMax: true }, lightsOff: [1], normalLines: 'face' };
    await actions.applyLink(stateToHash(scene, view));
    expect(store.state.scene).toEqual(scene);
    expect(store.state.view).toMatchObject({ layout: 'flat | Gouraud', lightsOff: [1], normalLines: 'face', pitfalls: { noMax: true } });
    expect(metas.at(-1)).toEqual({ history: 'none' });
    // An empty hash is the lecture's teapot.
    await actions.applyLink('');
    expect(store.state.scene).toEqual(defaultScene());
    expect(store.state.view.layout).toBe('single');
  });

  it('keeps the state as it was, and says why, for a bad link', async () => {
    const { store, actions, messages } = await setup();
    await actions.loadPreset('spot');
    const before = store.state;
    const good = sceneToHash(before.scene);
    for (const hash of ['#scene=%%%', `${good}&view=${Buffer.from('{"layout":"quad"}').toString('base64url')}`, `${good}&view=!!`, sceneToHash({ ...before.scene, shading: 'toon' })]) {
      messages.length = 0;
      await actions.applyLink(hash);
      expect(store.state, hash).toBe(before);
      expect(messages, hash).toHaveLength(1);
      expect(messages[0].title).toMatch(/link/);
      expect(messages[0].message).toMatch(/^link: /);
    }
    expect(messages[0].message).toMatch(/shading: expected one of/);
  });

  it('keeps the state when a link names a model that cannot be loaded', async () => {
    const { store, actions, messages } = await setup();
    const before = store.state;
    await actions.applyLink(sceneToHash(readScene({ mesh: { obj: 'missing.obj' } })));
    expect(store.state).toBe(before);
    expect(messages).toEqual([{ title: 'Cannot load missing.obj', message: 'missing.obj: no such model' }]);
  });

  it('opens a scene file\'s text, keeping the view; a bad one says which line or field and changes nothing', async () => {
    const { store, actions, messages } = await setup(defaultScene(), { layout: 'Gouraud | Phong', pitfalls: { ...VIEW_DEFAULTS.pitfalls, noMax: true } });
    const before = store.state;
    expect(await actions.openSceneText('{ "mesh": { "shape": "cube" }, \n "shading": "flat",, }', 'bad.json')).toBe(false);
    expect(await actions.openSceneText('{ "mesh": { "shape": "cube" }, "lights": [{ "type": "point" }] }', 'nolight.json')).toBe(false);
    expect(store.state).toBe(before);
    expect(messages.map((m) => m.title)).toEqual(['Cannot open bad.json', 'Cannot open nolight.json']);
    expect(messages[0].message).toMatch(/^bad\.json: line 2: not valid JSON/);
    expect(messages[1].message).toMatch(/^nolight\.json: lights\[0\]\.position/);
    expect(await actions.openSceneText('{ "mesh": { "shape": "cube" }, "shading": "gouraud" }', 'cube.json')).toBe(true);
    expect(store.state.scene).toEqual(readScene({ mesh: { shape: 'cube' }, shading: 'gouraud' }));
    expect(store.state.view).toMatchObject({ layout: 'Gouraud | Phong', pitfalls: { noMax: true } });
  });

  it('writes the scene file the reader reads back, switched-off lights included', async () => {
    const { store, actions } = await setup(readScene({ lights: [{ type: 'point', position: [1, 1, 1] }, { type: 'ambient' }] }), { lightsOff: [0] });
    const { view, ...scene } = readScene(actions.sceneFileText());
    expect(scene).toEqual(store.state.scene);
    expect(view.lightsOff).toEqual([0]);
  });

  it('reopens its scene file, in a fresh page, as it was: lights off, wireframe, markers, normals, layout', async () => {
    const lights = [{ type: 'point', position: [1, 1, 1] }, { type: 'spot', position: [0, 2, 1], aim: 'center', cutoff: 30 }, { type: 'ambient' }];
    const view = { lightsOff: [0, 2], wireframe: 'edges + vertices', markers: false, normalLines: 'vertex', layout: 'Gouraud | Phong', pitfalls: { ...VIEW_DEFAULTS.pitfalls, noMax: true } };
    const { store, actions } = await setup(readScene({ mesh: { shape: 'cube' }, lights }), view);
    const text = actions.sceneFileText();
    // A fresh page on another scene and view: the file brings back the one it was saved from.
    const fresh = await setup(defaultScene(), { layout: 'flat | Gouraud', wireframe: 'edges', lightsOff: [0] });
    expect(await fresh.actions.openSceneText(text, 'saved.json')).toBe(true);
    expect(fresh.store.state.scene).toEqual(store.state.scene);
    for (const key of LINK_VIEW_KEYS) expect(fresh.store.state.view[key], key).toEqual(store.state.view[key]);
    // The link of the reopened scene is the link of the scene saved.
    expect(stateToHash(fresh.store.state.scene, fresh.store.state.view)).toBe(stateToHash(store.state.scene, store.state.view));
  });

  it('carries the OBJ the user opened, so the scene reopens where that file was never opened', async () => {
    const { store, actions, messages } = await setup();
    const tetra = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n';
    await actions.openFile(new File([tetra], 'tetra.obj'));
    expect(messages).toEqual([]);
    const text = actions.sceneFileText();
    expect(JSON.parse(text).mesh).toEqual({ obj: 'tetra.obj', fit: true, text: tetra });
    const fresh = await setup();
    expect(await fresh.actions.openSceneText(text, 'tetra-scene.json')).toBe(true);
    expect(fresh.messages).toEqual([]);
    expect(fresh.store.state.scene).toEqual({ ...store.state.scene, mesh: { obj: 'tetra.obj', fit: true, winding: 'auto' } });
    expect(fresh.meshes.current.triangleCount).toBe(4);
    // Saved again from there, it still carries the file.
    expect(JSON.parse(fresh.actions.sceneFileText()).mesh.text).toBe(tetra);
    // Without the text, the fresh page cannot find the file (the link names it only).
    const other = await setup();
    expect(await other.actions.openSceneText(JSON.stringify({ mesh: { obj: 'tetra.obj' } }), 'named.json')).toBe(false);
    expect(other.messages[0].message).toMatch(/tetra\.obj: no such model/);
    // A bad embedded OBJ says where, and leaves the scene and the files as they were.
    const before = other.store.state;
    expect(await other.actions.openSceneText(JSON.stringify({ mesh: { obj: 'bad.obj', text: 'v 0 0 0\nf 1 2 3\n' } }), 'bad.json')).toBe(false);
    expect(other.store.state).toBe(before);
    expect(other.messages.at(-1).title).toBe('Cannot load bad.obj');
    expect(other.userFiles.has('bad.obj')).toBe(false);
  });

  it('keeps a preset\'s note and description only while the scene is that preset', async () => {
    const { store, actions } = await setup();
    const p = presetById('textbook-shadedSphere1');
    await actions.loadPreset(p.id);
    expect(actions.isPreset(p)).toBe(true);
    expect(JSON.parse(actions.sceneFileText()).description).toBe(p.teaches);
    // Orbiting and comparing the modes keep the lesson.
    store.commit({ scene: { camera: { eye: [1, 2, 3] }, shading: 'gouraud' } });
    expect(actions.isPreset(p)).toBe(true);
    await actions.changeMesh({ shape: 'tetrasphere', subdivisions: 2, fit: false }, { frame: true });
    expect(store.state.scene.mesh.shape).toBe('tetrasphere');
    expect(actions.isPreset(p)).toBe(false);
    expect('description' in JSON.parse(actions.sceneFileText())).toBe(false);
    await actions.loadPreset('lost-highlight');
    expect(actions.isPreset(p)).toBe(false);
    expect(actions.isPreset(presetById('lost-highlight'))).toBe(true);
    store.commit({ scene: { material: { alpha: 4 } } });
    expect(actions.isPreset(presetById('lost-highlight'))).toBe(false);
  });
});

describe('files and meshes', () => {
  const file = (name, text) => new File([text], name);

  it('refuses files that are not scenes or OBJ models, or too large, and changes nothing', async () => {
    const { store, actions, messages } = await setup();
    const before = store.state;
    await actions.openFile(file('notes.txt', 'hello'));
    await actions.openFile({ name: 'huge.json', size: SCENE_FILE_LIMIT + 1, text: async () => '{}' });
    await actions.openFile(null);
    expect(store.state).toBe(before);
    expect(messages.map((m) => m.title)).toEqual(['Cannot open notes.txt', 'Cannot open huge.json']);
    expect(messages[0].message).toMatch(/neither an \.obj file/);
    expect(messages[1].message).toMatch(/129\.0 MB; a scene file is a few hundred bytes of JSON, or as large as the OBJ file it carries \(the lab reads up to 129 MB\)/);
  });

  it('opens an OBJ file as the mesh, the camera framed to it; a bad one leaves the mesh and forgets the file', async () => {
    const { store, actions, messages, userFiles, meshes } = await setup();
    const tetra = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n';
    await actions.openFile(file('tetra.obj', tetra));
    expect(messages).toEqual([]);
    expect(store.state.scene.mesh).toEqual({ obj: 'tetra.obj', fit: true });
    expect(meshes.current.spec).toEqual({ obj: 'tetra.obj', fit: true });
    const wb = worldBounds(meshes.current.bounds, store.state.scene.transform);
    expect(store.state.scene.camera.at).toEqual(wb.center);
    const before = store.state;
    await actions.openFile(file('broken.obj', 'v 0 0 0\nf 1 2 3\n'));
    expect(store.state).toBe(before);
    expect(messages.map((m) => m.title)).toEqual(['Cannot load broken.obj']);
    expect(userFiles.has('broken.obj')).toBe(false);
    expect(userFiles.get('tetra.obj')).toBe(tetra);
    // Reset camera: back to the framed one.
    store.commit({ scene: { camera: { eye: [5, 5, 5] } } });
    actions.resetCamera();
    expect(store.state.scene.camera).toEqual(before.scene.camera);
    // The same name again, another mesh in it: the new one; then a broken one of that name: the
    // error, and the mesh as it was, read again from the text kept.
    const square = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n';
    await actions.openFile(file('tetra.obj', square));
    expect(messages.map((m) => m.title)).toEqual(['Cannot load broken.obj']);
    expect(meshes.prepared(store.state.scene).triangleCount).toBe(2);
    await actions.openFile(file('tetra.obj', 'v 0 0 0\nf 1 2 3\n'));
    expect(messages.map((m) => m.title)).toEqual(['Cannot load broken.obj', 'Cannot load tetra.obj']);
    expect(userFiles.get('tetra.obj')).toBe(square);
    expect(meshes.prepared(store.state.scene).triangleCount).toBe(2);
    store.commit({ scene: { normals: { weighting: 'angle' } } });
    expect(meshes.prepared(store.state.scene).triangleCount).toBe(2);
    await actions.openFile(file('tetra.obj', tetra));
    expect(meshes.prepared(store.state.scene).triangleCount).toBe(4);
  });
});

describe('a scene file\'s own pitfalls', () => {
  // scene.pitfalls: the lecture's mistakes a scene file asks for (the textbook's demos that do
  // not renormalize); the app must draw them, say so in the caption, and let the panel's toggle
  // switch them, as any pitfall.
  const drawn = (state) => panes(state).map((p) => p.pitfalls);

  it('are drawn and named in the caption when the scene is opened from the scenes menu', async () => {
    const { store, actions } = await setup();
    await actions.loadPreset('textbook-shadedSphere2');
    expect(readScene(presetById('textbook-shadedSphere2').scene).pitfalls.noRenormalize).toBe(true);
    expect(store.state.scene.shading).toBe('phong');
    expect(drawn(store.state)[0].noRenormalize).toBe(true);
    expect(store.state.view.pitfalls.noRenormalize).toBe(true); // the panel's toggle shows it
    expect(panes(store.state)[0].caption.formula).toMatch(/not renormalized/);
  });

  it('are drawn when opened from a file, on top of the toggles that were on', async () => {
    const { store, actions } = await setup(defaultScene(), { pitfalls: { ...VIEW_DEFAULTS.pitfalls, noSpecularGuard: true } });
    expect(await actions.openSceneText(JSON.stringify({ mesh: { shape: 'sphere' }, pitfalls: { noMax: true } }), 'nomax.json')).toBe(true);
    expect(drawn(store.state)[0]).toMatchObject({ noMax: true, noSpecularGuard: true, noRenormalize: false, modelMatrixNormals: false });
  });

  it('switch off with the toggle, and stay as the user left them through a link and the scene file', async () => {
    const { store, actions } = await setup();
    await actions.loadPreset('textbook-shadedSphere2');
    store.commit({ view: { pitfalls: { noRenormalize: false } } });
    expect(drawn(store.state)[0].noRenormalize).toBe(false);
    const hash = stateToHash(store.state.scene, store.state.view);
    await actions.applyLink(hash);
    expect(drawn(store.state)[0].noRenormalize).toBe(false);
    expect(readScene(actions.sceneFileText()).pitfalls.noRenormalize).toBe(false);
    store.commit({ view: { pitfalls: { noRenormalize: true, noMax: true } } });
    await actions.applyLink(stateToHash(store.state.scene, store.state.view));
    expect(drawn(store.state)[0]).toMatchObject({ noRenormalize: true, noMax: true });
    // The scene file draws in the CLI what the app draws.
    expect(readScene(actions.sceneFileText()).pitfalls).toEqual({ ...VIEW_DEFAULTS.pitfalls, noRenormalize: true, noMax: true });
  });
});
