// Pointer and key input on the picture, through a fake canvas: a tap probes the pixel under it
// in its pane, a drag orbits (one gesture, one source), the wheel and + / − zoom by their factor,
// the arrows orbit by 5°; checked against angles and distances worked out here.
import { describe, it, expect } from 'vitest';
import { bindInput } from '../../src/app/input.js';
import { createStore } from '../../src/app/store.js';
import { VIEW_DEFAULTS } from '../../src/app/state.js';
import { readScene } from '../../src/scene/scene.js';

const RECT = { left: 10, top: 20, width: 400, height: 200 };

function setup(panes = 2) {
  const handlers = {};
  const canvas = {
    clientHeight: RECT.height,
    addEventListener: (type, fn) => { handlers[type] = fn; },
    setPointerCapture() {},
    getBoundingClientRect: () => RECT,
  };
  const store = createStore({ scene: readScene({}), view: { ...VIEW_DEFAULTS } });
  const probes = [], limits = [], sources = [];
  store.subscribe((s, p, meta) => sources.push(meta.source));
  bindInput({ canvas, store, meshes: { current: null }, panesCount: () => panes, onProbe: (p) => probes.push(p), onLimit: (l) => limits.push(l) });
  const ev = (type, o) => { const e = { pointerId: 1, button: 0, prevented: false, preventDefault() { this.prevented = true; }, ...o }; handlers[type](e); return e; };
  return { store, probes, limits, sources, ev };
}
const sub = (a, b) => a.map((x, i) => x - b[i]);
const angle = (a, b) => Math.acos(a.reduce((s, x, i) => s + x * b[i], 0) / (Math.hypot(...a) * Math.hypot(...b)));

describe('bindInput', () => {
  it('probes the pixel under a tap, in its pane\'s own 0..1 coordinates', () => {
    const { probes, ev, store } = setup(2);
    const before = store.state;
    ev('pointerdown', { clientX: RECT.left + 300, clientY: RECT.top + 50 });
    ev('pointermove', { clientX: RECT.left + 302, clientY: RECT.top + 51 }); // within the tap's slop
    ev('pointerup', { clientX: RECT.left + 302, clientY: RECT.top + 51 });
    // Pane 1 of 2 spans x 200..400: x 302 is (302 − 200) / 200 across it.
    expect(probes).toEqual([{ pane: 1, u: 0.51, v: 51 / 200 }]);
    expect(store.state).toBe(before); // a tap moves no camera
  });

  it('orbits on a drag, keeping the distance to the point looked at, all in one gesture, and probes nothing', () => {
    const { probes, ev, store, sources } = setup(1);
    const c0 = store.state.scene.camera;
    ev('pointerdown', { clientX: 100, clientY: 100 });
    for (let x = 110; x <= 150; x += 10) ev('pointermove', { clientX: x, clientY: 100 });
    ev('pointerup', { clientX: 150, clientY: 100 });
    const c1 = store.state.scene.camera;
    expect(probes).toEqual([]);
    expect(Math.hypot(...sub(c1.eye, c1.at))).toBeCloseTo(Math.hypot(...sub(c0.eye, c0.at)), 5); // float32 matrices
    // 50 px at 0.01 rad a pixel, about the up axis (the default view looks across it).
    expect(angle(sub(c1.eye, c1.at), sub(c0.eye, c0.at))).toBeCloseTo(0.5, 5);
    expect(new Set(sources).size).toBe(1);
  });

  it('zooms by exp(deltaY / 1000) a wheel turn, and + by 1/1.15', () => {
    const { ev, store } = setup(1);
    const d = () => { const c = store.state.scene.camera; return Math.hypot(...sub(c.eye, c.at)); };
    const d0 = d();
    expect(ev('wheel', { deltaY: 100 }).prevented).toBe(true);
    expect(d()).toBeCloseTo(d0 * Math.exp(0.1), 5);
    ev('keydown', { key: '+' });
    expect(d()).toBeCloseTo((d0 * Math.exp(0.1)) / 1.15, 5);
  });

  it('turns by 5° an arrow key, three times that with Shift, and stops at the mesh with a notice', () => {
    const { ev, store, limits } = setup(1);
    const v = () => { const c = store.state.scene.camera; return sub(c.eye, c.at); };
    const v0 = v();
    ev('keydown', { key: 'ArrowLeft' });
    expect(angle(v(), v0)).toBeCloseTo((5 * Math.PI) / 180, 6);
    const v1 = v();
    ev('keydown', { key: 'ArrowRight', shiftKey: true });
    expect(angle(v(), v1)).toBeCloseTo((15 * Math.PI) / 180, 6);
    for (let k = 0; k < 60; k++) ev('keydown', { key: '+' });
    expect(limits.at(-1)).toBe('near');
    expect(Math.hypot(...v())).toBeGreaterThan(1); // outside the (unit) bounding sphere
  });

  it('probes nothing when the pointer is cancelled', () => {
    const { probes, ev } = setup(1);
    ev('pointerdown', { clientX: 100, clientY: 100 });
    ev('pointercancel', { clientX: 100, clientY: 100 });
    expect(probes).toEqual([]);
  });
});
