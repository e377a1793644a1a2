// The URL as a view: a change that the link holds is written a moment later, a burst of commits
// from one source is one history entry, a change from elsewhere a new one; what the link does not
// hold (the probe, a message) writes nothing; Back and Forward hand the link to `onLink`.
import { describe, it, expect, beforeEach, afterEach, vi } from 'vitest';
import { createUrlView } from '../../src/app/url-view.js';
import { stateToHash } from '../../src/app/url-state.js';
import { createStore } from '../../src/app/store.js';
import { VIEW_DEFAULTS } from '../../src/app/state.js';
import { UI_META } from '../../src/app/ui-state.js';
import { readScene } from '../../src/scene/scene.js';

let now = 0, entries, listeners;
beforeEach(() => {
  vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout'] });
  now = 0;
  entries = [];
  listeners = {};
  globalThis.location = { hash: '' };
  globalThis.history = {
    pushState: (s, t, hash) => { entries.push(['push', hash]); location.hash = hash; },
    replaceState: (s, t, hash) => { entries.push(['replace', hash]); location.hash = hash; },
  };
  globalThis.window = { addEventListener: (type, fn) => { listeners[type] = fn; } };
  vi.spyOn(performance, 'now').mockImplementation(() => now);
});
afterEach(() => {
  vi.useRealTimers();
  vi.restoreAllMocks();
  delete globalThis.location; delete globalThis.history; delete globalThis.window;
});

function setup() {
  const store = createStore({ scene: readScene({}), view: { ...VIEW_DEFAULTS } });
  const links = [];
  location.hash = stateToHash(store.state.scene, store.state.view); // a page opened from its link
  createUrlView({ store, onLink: (hash) => links.push(hash) });
  const wait = (ms) => { now += ms; vi.advanceTimersByTime(ms); };
  return { store, links, wait, hash: () => stateToHash(store.state.scene, store.state.view) };
}

describe('createUrlView', () => {
  it('writes a change 200 ms after the last commit of a burst, as one entry', () => {
    const { store, wait, hash } = setup();
    for (const alpha of [20, 30, 50]) { store.commit({ scene: { material: { alpha } } }, { source: 'panel:alpha' }); wait(50); }
    expect(entries).toEqual([]);
    wait(200);
    expect(entries).toEqual([['push', hash()]]);
  });

  it('updates the entry while the same control keeps moving, and adds one for another source', () => {
    const { store, wait, hash } = setup();
    store.commit({ scene: { material: { alpha: 20 } } }, { source: 'panel:alpha' });
    wait(300);
    store.commit({ scene: { material: { alpha: 40 } } }, { source: 'panel:alpha' });
    wait(300);
    const second = hash();
    store.commit({ view: { layout: 'flat | Gouraud' } }, { source: 'panel:layout' });
    wait(300);
    expect(entries.map((e) => e[0])).toEqual(['push', 'replace', 'push']);
    expect(entries[1][1]).toBe(second);
    expect(entries[2][1]).toBe(hash());
  });

  it('writes nothing for what the link does not hold, nor for a UI commit', () => {
    const { store, wait } = setup();
    store.commit({ view: { probe: { pane: 0, u: 0.5, v: 0.5 } } }, { source: 'probe' });
    store.commit({ view: { message: { title: 't', text: '', from: null } } }, UI_META);
    wait(1000);
    expect(entries).toEqual([]);
  });

  it('keeps a UI commit in the middle of a drag from splitting its entry', () => {
    const { store, wait } = setup();
    store.commit({ scene: { material: { alpha: 20 } } }, { source: 'panel:alpha' });
    wait(300);
    store.commit({ scene: { material: { alpha: 40 } } }, { source: 'panel:alpha' });
    store.commit({ view: { notice: 'Closest zoom' } }, UI_META);
    wait(300);
    expect(entries.map((e) => e[0])).toEqual(['push', 'replace']);
  });

  it('hands Back and Forward\'s link to onLink, and writes nothing for the commit that applies it', () => {
    const { store, links, wait } = setup();
    location.hash = '#s=abc';
    listeners.popstate();
    expect(links).toEqual(['#s=abc']);
    store.commit({ view: { layout: 'flat | Gouraud' } }, { history: 'none' });
    wait(1000);
    expect(entries).toEqual([]);
  });
});
