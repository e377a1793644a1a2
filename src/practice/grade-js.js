// A JavaScript exercise graded in the page: the student's module runs in a dedicated Worker
// (js-worker.js: no DOM, no page access, terminated at the time limit), their results are held
// against the lab's own implementation (src/normals.js, src/camera.js) with the pure core's
// gradeValues, and known mistakes are named across cases (diagnosis.js), as the batch grader
// does (src/node/grade.js gradeJs), with the same rules (src/grade/js.js): a call that hangs is
// charged to its case, and the calls after it are not run.
import { JS_SIZE_LIMIT, labCase, concatOutcomes, invisibleCases, stoppedOutcome, notRun, stoppedIn, caseVerdicts } from '../grade/js.js';
import { pointsEach } from '../grade/exercise.js';

const STARTUP_MS = 15_000;

/**
 * Run `modules` ({ file: text }) on `calls` in a fresh worker. Resolves { outcomes (per call,
 * undefined where it did not run), failure: null | { kind, message, call } }.
 */
export function runInWorker(modules, calls, { limitMs = 2000 } = {}) {
  return new Promise((resolve) => {
    const worker = new Worker(new URL('./js-worker.js', import.meta.url), { type: 'module' });
    const nonce = `${Math.random().toString(36).slice(2)}${Date.now().toString(36)}`;
    const outcomes = new Array(calls.length);
    let current = null;
    let done = false;
    const finish = (failure) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      worker.terminate();
      resolve({ outcomes, failure });
    };
    const stop = () => finish({ kind: 'timeout', message: `did not finish within ${limitMs / 1000} s and was stopped`, call: current });
    // The limit is the student's code's: it starts when the isolate is ready ({ load }), since
    // compiling QuickJS in a fresh worker can take seconds on a loaded machine.
    let timer = setTimeout(stop, limitMs + STARTUP_MS), started = false;
    worker.onmessage = ({ data }) => {
      if (!data || data.nonce !== nonce) return; // not the harness: the student's own postMessage
      if (typeof data.load === 'string' && !started) { started = true; clearTimeout(timer); timer = setTimeout(stop, limitMs); }
      if (typeof data.call === 'number') current = data.call;
      else if (typeof data.result === 'number') { outcomes[data.result] = data.outcome; current = null; }
      else if (data.done) finish(null);
      else if (data.failure) finish(data.failure); // the isolate's own time or memory limit
    };
    worker.onerror = (e) => { e.preventDefault?.(); finish({ kind: 'crash', message: `stopped before it finished (${e.message || 'an error outside any call'})`, call: current }); };
    worker.postMessage({ nonce, modules, calls, limitMs });
  });
}

/** The exercise's references: the lab's results per case, and each known mistake's. */
export async function prepareJsReferences(ex) {
  const cases = ex.cases.map((spec) => labCase(ex, spec));
  const mistakes = [];
  for (const m of ex.mistakes) {
    const file = ex.files[0];
    const flat = cases.flatMap((c, ci) => c.calls.map((args, k) => ({ ci, k, call: { file, name: ex.fn.name, args } })));
    const run = await runInWorker(m.files, flat.map((x) => x.call), { limitMs: 20_000 });
    if (run.failure) throw new Error(`the known mistake "${m.name}" did not run: ${run.failure.message}`);
    const outcomes = cases.map((c, ci) => concatOutcomes(flat.map((x, i) => (x.ci === ci ? run.outcomes[i] : null)).filter(Boolean)));
    mistakes.push({ ...m, outcomes });
  }
  return { cases, mistakes, invisible: invisibleCases(ex, cases, mistakes) };
}

function entry(name, max, verdict) {
  return { name, score: Math.round(verdict.score * max * 100) / 100, max, pass: verdict.pass, verdict };
}

/**
 * Grade the student's `files` on JS exercise `ex` with `refs` from prepareJsReferences:
 * { drawn: false, reason, message, messages: [{ line, message }], tests: [{ name, score, max, pass, verdict }] }.
 */
export async function gradeJs(ex, refs, files, { limitMs = 2000 } = {}) {
  const file = ex.files[0];
  const max = pointsEach(ex);
  const text = files[file];
  const all = (reason, message) => ({ drawn: false, reason, message, messages: [], tests: refs.cases.map((c) => entry(c.spec.name, max, { pass: false, score: 0, reason, diagnosis: null, message })) });
  if (typeof text !== 'string') return all('missing', `no ${file}: this exercise grades ${file}`);
  const bytes = new TextEncoder().encode(text).length;
  if (bytes > JS_SIZE_LIMIT) return all('file', `${file} is ${bytes.toLocaleString('en-US')} bytes; a submitted file may have at most ${JS_SIZE_LIMIT.toLocaleString('en-US')}`);
  const flat = refs.cases.flatMap((c, ci) => c.calls.map((args, k) => ({ ci, k, call: { file, name: ex.fn.name, args } })));
  const run = await runInWorker({ [file]: text }, flat.map((x) => x.call), { limitMs });
  const outcomes = run.outcomes.slice();
  if (run.failure) {
    const at = run.failure.call;
    const culprit = at !== null && at !== undefined ? flat[at] : null;
    const failed = stoppedOutcome(run.failure, culprit ? stoppedIn(ex, refs.cases[culprit.ci].spec.name) : `loading ${file}`);
    flat.forEach((x, i) => { if (!outcomes[i]) outcomes[i] = i === at || !culprit ? failed : notRun(failed); });
  }
  const studentOf = (ci) => concatOutcomes(flat.map((x, i) => (x.ci === ci ? outcomes[i] : null)).filter(Boolean));
  const verdicts = caseVerdicts(ex, refs, studentOf);
  const first = outcomes.find((o) => o?.structural) ?? null;
  // The editor marks each place an error names ("(at line N, column C)": where it was thrown), once.
  const marks = new Map();
  for (const o of outcomes) {
    const at = o?.error && /\(at line (\d+)(?:, column (\d+))?\)/.exec(o.error);
    if (at && !marks.has(at[1])) marks.set(at[1], { line: Number(at[1]), column: at[2] ? Number(at[2]) : null, severity: 'error', message: o.error.replace(/^not run: /, '') });
  }
  if (first && !marks.size) marks.set('top', { line: null, severity: 'error', message: first.error });
  return {
    drawn: !run.failure && !first,
    reason: run.failure ? (run.failure.kind === 'timeout' ? 'timeout' : run.failure.kind) : first ? 'threw' : null,
    message: run.failure ? `${outcomes.find((o) => o?.harness)?.error ?? run.failure.message}` : first ? first.error : null,
    messages: [...marks.values()],
    tests: refs.cases.map((c, ci) => entry(c.spec.name, max, verdicts[ci])),
  };
}
