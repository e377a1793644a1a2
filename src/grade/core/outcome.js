// What a JavaScript exercise's function returned, as the grader holds it: { values } (a flat list
// of numbers) or { type } (why it is not one). One rule for the lab's own functions and for the
// student's, which run in the isolate (src/grade/core/js-isolate.js): the isolate evaluates the source of
// resultShape and elementType inside QuickJS, so they are written once, here.
//
// Imports nothing on purpose: the page's isolate worker and the batch's sandbox thread load it.

/** The most elements a returned list may have. */
export const OUTCOME_LENGTH_LIMIT = 1e6;

// Self-contained (they use only their arguments): src/grade/core/js-isolate.js evaluates their source in
// the student's isolate, where the globals are the student's to replace.

/** The number of elements `result` has as a list of numbers, or what it is instead (a string). */
export function resultShape(result, isView, limit) {
  if (result !== null && typeof result === 'object' && typeof result.then === 'function') return 'a Promise (return the array itself, not a promise)';
  if (result === null || typeof result !== 'object' || typeof result.length !== 'number') {
    return result === null ? 'null' : result === undefined ? 'undefined (nothing)' : typeof result === 'object' ? 'an object that is not an array' : `a ${typeof result}`;
  }
  const n = result.length;
  if (!(n >= 0 && n <= limit && n % 1 === 0)) return `an array of ${n} elements${n > limit ? ' (too many)' : ''}`;
  return n;
}

/** What element k, `x`, is when it is not a number. */
export function elementType(x, k, isView, isArray) {
  return `an array whose element ${k} is ${isArray(x) || isView(x) ? 'an array' : typeof x} (expected a flat list of numbers)`;
}

/** `result` (the lab's own functions': trusted code) as { values } or { type }. */
export function outcomeOf(result) {
  const n = resultShape(result, ArrayBuffer.isView, OUTCOME_LENGTH_LIMIT);
  if (typeof n === 'string') return { type: n };
  const values = new Array(n);
  for (let k = 0; k < n; k++) {
    const x = result[k];
    if (typeof x !== 'number') return { type: elementType(x, k, ArrayBuffer.isView, Array.isArray) };
    values[k] = x;
  }
  return { values };
}

/** Numbers as JSON carried them (NaN and the infinities as strings) back to numbers. */
export const decodeNumbers = (values) => values.map((x) => (typeof x === 'number' ? x : Number(x)));
