// A JavaScript exercise graded in the page: the student's module runs in a dedicated Worker
// (js-worker.js: no DOM, no page access, terminated at the time limit), their results are held
// against the lab's own implementation (src/mesh/normals.js, src/camera/camera.js) with the pure core's
// gradeValues, and known mistakes are named across cases, by the grading core the batch grader
// calls too (src/grade/core/grade.js): a call that hangs is charged to its case, the function's calls
// after it are not run.
import { JS_SIZE_LIMIT } from '../core/js-exercise.js';
import { jsReferences, jsTests, jsCalls, perCase, runCalls, stoppedAt, failAll } from '../core/grade.js';
import { gradedFiles } from '../core/exercise.js';

const STARTUP_MS = 15_000;

/**
 * Run `modules` ({ file: text }) on `calls` in a fresh worker. Resolves { outcomes (per call,
 * undefined where it did not run), failure: null | { kind, message, call } }.
 */
function runInWorker(modules, calls, { limitMs = 2000 } = {}) {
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

/** The exercise's references (core.jsReferences), the starter and the mistakes run in workers. */
export function prepareJsReferences(ex) {
  return jsReferences(ex, (modules, calls) => runInWorker(modules, calls, { limitMs: 20_000 }));
}

/**
 * Grade the student's `files` on JS exercise `ex` with `refs` from prepareJsReferences:
 * { drawn, reason, message, messages: [{ line, severity, message }], tests: [{ name, score, max, pass, verdict }] }.
 */
export async function gradeJs(ex, refs, files, { limitMs = 2000 } = {}) {
  const file = ex.files[0];
  const text = files[file];
  const all = (reason, message) => ({ drawn: false, reason, message, messages: [], tests: failAll(ex, reason, message) });
  if (typeof text !== 'string') return all('missing', `no ${file}: this exercise grades ${file}`);
  const bytes = new TextEncoder().encode(text).length;
  if (bytes > JS_SIZE_LIMIT) return all('file', `${file} is ${bytes.toLocaleString('en-US')} bytes; a submitted file may have at most ${JS_SIZE_LIMIT.toLocaleString('en-US')}`);
  const calls = jsCalls(ex, refs.cases, file);
  // The earlier exercises' regions put back from the lab; `lines` maps a line of that back to the student's.
  const { files: graded, lines } = gradedFiles(ex, { [file]: text });
  const studentLine = (n) => lines[file]?.[n - 1] ?? n;
  let failure = null;
  const got = await runCalls(async (modules, some) => {
    const run = await runInWorker(modules, some, { limitMs });
    failure ??= run.failure;
    return run;
  }, { [file]: graded[file] }, calls, stoppedAt);
  const each = perCase(ex, refs.cases, calls, got);
  const tests = jsTests(ex, refs, (ci) => each[ci], { [file]: text });
  const outcomes = calls.map((c) => got.get(c));
  const first = outcomes.find((o) => o?.structural) ?? null;
  // The editor marks each place an error names ("(at line N, column C)": where it was thrown), once.
  const marks = new Map();
  for (const o of outcomes) {
    const at = o?.error && /\(at line (\d+)(?:, column (\d+))?\)/.exec(o.error);
    if (at && !marks.has(at[1])) marks.set(at[1], { line: studentLine(Number(at[1])), column: at[2] ? Number(at[2]) : null, severity: 'error', message: o.error.replace(/^not run: /, '') });
  }
  if (first && !marks.size) marks.set('top', { line: null, severity: 'error', message: first.error });
  return {
    drawn: !failure && !first,
    reason: failure ? (failure.kind === 'timeout' ? 'timeout' : failure.kind) : first ? 'threw' : null,
    message: failure ? `${outcomes.find((o) => o?.harness)?.error ?? failure.message}` : first ? first.error : null,
    messages: [...marks.values()],
    tests,
  };
}
