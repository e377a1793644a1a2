// The shortcuts' commits: Escape closes what the state says is open (a message, Auto's table:
// once boxes read from the DOM), and d brings back the map shown last.
import { describe, it, expect } from 'vitest';
import { keyActions } from '../../src/app/key-actions.js';
import { UI_META } from '../../src/app/ui-state.js';
import { createStore } from '../../src/app/store.js';
import { VIEW_DEFAULTS } from '../../src/app/state.js';
import { readScene } from '../../src/scene/scene.js';

describe('Escape as the shortcuts call it', () => {
  const setup = (view, narrow = false) => {
    const store = createStore({ scene: readScene({}), view: { ...VIEW_DEFAULTS, ...view } });
    const metas = [];
    store.subscribe((s, p, meta) => metas.push(meta));
    return { store, metas, keys: keyActions({ store, actions: {}, narrow: () => narrow }) };
  };

  it('closes a message held in the state, marked as a UI commit, then reports nothing left', () => {
    const { store, metas, keys } = setup({ message: { title: 'Cannot load x', text: '', from: 'mesh' } });
    expect(keys.escape()).toBe(true);
    expect(store.state.view.message).toBe(null);
    expect(metas).toEqual([UI_META]);
    expect(keys.escape()).toBe(false);
    expect(metas).toHaveLength(1);
  });

  it('closes Auto\'s table before the drawer on a phone', () => {
    const { store, keys } = setup({ autoResult: 'Auto: phong', panelOpen: true }, true);
    keys.escape();
    expect([store.state.view.autoResult, store.state.view.panelOpen]).toEqual([null, true]);
    keys.escape();
    expect(store.state.view.panelOpen).toBe(false);
  });

  it('switches the difference map back to the one shown last', () => {
    const { store, keys } = setup({ difference: 'off' });
    keys.toggleDifference();
    expect(store.state.view.difference).toBe('Gouraud vs Phong');
    store.commit({ view: { difference: 'flat vs Phong' } });
    keys.toggleDifference();
    expect(store.state.view.difference).toBe('off');
    keys.toggleDifference();
    expect(store.state.view.difference).toBe('flat vs Phong');
  });
});
