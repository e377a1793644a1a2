// The URL as a view of the state: everything that changes the picture (url-state.js) written
// into the hash a moment after each change. A burst of commits from one source (a drag, a
// slider, a wheel turn) is one history entry; a change from somewhere else is a new one, so
// Back and Forward step between views, not between frames. Back and Forward themselves apply
// the link's state (`onLink`), which commits with history: 'none'.
import { stateToHash } from './url-state.js';

const DELAY_MS = 200;

export function createUrlView({ store, onLink }) {
  let timer = 0;
  let lastSource = null;
  let lastWrite = 0;
  let burstSource = null;
  let written = location.hash;

  function write() {
    timer = 0;
    const { scene, view } = store.state;
    const hash = stateToHash(scene, view);
    if (hash === written || hash === location.hash) { written = location.hash; return; }
    const now = performance.now();
    // The same gesture or control still moving: the entry it made is updated, not added.
    const sameBurst = burstSource !== null && burstSource === lastSource && now - lastWrite < 1500;
    if (sameBurst) history.replaceState(null, '', hash);
    else history.pushState(null, '', hash);
    lastSource = burstSource;
    burstSource = null;
    lastWrite = now;
    written = hash;
  }

  store.subscribe((state, previous, meta) => {
    if (meta.ui) return; // what is shown around the picture is not in the link
    if (meta.history === 'none') { written = stateToHash(state.scene, state.view); return; }
    // A change the link does not hold (the probe, the panel) writes nothing.
    if (!timer && stateToHash(state.scene, state.view) === written) return;
    // Two sources in one burst: a new entry.
    burstSource = burstSource === null || burstSource === (meta.source ?? null) ? (meta.source ?? `commit${performance.now()}`) : `mixed${performance.now()}`;
    clearTimeout(timer);
    timer = setTimeout(write, DELAY_MS);
  });

  window.addEventListener('popstate', () => {
    clearTimeout(timer);
    timer = 0;
    burstSource = null;
    lastSource = null;
    written = location.hash;
    onLink(location.hash);
  });

  return {
    /** Write a pending change now (a link about to be copied). */
    flush() { if (timer) { clearTimeout(timer); write(); } },
  };
}
