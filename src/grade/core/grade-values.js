// The grading rule for a JavaScript exercise's results, in pure code: a student's function
// was called on one case (a mesh, a camera), and what it returned is held against what the
// lab's implementation returns, number by number, grouped into items (3 numbers a normal, 16 a
// matrix). The same shape of verdict as gradeImages.
//
//   gradeValues(student, reference, mistakes, { tolerance, item, label }) -> verdict
//
// `student` and `reference` are outcomes: { values: number[] } or { error: string, code? } (the
// call threw; `code` e.g. ERR_ACCESS_DENIED) or, for a case whose right answer is to throw,
// reference { throws: true }. NaN and ±Infinity travel as themselves (the sandbox encodes them).
// An item is right when each of its numbers is within tolerance.abs + tolerance.rel * |x| of the
// reference's; NaN is never right (unless the reference is NaN too).

import { withDiagnosis, progressScore } from './diagnosis.js';

const DEFAULT_VALUE_TOLERANCE = Object.freeze({ abs: 1e-5, rel: 1e-5, items: 0 });

const close = (a, b, t) => (Number.isNaN(b) ? Number.isNaN(a) : Math.abs(a - b) <= t.abs + t.rel * Math.abs(b));

const fmt = (x) => (Number.isNaN(x) ? 'NaN' : !Number.isFinite(x) ? (x > 0 ? 'Infinity' : '-Infinity') : Number(x.toPrecision(5)).toString());
const vec = (v) => `(${Array.from(v, fmt).join(', ')})`;

// A list of items as "3, 7 and 12" (at most five, then "and N more").
function listOf(indices, label) {
  const shown = indices.slice(0, 5).map(label);
  const more = indices.length - shown.length;
  return more > 0 ? `${shown.join(', ')} and ${more} more` : shown.length > 1 ? `${shown.slice(0, -1).join(', ')} and ${shown[shown.length - 1]}` : shown[0];
}

function matches_(values, reference, t) {
  if (!values || values.length !== reference.length) return false;
  for (let k = 0; k < values.length; k++) if (!close(values[k], reference[k], t)) return false;
  return true;
}

/** Whether `outcome` (a mistake's) passes as `reference`: the mistake does not show on this case. */
export function sameValues(outcome, reference, tolerance) {
  const t = { ...DEFAULT_VALUE_TOLERANCE, ...tolerance };
  return Boolean(outcome?.values && reference?.values) && matches_(outcome.values, reference.values, t);
}

/**
 * Grade one case. options.item: numbers per item (3 for normals, 16 for a matrix);
 * options.label(k): an item's name with what it was made from, for the example ("camera 3 (eye ...)");
 * options.short(k): its name alone, for the list of wrong ones ("camera 3"; default: label).
 */
export function gradeValues(student, reference, mistakes = [], { tolerance, item = 1, label = (k) => `item ${k}`, short = label, partialCredit = true, starter = null } = {}) {
  const t = { ...DEFAULT_VALUE_TOLERANCE, ...tolerance };
  // The sandbox's own verdicts (a time limit, a crash, too much output) are failures whatever was expected.
  if (student.harness) return { pass: false, score: 0, reason: student.code ?? 'failed', diagnosis: null, message: student.error };
  // The function could not be called (did not load, not exported), or was refused: no answer.
  if (student.structural || student.code === 'ERR_ACCESS_DENIED') {
    const refused = student.code === 'ERR_ACCESS_DENIED';
    return { pass: false, score: 0, reason: refused ? 'refused' : 'threw', diagnosis: null, message: refused ? `refused: ${student.error}. A submission may not read other files, write files or start processes.` : student.error };
  }
  if (reference.throws) {
    if (student.throwsEverywhere) return { pass: false, score: 0, reason: 'threw', diagnosis: null, message: `throws on every input, not only where there is no answer: ${student.error}` };
    if (student.error !== undefined) return { pass: true, score: 1, reason: null, diagnosis: null, message: `throws, as it should: ${student.error}` };
    if (student.type) return { pass: false, score: 0, reason: 'type', diagnosis: null, message: `should throw an Error (the input has no answer), but it returned ${student.type}` };
    const nonFinite = student.values?.some((x) => !Number.isFinite(x));
    return {
      pass: false, score: 0, reason: 'differs', diagnosis: null,
      message: `should throw an Error (the input has no answer), but it returned ${nonFinite ? 'numbers with NaN or Infinity among them' : 'numbers'}: a caller cannot tell them from a real answer`,
    };
  }
  if (student.error !== undefined) return { pass: false, score: 0, reason: 'threw', diagnosis: null, message: `threw: ${student.error}` };
  const want = reference.values;
  const got = student.values;
  if (!Array.isArray(got)) {
    return { pass: false, score: 0, reason: 'type', diagnosis: null, message: `returned ${student.type ?? 'something that is not an array of numbers'}; expected ${want.length} numbers (${want.length / item} × ${item})` };
  }
  if (got.length !== want.length) {
    return { pass: false, score: 0, reason: 'length', diagnosis: null, message: `returned ${got.length} numbers; expected ${want.length} (${want.length / item} × ${item})` };
  }
  const items = want.length / item;
  const wrong = [];
  let nan = 0;
  for (let k = 0; k < items; k++) {
    let ok = true;
    for (let j = k * item; j < (k + 1) * item; j++) {
      if (!close(got[j], want[j], t)) ok = false;
      if (Number.isNaN(got[j]) && !Number.isNaN(want[j])) nan++;
    }
    if (!ok) wrong.push(k);
  }
  // Progress from the starter's answer (none: as from one with every item wrong).
  const okAt = (values, k) => { for (let j = k * item; j < (k + 1) * item; j++) if (!close(values[j], want[j], t)) return false; return true; };
  const starterValues = Array.isArray(starter?.values) && starter.values.length === want.length ? starter.values : null;
  const wrongSet = new Set(wrong);
  let starterWrong = 0, gained = 0, broken = 0;
  for (let k = 0; k < items; k++) {
    if (!starterValues || !okAt(starterValues, k)) { starterWrong++; if (!wrongSet.has(k)) gained++; } else if (wrongSet.has(k)) broken++;
  }
  const asStarter = Boolean(starterValues) && matches_(got, starterValues, t);
  const measures = { items, wrong: wrong.length, nan, progress: { starterWrong, gained, broken } };
  if (wrong.length <= t.items) {
    return { pass: true, score: 1, reason: null, diagnosis: null, measures, message: `all ${items} ${items === 1 ? 'result is' : 'results are'} right (within ${t.abs} + ${t.rel}·|x|)` };
  }
  const matches = mistakes.filter((m) => m.outcome?.values && matches_(got, m.outcome.values, t)).map((m) => ({ id: m.id, name: m.name, slide: m.slide ?? null, explain: m.explain ?? null }));
  // The mistake agreeing with the student on the most of the items it gets wrong (for the hint).
  let nearest = null;
  for (const m of mistakes) {
    const mv = m.outcome?.values;
    if (!mv || mv.length !== got.length) continue;
    let agree = 0;
    for (const k of wrong) { let ok = true; for (let j = k * item; j < (k + 1) * item; j++) if (!close(got[j], mv[j], t)) ok = false; if (ok) agree++; }
    if (agree && (!nearest || agree > nearest.agree)) nearest = { id: m.id, agree };
  }
  const first = wrong[0];
  const example = `${label(first)}: got ${vec(got.slice(first * item, (first + 1) * item))}, expected ${vec(want.slice(first * item, (first + 1) * item))}`;
  const what = `${wrong.length} of ${items} wrong (${listOf(wrong, short)}); ${example}${nan ? `. ${nan} number${nan === 1 ? ' is' : 's are'} NaN` : ''}.`;
  return withDiagnosis({
    pass: false,
    score: partialCredit ? progressScore(gained, broken, starterWrong) : 0,
    reason: 'differs',
    asStarter, nearest,
    diagnosis: null, matches, measures, what,
  }, asStarter ? null : matches[0] ?? null);
}
