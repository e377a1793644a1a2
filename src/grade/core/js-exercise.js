// A JavaScript exercise's grading, wherever the student's code runs (the batch's sandbox,
// src/grade/batch/batch.js, or the page's worker, src/grade/page/grade-js.js): what the lab's own function
// answers on each case, how a case's calls become one result, what a call that hangs or crashes
// is charged with, and the verdicts. The caller runs the student's code; nothing here does.
import { faceNormals, vertexNormals } from '../../mesh/normals.js';
import { lookAtInverse } from '../../camera/camera.js';
import { caseCalls } from './js-cases.js';
import { outcomeOf } from './outcome.js';
import { gradeValues, sameValues } from './grade-values.js';

/** The lab's own implementations: what a JS exercise's results are held against. */
const LAB_FUNCTIONS = Object.freeze({ faceNormals, vertexNormals, lookAtInverse });

/** The most bytes a submitted JavaScript file may have. */
export const JS_SIZE_LIMIT = 256 * 1024;

/** The outcomes of a case's calls as one: their numbers in order, or the first failure. */
export function concatOutcomes(outcomes) {
  const bad = outcomes.find((o) => o.values === undefined);
  if (bad) return bad;
  return { values: outcomes.flatMap((o) => o.values) };
}

/** How a verdict names item k of a case: "camera 3 (eye (...), at (...), up (...))" or "face 3". */
function labelOf(ex, spec) {
  const per = ex.fn.per;
  if (ex.fn.args === 'camera') {
    const calls = caseCalls(spec, { args: 'camera' }).calls;
    const v = (a) => `(${a.map((x) => Number(x.toFixed(3))).join(', ')})`;
    return (k) => `${per} ${k} (eye ${v(calls[k][0])}, at ${v(calls[k][1])}, up ${v(calls[k][2])})`;
  }
  return (k) => `${per} ${k}`;
}

/**
 * One case of `ex` with the lab's answer: { spec, calls, expect, reference, label }. Throws
 * `case "...": the lab's fn throws on it` (or does not throw, where the case expects it to).
 */
export function labCase(ex, spec) {
  const fn = LAB_FUNCTIONS[ex.fn.name];
  if (!fn) throw new Error(`the lab has no function ${ex.fn.name} to grade against (${Object.keys(LAB_FUNCTIONS).join(', ')})`);
  const { calls, expect } = caseCalls(spec, { args: ex.fn.args });
  const outcomes = calls.map((args) => {
    try {
      const o = outcomeOf(fn(...args));
      return expect === 'throws' ? { error: 'returned', values: o.values } : o;
    } catch (err) {
      return expect === 'throws' ? { throws: true } : { error: err.message };
    }
  });
  if (outcomes.some((o) => o.error !== undefined)) throw new Error(`case "${spec.name}": the lab's ${ex.fn.name} ${expect === 'throws' ? 'does not throw' : 'throws'} on it`);
  return { spec, calls, expect, reference: concatOutcomes(outcomes), label: labelOf(ex, spec) };
}

/** Per case, the ids of the known mistakes ([{ id, outcomes: per case }]) that do not show there. */
export function invisibleCases(ex, cases, mistakes) {
  return cases.map((c, ci) => mistakes.filter((m) => (c.expect === 'throws' ? m.outcomes[ci].error !== undefined : sameValues(m.outcomes[ci], c.reference, ex.tolerance))).map((m) => m.id));
}

/**
 * A run that stopped (a call that hung, crashed, printed too much): the outcome charged to the
 * call it stopped in (`what`: "fn on the case "..."" or "loading file.js"), and, with `notRun`,
 * to the calls after it that it kept from running.
 */
export function stoppedOutcome(failure, what) {
  return { error: `${what} ${failure.message}`, code: failure.kind, harness: true };
}
export const notRun = (stopped) => ({ ...stopped, error: `not run: ${stopped.error}` });
export const stoppedIn = (ex, caseName) => `${ex.fn.name} on the case "${caseName}"`;

/**
 * The verdicts of `ex`'s cases (mistakes not yet named across cases): `refs` { cases (from
 * labCase), starter (outcomes per case), mistakes: [{ ...mistake, outcomes }] }, `studentOf(ci)`
 * the student's outcome on case ci.
 */
export function caseVerdicts(ex, refs, studentOf) {
  // A function that throws on every input does not "throw where there is no answer".
  const answersSomewhere = refs.cases.some((c, ci) => c.expect !== 'throws' && studentOf(ci).error === undefined);
  return refs.cases.map((c, ci) => {
    const student = { ...studentOf(ci) };
    if (c.expect === 'throws' && !answersSomewhere && student.error !== undefined) student.throwsEverywhere = true;
    const mistakes = refs.mistakes.map((m) => ({ ...m, outcome: m.outcomes[ci] }));
    if (c.expect === 'throws') {
      const v = gradeValues(student, { throws: true }, [], {});
      const starter = refs.starter?.[ci];
      const same = starter && (starter.error !== undefined ? student.error !== undefined : sameValues(student, starter, ex.tolerance));
      return v.pass || !same ? v : { ...v, asStarter: true, what: v.message };
    }
    return gradeValues(student, c.reference, mistakes, { tolerance: ex.tolerance, item: ex.fn.item, label: c.label, short: (k) => `${ex.fn.per} ${k}`, partialCredit: ex.partialCredit, starter: refs.starter?.[ci] });
  });
}
