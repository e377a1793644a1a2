// A pool of GLSL grade workers (src/grade/batch/glsl-worker.js), each a child process with its own
// headless-gl context, serving jobs one at a time. A job that runs too long, a worker that dies
// under a job or one that outgrows its memory answers { error: { kind: 'timeout' | 'crash' |
// 'memory' } } and the pool starts a new worker: no job can stop, hang or crash the batch. A
// worker that dies before it is ready (a broken setup) fails the pool at once: every job, and
// glInfo, reject with an error naming the worker and quoting its stderr.
import { fork } from 'node:child_process';
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

const WORKER = fileURLToPath(new URL('./glsl-worker.js', import.meta.url));
const RAW_HOOKS = path.resolve(path.dirname(WORKER), '..', '..', '..', 'scripts', 'register-raw.mjs');
// How a process dies at its data limit: malloc fails in the driver (C++ throws bad_alloc and
// aborts) or in V8.
const OUT_OF_MEMORY = /bad_alloc|out of memory|Cannot allocate memory|allocation failed/i;
// Memory is the worker's resident set, read this often while it draws: the memory it really
// uses. A limit on its address space or data segment alone would refuse honest errors
// (headless-gl reserves over 1 GB, untouched, to report one link error); one is set as well, at
// the cap plus ADDRESS_ROOM_MB (prlimit --data), for a growth too fast for the reading.
const MEMORY_POLL_MS = 50;
const MAX_START_FAILURES = 3;
const ADDRESS_ROOM_MB = 3072;

// util-linux's, on every Linux the grader runs on (Debian, Ubuntu, Gradescope's images).
function tool(name) {
  const found = (process.env.PATH ?? '/usr/bin:/bin').split(path.delimiter).map((d) => path.join(d, name)).find((p) => existsSync(p));
  if (!found) throw new Error(`the GLSL grader needs ${name} (util-linux) to cap its workers' memory and tie them to the grader; install util-linux`);
  return found;
}

// A function that starts one worker. prlimit and setpriv each exec the next, so the worker keeps
// their pid and the IPC channel; it dies with the process that started it (--pdeathsig: the
// kernel kills it even while a student's loop holds it in a draw). Mesa's softpipe unless told
// otherwise, its vertex stage interpreted too (DRAW_USE_LLVM=0): a batch of distinct student
// programs spends its time compiling, and for the grader's small pictures an interpreter that
// compiles in milliseconds beats a JIT (npm run bench -- grade measures both).
function launcher({ worker, memoryMb, driver, env }) {
  const prlimit = tool('prlimit');
  const setpriv = tool('setpriv');
  const driverEnv = driver === 'softpipe' ? { GALLIUM_DRIVER: 'softpipe', DRAW_USE_LLVM: '0' } : { GALLIUM_DRIVER: 'llvmpipe' };
  return () => fork(worker, [], {
    execPath: prlimit,
    execArgv: [`--data=${(memoryMb + ADDRESS_ROOM_MB) * 1024 * 1024}`, '--', setpriv, '--pdeathsig', 'KILL', '--', process.execPath, '--import', RAW_HOOKS],
    serialization: 'advanced',
    stdio: ['ignore', 'ignore', 'pipe', 'ipc'],
    env: { ...process.env, ...driverEnv, ...env },
  });
}

const lastLines = (text, n, sep) => text.trim().split('\n').filter(Boolean).slice(-n).join(sep);
const death = (code, signal) => signal ?? `exit code ${code}`;
const timeoutError = (timeoutMs) => ({ kind: 'timeout', message: `drawing took longer than ${timeoutMs / 1000} s and was stopped` });
const memoryError = (memoryMb) => ({ kind: 'memory', message: `drawing needed more than the ${memoryMb} MB of memory a program may use and was stopped (a macro that expands to millions of tokens does this)` });
const crashError = (stderr, code, signal) => ({ kind: 'crash', message: `the renderer process died (${death(code, signal)})${stderr ? `: ${lastLines(stderr, 3, ' / ')}` : ''}` });
const startError = (worker, stderr, code, signal) => new Error(`the GLSL grader's worker ${worker} could not start (${death(code, signal)}):\n${lastLines(stderr, 8, '\n') || '(nothing on stderr)'}`);

// How a job ends that its worker did not finish, each kind counted in `stats`: `stopped` answers
// it with the error of its kind; `lostJob` (its worker died under it) calls it out of memory, or
// queues it once more for a fresh worker, then a crash.
function endings(stats, queue, { timeoutMs, memoryMb }) {
  function stopped(job, kind, error = kind === 'timeout' ? timeoutError(timeoutMs) : memoryError(memoryMb)) {
    stats[{ timeout: 'timeouts', memory: 'memory', crash: 'crashes' }[kind]]++;
    job.resolve({ id: job.id, error });
  }
  function lostJob(job, stderr, code, signal) {
    if (OUT_OF_MEMORY.test(stderr)) stopped(job, 'memory');
    else if (!job.retried) { job.retried = true; queue.unshift(job); } else stopped(job, 'crash', crashError(stderr, code, signal));
  }
  return { stopped, lostJob };
}

// A promise and its two ends. Whoever awaits it sees a failure; one nobody awaits must not end
// the process.
function settled() {
  const s = {};
  s.promise = new Promise((resolve, reject) => { s.resolve = resolve; s.reject = reject; });
  s.promise.catch(() => {});
  return s;
}

// The worker's job, its watch stopped.
function release(w) {
  clearTimeout(w.timer);
  clearInterval(w.memory);
  const job = w.job;
  w.job = null;
  return job;
}

// Watches `job` on worker `w`: past `timeoutMs`, or once its resident set passes `memoryMb`,
// `stop(kind)` answers the job and kills the worker.
function guard(w, job, { timeoutMs, memoryMb }, stop) {
  w.timer = setTimeout(() => {
    if (job.killed) return;
    job.killed = true;
    stop('timeout');
  }, timeoutMs);
  w.memory = setInterval(async () => {
    const status = await readFile(`/proc/${w.child.pid}/status`, 'utf8').catch(() => '');
    const kb = Number(/VmRSS:\s*(\d+)/.exec(status)?.[1] ?? 0);
    if (w.job !== job || job.killed || kb <= memoryMb * 1024) return;
    job.killed = true;
    stop('memory');
  }, MEMORY_POLL_MS);
}

/**
 * Start `size` workers. options: timeoutMs and memoryMb (per job), driver ('softpipe' |
 * 'llvmpipe'), env (added to the workers'), worker (the worker's file, glsl-worker.js).
 */
export function createPool({ size = 2, timeoutMs = 10_000, memoryMb = 1024, driver = 'softpipe', env = {}, worker = WORKER } = {}) {
  const queue = [];
  const workers = [];
  let closed = false;
  // Set when a worker died before it was ready: every job waiting or to come rejects with it.
  let broken = null;
  let nextId = 1;
  const stats = { jobs: 0, timeouts: 0, crashes: 0, memory: 0, restarts: 0 };
  const launch = launcher({ worker, memoryMb, driver, env });
  const gl = settled();
  const { stopped, lostJob } = endings(stats, queue, { timeoutMs, memoryMb });
  // A worker that dies before it is ready is a broken setup when none has ever started; after
  // one has, it is retried a few times in a row before the pool gives up.
  let everReady = false, startFailures = 0;

  function spawn() {
    const w = { child: launch(), ready: false, job: null, timer: null, memory: null, stderr: '' };
    w.child.stderr.on('data', (d) => { w.stderr = (w.stderr + d).slice(-4096); });
    w.child.on('message', (m) => answered(w, m));
    // 'close', not 'exit': the worker's last words on stderr (out of memory?) have been read.
    w.child.on('close', (code, signal) => died(w, code, signal));
    return w;
  }

  function answered(w, m) {
    if (m.ready) { w.ready = true; everReady = true; startFailures = 0; gl.resolve(m.gl); pump(); return; }
    if (!w.job || m.id !== w.job.id) return;
    const job = release(w);
    stats.jobs++;
    job.resolve(m);
    pump();
  }

  function died(w, code, signal) {
    if (w.replaced) return;
    const i = workers.indexOf(w);
    if (i >= 0) workers.splice(i, 1);
    const job = release(w);
    if (job && !job.killed) lostJob(job, w.stderr, code, signal);
    if (closed) return;
    // Died before it could serve: a broken setup (a wrong path, no display, no headless-gl).
    if (!w.ready && (!everReady || ++startFailures > MAX_START_FAILURES)) return fail(startError(worker, w.stderr, code, signal));
    respawn();
  }

  function respawn() {
    stats.restarts++;
    workers.push(spawn());
    pump();
  }

  // A job past its limits: answered now, and its worker killed and replaced at once (not when
  // it closes), so the count of restarts is current when the last job is answered.
  function replace(w, job, kind) {
    release(w);
    stopped(job, kind);
    w.replaced = true;
    workers.splice(workers.indexOf(w), 1);
    w.child.kill('SIGKILL');
    if (!closed) respawn();
  }

  function fail(err) {
    broken ??= err;
    gl.reject(broken);
    for (const j of queue.splice(0)) j.reject(broken);
  }

  function pump() {
    for (const w of workers) {
      if (!w.ready || w.job || !queue.length) continue;
      const job = queue.shift();
      w.job = job;
      guard(w, job, { timeoutMs, memoryMb }, (kind) => replace(w, job, kind));
      w.child.send({ id: job.id, files: job.files, lines: job.lines, scenes: job.scenes });
    }
  }

  for (let k = 0; k < size; k++) workers.push(spawn());

  return {
    /**
     * Draw `scenes` with the lab's shader files, `files` replacing those of the same names;
     * `lines` (optional, per file) the student's line number of each line, for the tags.
     */
    render(files, scenes, lines = {}) {
      if (closed) return Promise.reject(new Error('the pool is closed'));
      if (broken) return Promise.reject(broken);
      return new Promise((resolve, reject) => {
        queue.push({ id: nextId++, files, lines, scenes, resolve, reject });
        pump();
      });
    },
    stats,
    /** The workers' GL (version and renderer), once the first has started; rejects if none can. */
    glInfo: gl.promise,
    close() {
      closed = true;
      for (const w of workers) w.child.kill('SIGKILL');
      workers.length = 0;
    },
  };
}
