// The lil-gui panel, a view of the state like any other: its controls are bound to a mutable
// mirror of the state (`model`), every edit is a commit, and every commit (from anywhere: keys,
// orbit, Back) is copied back into the mirror and shown. One builder per folder (panel-*.js),
// in the panel's order; folders whose shape depends on the state are rebuilt when it changes.
import GUI from 'lil-gui';
import { assignInto } from './panel-model.js';
import { scenesFolder } from './panel-scenes.js';
import { meshFolder } from './panel-mesh.js';
import { transformFolder, materialFolder } from './panel-material.js';
import { lightsFolder } from './panel-lights.js';
import { cameraFolder } from './panel-camera.js';
import { viewFolder } from './panel-view.js';
import { pitfallsFolder } from './panel-pitfalls.js';

export function createPanel({ store, host, actions, meshChoices }) {
  const model = { scene: structuredClone(store.state.scene), view: structuredClone(store.state.view) };
  const ui = {};
  const gui = new GUI({ container: host, title: 'Shading lab' });
  const ctx = {
    store, gui, model, ui, actions,
    commitScene: (patch, source) => store.commit({ scene: patch }, { source: `panel:${source}` }),
    commitView: (patch, source) => store.commit({ view: patch }, { source: `panel:${source}` }),
    refreshDisplays: () => refreshDisplays(),
  };
  const scenes = scenesFolder(ctx);
  const mesh = meshFolder(ctx, meshChoices);
  transformFolder(ctx);
  const folders = [mesh, materialFolder(ctx), lightsFolder(ctx), cameraFolder(ctx), viewFolder(ctx)];
  const pitfalls = pitfallsFolder(ctx);

  function sync(state) {
    assignInto(model.scene, structuredClone(state.scene));
    assignInto(model.view, structuredClone(state.view));
    for (const f of folders) f.sync(state);
    scenes.sync(state);
    refreshDisplays();
  }

  // Show each controller's value when it changed since it was last shown: a commit (a drag, a
  // key) changes one or two values; writing every controller's input also resets a number half
  // typed into another field.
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

  sync(store.state);

  return {
    gui,
    /** Show the preset's one-line lesson (or nothing); it goes when the scene stops being the preset. */
    setPresetNote: (preset) => scenes.showPreset(preset),
    setPitfallEffects: (effects, size = null) => pitfalls.setEffects(effects, size),
    /** Open the folder titled `title` (a preset, a message pointing at it). */
    openFolder(title) { gui.foldersRecursive().find((f) => f._title === title)?.open(); },
    refresh() { sync(store.state); },
  };
}
