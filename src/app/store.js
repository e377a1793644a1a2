// The app's one state: the scene (the scene file's plain data, src/scene/scene.js) and the view (what
// is shown of it and how), in one frozen object that only `commit` replaces. Every view of the
// page (canvas, captions, URL, panel, probe, GLSL listing) subscribes and derives itself from
// the state it is handed; none keeps a copy it edits.
//
//   const store = createStore({ scene, view });
//   store.commit({ scene: { shading: 'gouraud' } });              // a patch, merged deeply
//   store.commit((draft) => { draft.scene.lights.push(L); });       // or an edit of a draft
//   store.subscribe((state, previous, meta) => { ... });
//
// `meta` travels with a commit to the subscribers: `source` names what made the change (the URL
// view groups a drag's commits into one history entry by it), `history: 'none'` keeps the
// change out of the history (Back and Forward themselves), `ui: true` marks a change of what is
// shown around the picture only (a message, a notice: ui-state.js), which the picture, the URL
// and the explainer skip.

function isObject(v) {
  return v !== null && typeof v === 'object' && !Array.isArray(v) && !ArrayBuffer.isView(v);
}

/** Merge `patch` into `target` (a draft): objects merge key by key, arrays and values replace. */
function merge(target, patch) {
  for (const key of Object.keys(patch)) {
    const v = patch[key];
    if (isObject(v) && isObject(target[key])) merge(target[key], v);
    else target[key] = isObject(v) || Array.isArray(v) ? structuredClone(v) : v;
  }
  return target;
}

function deepFreeze(v) {
  if (v && typeof v === 'object' && !ArrayBuffer.isView(v) && !Object.isFrozen(v)) {
    Object.freeze(v);
    for (const key of Object.keys(v)) deepFreeze(v[key]);
  }
  return v;
}

export function createStore(initial) {
  let state = deepFreeze(structuredClone(initial));
  const listeners = new Set();
  let notifying = false;
  const queue = [];

  function commit(change, meta = {}) {
    const draft = structuredClone(state);
    const result = typeof change === 'function' ? change(draft, state) : merge(draft, change);
    const next = deepFreeze(result && result !== draft && typeof change === 'function' ? result : draft);
    const previous = state;
    state = next;
    // A subscriber that commits (a view correcting the state) is heard after the current round,
    // so every subscriber sees the commits in order.
    queue.push([next, previous, meta]);
    if (notifying) return state;
    notifying = true;
    try {
      while (queue.length) {
        const [s, p, m] = queue.shift();
        for (const fn of [...listeners]) fn(s, p, m);
      }
    } finally {
      notifying = false;
    }
    return state;
  }

  return {
    get state() { return state; },
    commit,
    subscribe(fn) { listeners.add(fn); return () => listeners.delete(fn); },
  };
}
