// Running a student's JavaScript in the batch: in an isolate (src/grade/core/js-isolate.js, QuickJS in
// WebAssembly), inside a worker_thread of this process (src/grade/batch/js-child.js). The isolate
// holds the language and nothing else, so no file, socket, process, environment variable or
// signal is there to reach; its memory is capped and its deadline is enforced from inside by
// QuickJS's interrupt handler. The thread keeps the student's loop off the batch's event loop
// (other students' time limits are timers there), and is terminated from outside should the
// engine ever not stop in time. Threads are reused; each run is a fresh WebAssembly instance.
import { Worker } from 'node:worker_threads';

const THREAD = new URL('./js-child.js', import.meta.url);
// Past its deadline, how long a thread has to report before it is terminated: the interrupt
// handler stops the isolate within milliseconds, the rest is a loaded machine's scheduling.
const GRACE_MS = 5000;

const idle = [];
let ids = 0;

function startThread() {
  // env: {} and no argv: nothing of the grader's environment is copied into the thread (the
  // isolate could not read it anyway). Nothing there prints: the isolate's console is silent.
  const worker = new Worker(THREAD, { env: {}, argv: [], resourceLimits: { maxOldGenerationSizeMb: 256 } });
  worker.ready = new Promise((resolve, reject) => {
    const onMessage = (m) => { if (m?.ready) { worker.off('message', onMessage); resolve(); } };
    worker.on('message', onMessage);
    worker.once('error', reject);
    worker.once('exit', () => reject(new Error('the sandbox thread exited before it was ready')));
  });
  worker.ready.catch(() => {});
  // A thread that ends while idle must not be handed the next run.
  worker.once('exit', () => { const k = idle.indexOf(worker); if (k >= 0) idle.splice(k, 1); });
  return worker;
}

/**
 * Run `calls` ([{ file, name, args }], args JSON-ready: see src/grade/core/js-cases.js encodeArgs, or typed
 * arrays) on `modules` ({ file: source }). Resolves (never rejects) to { outcomes: [outcome | null
 * per call], failure: null | { kind: 'timeout' | 'memory' | 'crash', message, call, loading }, ms }.
 */
export function runSandboxed(modules, calls, { timeoutMs = 10_000, memoryMb = 256 } = {}) {
  const t0 = performance.now();
  const id = ++ids;
  const worker = idle.pop() ?? startThread();
  worker.ref();
  return new Promise((resolve) => {
    let current = null, loading = null, done = false, timer = null;
    const finish = ({ outcomes = new Array(calls.length).fill(null), failure = null } = {}, stuck = false) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      worker.off('message', onMessage);
      worker.off('error', onError);
      worker.off('exit', onExit);
      if (stuck) worker.terminate();
      else { worker.unref(); idle.push(worker); }
      resolve({ outcomes, failure, ms: performance.now() - t0 });
    };
    const stop = (failure) => finish({ failure: { ...failure, call: current, loading: current === null ? loading : null } }, true);
    const onMessage = (m) => {
      if (m?.id !== id) return;
      if (m.load !== undefined) loading = m.load;
      else if (m.call !== undefined) current = m.call;
      else if (m.result) finish(m.result);
    };
    const onError = (err) => stop({ kind: 'crash', message: `stopped before it finished (${err?.message ?? err})` });
    const onExit = (code) => stop({ kind: 'crash', message: `stopped before it finished (exit code ${code})` });
    worker.on('message', onMessage);
    worker.on('error', onError);
    worker.on('exit', onExit);
    worker.ready.then(() => {
      if (done) return;
      timer = setTimeout(() => stop({ kind: 'timeout', message: `did not finish within ${timeoutMs / 1000} s and was stopped` }), timeoutMs + GRACE_MS);
      worker.postMessage({ id, modules, calls, timeoutMs, memoryMb });
    }, onError);
  });
}
