// The page's overlays and notes as state (the view's `message`, `notice`, `autoResult`, `help`,
// `chrome`, `probe`, `formulas`, `panelOpen`): the commits that show and hide them, and which
// one Escape closes. Pure: no DOM; the views draw them from the state (views.js layoutView).

/** Commits that change only these are marked so: the picture, the link and the explainer skip them. */
export const UI_META = Object.freeze({ ui: true });
const UI_KEYS = new Set(['message', 'notice', 'autoResult', 'probeAnchor']);

/** The meta for a commit of view `patch`: UI_META when it changes only what is shown around the picture. */
export const metaFor = (patch) => (Object.keys(patch).every((k) => UI_KEYS.has(k)) ? UI_META : {});

/** The view patch that shows a message `title` (with `err`'s text), shown by `from`. */
export function messageShown(title, err, from = null) {
  return { message: { title, text: err ? (err.message ?? String(err)) : '', from } };
}

/**
 * The view patch that hides the message, or null when none changes: any message (`from`
 * undefined: the user dismissed it), or only one that `from` showed — whatever succeeds later
 * takes back only its own message (a mesh that loads hides "Cannot load", never a bad link's).
 */
export function messageHidden(view, from) {
  if (!view.message) return null;
  if (from !== undefined && from !== view.message.from) return null;
  return { message: null };
}

/**
 * The view patch Escape makes, or null (nothing to close): it closes the topmost overlay —
 * help, a message, picture-only mode, the probe, the formulas, Auto's table, then the drawer
 * (only where the panel covers the picture, `narrow`).
 */
export function escapeChange(view, { narrow = false } = {}) {
  if (view.help) return { help: false };
  if (view.message) return { message: null };
  if (!view.chrome) return { chrome: true };
  if (view.probe) return { probe: null };
  if (view.formulas) return { formulas: false };
  if (view.autoResult !== null) return { autoResult: null };
  if (view.panelOpen && narrow) return { panelOpen: false };
  return null;
}

/** The formulas' toggle: opening them opens the panel they are in. */
export function formulasToggled(view) {
  return view.formulas ? { formulas: false } : { formulas: true, panelOpen: true };
}
