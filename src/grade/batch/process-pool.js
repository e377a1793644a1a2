// A pool of GLSL grade workers (src/grade/batch/glsl-worker.js), each a child process with its own
// headless-gl context, serving jobs one at a time. A job that runs past `timeoutMs` (a shader
// whose loop hangs the draw) has its worker killed and answers { error: { kind: 'timeout' } };
// a worker that dies under a job (a driver crash) answers { error: { kind: 'crash' } } after one
// retry in a fresh worker; one whose memory passes `memoryMb` (a macro bomb grows the driver's
// compiler without bound) is killed and answers { error: { kind: 'memory' } }. Either way the
// pool starts a new worker and goes on: no job can stop, hang or crash the batch. A worker dies
// with the process that started it (setpriv --pdeathsig: the kernel kills it even while a
// student's loop holds it in a draw).
//
// Memory is the worker's resident set, read every MEMORY_POLL_MS while it draws: the memory it
// really uses. A limit on its address space or data segment alone would refuse honest errors
// (headless-gl reserves over 1 GB, untouched, to report one link error); one is set as well, at
// the cap plus ADDRESS_ROOM_MB (prlimit --data), for a growth too fast for the reading.
//
// The workers render with Mesa's softpipe unless told otherwise (driver: 'llvmpipe'), its vertex
// stage interpreted too (DRAW_USE_LLVM=0): a batch of distinct student programs spends its time
// compiling, and for the grader's small pictures an interpreter that compiles in milliseconds
// beats a JIT that takes 50-100 ms a program to draw faster (npm run bench -- grade measures both).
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
const MEMORY_POLL_MS = 50;
const ADDRESS_ROOM_MB = 3072;

// util-linux's, on every Linux the grader runs on (Debian, Ubuntu, Gradescope's images).
function tool(name) {
  const found = (process.env.PATH ?? '/usr/bin:/bin').split(path.delimiter).map((d) => path.join(d, name)).find((p) => existsSync(p));
  if (!found) throw new Error(`the GLSL grader needs ${name} (util-linux) to cap its workers' memory and tie them to the grader; install util-linux`);
  return found;
}

export function createPool({ size = 2, timeoutMs = 10_000, memoryMb = 1024, driver = 'softpipe', env = {} } = {}) {
  const queue = [];
  const workers = [];
  let closed = false;
  let nextId = 1;
  const stats = { jobs: 0, timeouts: 0, crashes: 0, memory: 0, restarts: 0 };
  const prlimit = tool('prlimit');
  const setpriv = tool('setpriv');
  let saidGl;
  const glInfo = new Promise((resolve) => { saidGl = resolve; });

  function spawn() {
    // prlimit and setpriv each exec the next, so the worker keeps their pid and the IPC channel.
    const child = fork(WORKER, [], {
      execPath: prlimit,
      execArgv: [`--data=${(memoryMb + ADDRESS_ROOM_MB) * 1024 * 1024}`, '--', setpriv, '--pdeathsig', 'KILL', '--', process.execPath, '--import', RAW_HOOKS],
      serialization: 'advanced',
      stdio: ['ignore', 'ignore', 'pipe', 'ipc'],
      env: { ...process.env, ...(driver === 'softpipe' ? { GALLIUM_DRIVER: 'softpipe', DRAW_USE_LLVM: '0' } : { GALLIUM_DRIVER: 'llvmpipe' }), ...env },
    });
    const w = { child, ready: false, job: null, timer: null, memory: null, stderr: '' };
    child.stderr.on('data', (d) => { w.stderr = (w.stderr + d).slice(-4096); });
    child.on('message', (m) => {
      if (m.ready) { w.ready = true; saidGl(m.gl); pump(); return; }
      const job = w.job;
      if (!job || m.id !== job.id) return;
      clearTimeout(w.timer);
      clearInterval(w.memory);
      w.job = null;
      stats.jobs++;
      job.resolve(m);
      pump();
    });
    // 'close', not 'exit': the worker's last words on stderr (out of memory?) have been read.
    child.on('close', (code, signal) => {
      const i = workers.indexOf(w);
      if (i >= 0) workers.splice(i, 1);
      clearTimeout(w.timer);
      clearInterval(w.memory);
      const job = w.job;
      w.job = null;
      if (job && !job.killed) {
        if (OUT_OF_MEMORY.test(w.stderr)) outOfMemory(job);
        else if (!job.retried) { job.retried = true; queue.unshift(job); } else {
          stats.crashes++;
          job.resolve({ id: job.id, error: { kind: 'crash', message: `the renderer process died (${signal ?? `exit code ${code}`})${w.stderr ? `: ${w.stderr.trim().split('\n').slice(-3).join(' / ')}` : ''}` } });
        }
      }
      if (!closed && !w.ready && !job) {
        // Died before it could serve: a broken setup (no display, no headless-gl). Fail what waits.
        const why = w.stderr.trim().split('\n').filter(Boolean).slice(-4).join('\n') || `exit code ${code}`;
        for (const j of queue.splice(0)) j.reject(new Error(`the GLSL grader's renderer could not start:\n${why}`));
        return;
      }
      if (!closed) { stats.restarts++; workers.push(spawn()); }
      pump();
    });
    return w;
  }

  function outOfMemory(job) {
    stats.memory++;
    job.resolve({ id: job.id, error: { kind: 'memory', message: `drawing needed more than the ${memoryMb} MB of memory a program may use and was stopped (a macro that expands to millions of tokens does this)` } });
  }

  function pump() {
    for (const w of workers) {
      if (!w.ready || w.job || !queue.length) continue;
      const job = queue.shift();
      w.job = job;
      w.timer = setTimeout(() => {
        if (job.killed) return;
        job.killed = true;
        stats.timeouts++;
        job.resolve({ id: job.id, error: { kind: 'timeout', message: `drawing took longer than ${timeoutMs / 1000} s and was stopped` } });
        w.child.kill('SIGKILL');
      }, timeoutMs);
      w.memory = setInterval(async () => {
        const status = await readFile(`/proc/${w.child.pid}/status`, 'utf8').catch(() => '');
        const kb = Number(/VmRSS:\s*(\d+)/.exec(status)?.[1] ?? 0);
        if (w.job !== job || job.killed || kb <= memoryMb * 1024) return;
        job.killed = true;
        outOfMemory(job);
        w.child.kill('SIGKILL');
      }, MEMORY_POLL_MS);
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
      return new Promise((resolve, reject) => {
        queue.push({ id: nextId++, files, lines, scenes, resolve, reject });
        pump();
      });
    },
    stats,
    /** The workers' GL (version and renderer), once the first has started. */
    glInfo,
    close() {
      closed = true;
      for (const w of workers) w.child.kill('SIGKILL');
      workers.length = 0;
    },
  };
}
