// What the panel's folders share: the mirror of the state their lil-gui controllers are bound
// to (copied into in place, since the controllers hold references to its objects and arrays),
// and the notes under controllers.

const isObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

/** Copy `source` into `target` keeping every object and array `target` already has. */
export function assignInto(target, source) {
  for (const key of Object.keys(target)) if (!(key in source)) delete target[key];
  for (const key of Object.keys(source)) {
    const s = source[key], t = target[key];
    if (isObject(s) && isObject(t)) assignInto(t, s);
    else if (Array.isArray(s) && Array.isArray(t) && s.length === t.length) assignArray(t, s);
    else target[key] = s && typeof s === 'object' ? structuredClone(s) : s;
  }
}

function assignArray(t, s) {
  s.forEach((x, k) => {
    if (isObject(x) && isObject(t[k])) assignInto(t[k], x);
    else if (Array.isArray(x) && Array.isArray(t[k]) && x.length === t[k].length) assignArray(t[k], x);
    else t[k] = x && typeof x === 'object' ? structuredClone(x) : x;
  });
}

/** A note's text, written only when it changes (an empty one is hidden). */
export function showNote(el, text) {
  if (el.textContent !== text) el.textContent = text;
  el.hidden = !text;
}

/** A note element under a controller: <p class="lil-note" id=…>. */
export function noteAfter(controller, id) {
  const el = document.createElement('p');
  el.className = 'lil-note';
  el.id = id;
  controller.domElement.after(el);
  return el;
}
