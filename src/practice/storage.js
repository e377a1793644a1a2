// A student's work, kept in the browser (localStorage) per exercise: what they wrote survives a
// reload, a closed tab and a switch to another exercise. A browser that refuses storage (private
// mode, full quota) loses nothing on screen: the page says so and goes on.
//
//   shading-lab.practice.<exercise id> -> { "files": { "<name>": "<text>" }, "saved": <ms since 1970> }
//   shading-lab.practice-score.<exercise id> -> { "score": <points>, "max": <points> }, the last verdict's

const PREFIX = 'shading-lab.practice.';
const SCORE_PREFIX = 'shading-lab.practice-score.';

function store() {
  try { return globalThis.localStorage ?? null; } catch { return null; }
}

/** The saved files of exercise `id` (only the names in `names`, as text), or null. */
export function loadWork(id, names) {
  const s = store();
  if (!s) return null;
  let doc;
  try { doc = JSON.parse(s.getItem(PREFIX + id) ?? 'null'); } catch { return null; }
  const files = doc?.files;
  if (!files || typeof files !== 'object') return null;
  const out = {};
  for (const n of names) if (typeof files[n] === 'string') out[n] = files[n];
  return Object.keys(out).length ? out : null;
}

/** Save `files` for exercise `id`. Returns null, or the reason it could not be saved. */
export function saveWork(id, files) {
  const s = store();
  if (!s) return 'this browser keeps no local storage for this page: your work lasts only until the tab is closed';
  try {
    s.setItem(PREFIX + id, JSON.stringify({ files, saved: Date.now() }));
    return null;
  } catch (err) {
    return `your work could not be saved in this browser (${err.name === 'QuotaExceededError' ? 'its storage is full' : err.message}): download the submission to keep it`;
  }
}

/** Forget exercise `id`'s saved work and score (reset to the starter). */
export function clearWork(id) {
  try { store()?.removeItem(PREFIX + id); store()?.removeItem(SCORE_PREFIX + id); } catch { /* nothing saved, nothing to forget */ }
}

/** The last verdict's { score, max } of exercise `id`, or null. */
export function loadScore(id) {
  let doc;
  try { doc = JSON.parse(store()?.getItem(SCORE_PREFIX + id) ?? 'null'); } catch { return null; }
  return Number.isFinite(doc?.score) && Number.isFinite(doc?.max) && doc.max > 0 ? { score: doc.score, max: doc.max } : null;
}

/** Keep the last verdict's score of exercise `id` (null: none to keep); a refusal loses nothing shown. */
export function saveScore(id, result) {
  try {
    if (result) store()?.setItem(SCORE_PREFIX + id, JSON.stringify({ score: result.score, max: result.max }));
    else store()?.removeItem(SCORE_PREFIX + id);
  } catch { /* the list shows it until the tab closes */ }
}
