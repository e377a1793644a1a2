// What a JavaScript exercise's function returned, as the grader holds it: { values } (a flat list
// of numbers) or { type } (why it is not one). One rule for the lab's own functions, the batch's
// sandbox (src/node/grade-js-child.js) and the page's worker (src/practice/js-worker.js).
//
// Imports nothing on purpose: the sandbox runs under Node's permission model and may read only
// its own script and this file (src/node/grade-sandbox.js), and the page's worker is a stranger's
// code's home with the network taken away.

// Kept when this module is first evaluated, before any student code runs (it may replace globals).
const isView = ArrayBuffer.isView;

/** The most elements a returned list may have. */
export const OUTCOME_LENGTH_LIMIT = 1e6;

const same = (x) => x;

/**
 * `result` as { values } or { type }. `encode(x)` turns each number into what travels (the
 * sandbox sends NaN and the infinities as strings, for JSON; the page keeps them as they are).
 */
export function outcomeOf(result, encode = same) {
  if (result !== null && typeof result === 'object' && typeof result.then === 'function') return { type: 'a Promise (return the array itself, not a promise)' };
  if (result === null || typeof result !== 'object' || typeof result.length !== 'number') {
    return { type: result === null ? 'null' : result === undefined ? 'undefined (nothing)' : typeof result === 'object' ? 'an object that is not an array' : `a ${typeof result}` };
  }
  const n = result.length;
  if (!(n >= 0 && n <= OUTCOME_LENGTH_LIMIT)) return { type: `an array of ${n} elements (too many)` };
  const values = new Array(n);
  for (let k = 0; k < n; k++) {
    const x = result[k];
    if (typeof x !== 'number') return { type: `an array whose element ${k} is ${Array.isArray(x) || isView(x) ? 'an array' : typeof x} (expected a flat list of numbers)` };
    values[k] = encode(x);
  }
  return { values };
}

/** A number as JSON carries it: NaN and the infinities as strings; and a list of them back. */
export const encodeNumber = (x) => (Number.isFinite(x) ? x : String(x));
export const decodeNumbers = (values) => values.map((x) => (typeof x === 'number' ? x : Number(x)));
