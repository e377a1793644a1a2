// The app's one store: a frozen { scene, view } that only commit replaces, subscribers told of
// every commit in order (also of commits a subscriber makes while being told).
import { describe, it, expect } from 'vitest';
import { createStore } from '../../src/app/store.js';

const initial = () => ({
  scene: { shading: 'phong', material: { ka: [0.5, 0.5, 0.5], alpha: 10 }, lights: [{ type: 'point', position: [0, 0, 1] }] },
  view: { layout: 'single', pitfalls: { noMax: false, noRenormalize: false }, probe: null, lightsOff: [] },
});

describe('createStore', () => {
  it('keeps its own frozen copy of the initial state', () => {
    const init = initial();
    const store = createStore(init);
    init.scene.shading = 'flat';
    init.scene.lights[0].position[0] = 9;
    expect(store.state.scene.shading).toBe('phong');
    expect(store.state.scene.lights[0].position).toEqual([0, 0, 1]);
    expect(Object.isFrozen(store.state)).toBe(true);
    expect(Object.isFrozen(store.state.scene.lights[0].position)).toBe(true);
    expect(() => { store.state.scene.shading = 'flat'; }).toThrow(TypeError); // modules are strict
    expect(() => store.state.scene.lights.push({})).toThrow(TypeError);
  });

  it('merges a patch deeply: objects key by key, arrays and values replaced', () => {
    const store = createStore(initial());
    const before = store.state;
    const after = store.commit({ scene: { material: { alpha: 32 } }, view: { pitfalls: { noMax: true }, lightsOff: [0] } });
    expect(after).toBe(store.state);
    expect(after).not.toBe(before);
    expect(after.scene.material).toEqual({ ka: [0.5, 0.5, 0.5], alpha: 32 }); // ka kept
    expect(after.view.pitfalls).toEqual({ noMax: true, noRenormalize: false });
    expect(after.view.lightsOff).toEqual([0]);
    // An array is replaced, not merged element by element.
    store.commit({ scene: { material: { ka: [0.1] } } });
    expect(store.state.scene.material.ka).toEqual([0.1]);
    // The previous state is untouched and still frozen.
    expect(before.scene.material.alpha).toBe(10);
    expect(before.view.pitfalls.noMax).toBe(false);
    expect(Object.isFrozen(after.view.pitfalls)).toBe(true);
  });

  it('replaces null with an object and an object with null', () => {
    const store = createStore(initial());
    store.commit({ view: { probe: { pane: 0, u: 0.5, v: 0.25 } } });
    expect(store.state.view.probe).toEqual({ pane: 0, u: 0.5, v: 0.25 });
    store.commit({ view: { probe: null } });
    expect(store.state.view.probe).toBe(null);
  });

  it('copies what a patch holds: editing the patch afterwards changes nothing', () => {
    const store = createStore(initial());
    const light = { type: 'point', position: [1, 2, 3] };
    const lights = [light];
    store.commit({ scene: { lights } });
    light.position[0] = 99;
    lights.push({ type: 'ambient' });
    expect(store.state.scene.lights).toEqual([{ type: 'point', position: [1, 2, 3] }]);
    expect(Object.isFrozen(store.state.scene.lights[0])).toBe(true);
  });

  it('applies an edit of a draft, or takes the object the edit returns', () => {
    const store = createStore(initial());
    const before = store.state;
    store.commit((draft, current) => {
      expect(current).toBe(before);
      expect(Object.isFrozen(draft)).toBe(false);
      draft.scene.lights.push({ type: 'ambient' });
      draft.view.layout = 'Gouraud | Phong';
    });
    expect(store.state.scene.lights.map((L) => L.type)).toEqual(['point', 'ambient']);
    expect(store.state.view.layout).toBe('Gouraud | Phong');
    expect(before.scene.lights).toHaveLength(1);
    store.commit(() => ({ scene: { shading: 'flat', lights: [] }, view: { layout: 'single' } }));
    expect(store.state).toEqual({ scene: { shading: 'flat', lights: [] }, view: { layout: 'single' } });
    expect(Object.isFrozen(store.state.scene.lights)).toBe(true);
  });

  it('commits nothing, and tells no one, when the edit throws', () => {
    const store = createStore(initial());
    const before = store.state;
    const heard = [];
    store.subscribe((s) => heard.push(s));
    expect(() => store.commit((d) => { d.scene.shading = 'flat'; throw new Error('bad'); })).toThrow('bad');
    expect(store.state).toBe(before);
    expect(heard).toEqual([]);
  });

  it('tells every subscriber (state, previous, meta), until it unsubscribes', () => {
    const store = createStore(initial());
    const a = [], b = [];
    const offA = store.subscribe((s, p, m) => a.push([s, p, m]));
    store.subscribe((s, p, m) => b.push([s.scene.shading, p.scene.shading, m]));
    const s0 = store.state;
    const s1 = store.commit({ scene: { shading: 'gouraud' } }, { source: 'key', history: 'none' });
    expect(a).toEqual([[s1, s0, { source: 'key', history: 'none' }]]);
    expect(a[0][0]).toBe(s1);
    expect(a[0][1]).toBe(s0);
    store.commit({ scene: { shading: 'flat' } });
    expect(b).toEqual([['gouraud', 'phong', { source: 'key', history: 'none' }], ['flat', 'gouraud', {}]]);
    offA();
    store.commit({ scene: { shading: 'phong' } });
    expect(a).toHaveLength(2);
    expect(b).toHaveLength(3);
  });

  it('hears a commit made by a subscriber after the current round, so all see the commits in order', () => {
    const store = createStore(initial());
    const seen = { first: [], second: [] };
    // The first subscriber corrects the state (as a view clamping a value would).
    store.subscribe((s) => {
      seen.first.push(s.scene.material.alpha);
      if (s.scene.material.alpha > 100) store.commit({ scene: { material: { alpha: 100 } } }, { source: 'clamp' });
    });
    store.subscribe((s, p, m) => seen.second.push([p.scene.material.alpha, s.scene.material.alpha, m.source ?? null]));
    const returned = store.commit({ scene: { material: { alpha: 500 } } }, { source: 'slider' });
    expect(seen.first).toEqual([500, 100]);
    // The second subscriber hears 10 -> 500 before 500 -> 100, never the correction first.
    expect(seen.second).toEqual([[10, 500, 'slider'], [500, 100, 'clamp']]);
    expect(store.state.scene.material.alpha).toBe(100);
    expect(returned.scene.material.alpha).toBe(100);
    // And a later commit is delivered normally again.
    store.commit({ scene: { material: { alpha: 20 } } });
    expect(seen.second.at(-1)).toEqual([100, 20, null]);
  });
});
