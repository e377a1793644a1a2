// What each keyboard shortcut (shortcuts.js) commits: a mode, a layout, a toggle of the view,
// and Escape, which closes the topmost overlay as the state says (ui-state.js escapeChange).
import { VIEW_LAYOUTS, WIREFRAMES, modeChange, specularChange } from './state.js';
import { escapeChange, metaFor } from './ui-state.js';

const next = (list, x) => list[(list.indexOf(x) + 1) % list.length];

export function keyActions({ store, actions, narrow }) {
  const v = () => store.state.view;
  const commitView = (patch) => store.commit({ view: patch });
  const toggle = (key) => () => commitView({ [key]: !v()[key] });
  // The map d switches on: the one shown last (Gouraud vs Phong at first).
  let lastMap = v().difference !== 'off' ? v().difference : 'Gouraud vs Phong';
  store.subscribe((state) => { if (state.view.difference !== 'off') lastMap = state.view.difference; });
  return {
    mode: (m) => store.commit(modeChange(store.state, m)),
    toggleSpecular: () => store.commit(specularChange(store.state, store.state.scene.material.specular === 'phong' ? 'blinn-phong' : 'phong')),
    cycleLayout: () => commitView({ layout: next(Object.keys(VIEW_LAYOUTS), v().layout) }),
    toggleDifference: () => commitView({ difference: v().difference === 'off' ? lastMap : 'off' }),
    toggleMarkers: toggle('markers'),
    cycleWireframe: () => commitView({ wireframe: next(WIREFRAMES, v().wireframe) }),
    toggleGlsl: toggle('glsl'),
    togglePanel: toggle('panelOpen'),
    toggleChrome: toggle('chrome'),
    resetCamera: () => actions.resetCamera(),
    screenshot: () => actions.screenshot(),
    help: toggle('help'),
    escape() {
      const patch = escapeChange(v(), { narrow: narrow() });
      if (patch) store.commit({ view: patch }, metaFor(patch));
      return patch !== null;
    },
  };
}
