// The probe's anchor lives in the state: read once per change (a frame that reads the same
// pixel again commits nothing, so the picture's redraw after it ends), and when only the
// canvas's size changes the probe moves to where its point now lies.
import { describe, it, expect } from 'vitest';
import { createProbeView } from '../../src/app/probe-view.js';
import { createStore } from '../../src/app/store.js';
import { VIEW_DEFAULTS } from '../../src/app/state.js';
import { UI_META } from '../../src/app/ui-state.js';
import { readScene } from '../../src/scene/scene.js';

function setup(view = {}) {
  const store = createStore({ scene: readScene({}), view: { ...VIEW_DEFAULTS, ...view } });
  const picture = { size: { width: 400, height: 200 } };
  const box = { hidden: true, scrollTop: 5 }, text = { textContent: '' };
  const metas = [];
  store.subscribe((s, p, meta) => metas.push(meta));
  // No CPU mesh: the probe reads no surface and anchors on its ray.
  const probe = createProbeView({ store, meshes: { current: null }, picture, box, text });
  return { store, picture, box, metas, probe };
}

describe('createProbeView', () => {
  it('commits the anchor once for a reading, as a UI commit, and nothing when it reads the same again', () => {
    const { store, box, metas, probe } = setup({ probe: { pane: 0, u: 0.3, v: 0.4 } });
    probe.refresh();
    expect(box.hidden).toBe(false);
    expect(store.state.view.probeAnchor.size).toEqual({ width: 400, height: 200 });
    expect(metas).toEqual([UI_META]);
    probe.refresh();
    probe.refresh();
    expect(metas).toHaveLength(1);
    store.commit({ view: { probe: null } });
    probe.refresh();
    expect(store.state.view.probeAnchor).toBe(null);
    expect(box.hidden).toBe(true);
    probe.refresh();
    expect(metas).toHaveLength(3); // the close and the anchor dropped, nothing more
  });

  it('follows its point when only the width changes: u scales about the centre by the old aspect over the new', () => {
    const { store, picture, probe } = setup({ probe: { pane: 0, u: 0.3, v: 0.4 } });
    probe.refresh();
    picture.size = { width: 300, height: 200 };
    probe.keepOnPoint(picture.size);
    // Same fovy, aspect 2 → 1.5: x_ndc' = x_ndc · 2 / 1.5; the height, hence v, is unchanged.
    const { u, v, pane } = store.state.view.probe;
    expect(pane).toBe(0);
    expect(u).toBeCloseTo(0.5 - 0.2 * (2 / 1.5), 6); // gl-matrix inverts in float32;
    expect(v).toBeCloseTo(0.4, 6);
  });

  it('stays on its pixel when the camera moved too', () => {
    const { store, probe } = setup({ probe: { pane: 0, u: 0.3, v: 0.4 } });
    probe.refresh();
    store.commit({ scene: { camera: { eye: [0, 1, 6] } } });
    probe.keepOnPoint({ width: 300, height: 200 });
    expect(store.state.view.probe).toEqual({ pane: 0, u: 0.3, v: 0.4 });
  });

  it('opens the panel after reading, and scrolls its box to the top', () => {
    const { store, box, probe } = setup({ panelOpen: false });
    probe.open({ pane: 0, u: 0.5, v: 0.5 });
    expect(store.state.view).toMatchObject({ probe: { pane: 0, u: 0.5, v: 0.5 }, panelOpen: true });
    expect(store.state.view.probeAnchor.point).toHaveLength(3);
    expect(box.scrollTop).toBe(0);
  });
});
