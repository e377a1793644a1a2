// The page's side of the GPU worker (render-worker.js): one job at a time, the newest student
// job waiting in place of any older one that has not started, and a time limit per job after
// which the worker is terminated and a fresh one started. The worker stops a slow program itself
// (it measures a part of the picture first); the limit here catches what it cannot (a compile
// that hangs, a cost that grows with the data). The page's main thread never waits on the GPU.
//
//   const gpu = createRenderClient({ limitMs });
//   const r = await gpu.render({ files, scenes, latest: 'student', limitMs });   // { images } | { error } | { superseded: true }
//   (error.kind 'rejected' { file, line, message }: refused before WebGL; see render-worker.js)

const HARD_MARGIN_MS = 2500; // on top of a job's own limit: worker start, context, mesh uploads

export function createRenderClient({ limitMs = 2000, onRestart } = {}) {
  let worker = null;
  let ready = null;       // Promise<{ ready, error? }> of the current worker
  let running = null;     // { job, resolve, timer }
  const queue = [];       // [{ job, resolve, latest }]
  let nextId = 1;
  const stats = { jobs: 0, restarts: 0, timeouts: 0 };

  function start() {
    worker = new Worker(new URL('./render-worker.js', import.meta.url), { type: 'module' });
    ready = new Promise((resolve) => {
      const first = ({ data }) => {
        if (data && typeof data.ready === 'boolean') { worker.removeEventListener('message', first); resolve(data); }
      };
      worker.addEventListener('message', first);
      worker.addEventListener('error', (e) => resolve({ ready: false, error: e.message || 'the GPU worker did not start' }), { once: true });
    });
    worker.addEventListener('message', ({ data }) => {
      if (!running || data?.id !== running.job.id) return;
      finish(data);
    });
  }

  function restart() {
    worker.terminate();
    stats.restarts++;
    onRestart?.();
    start();
  }

  function finish(result) {
    const r = running;
    running = null;
    clearTimeout(r.timer);
    r.resolve(result);
    pump();
  }

  async function pump() {
    if (running || !queue.length) return;
    const next = queue.shift();
    running = next;
    const info = await ready;
    if (!info.ready) { finish({ id: next.job.id, error: { kind: 'context', message: info.error } }); return; }
    stats.jobs++;
    running.timer = setTimeout(() => {
      stats.timeouts++;
      const id = next.job.id;
      restart();
      finish({ id, error: { kind: 'timeout', message: `drawing took longer than ${((next.job.limitMs + HARD_MARGIN_MS) / 1000).toFixed(1)} s and was stopped (the GPU worker was restarted)` } });
    }, next.job.limitMs + HARD_MARGIN_MS);
    worker.postMessage(next.job);
  }

  start();
  return {
    stats,
    /** Whether the worker has a WebGL context: { ready, error? }. */
    ready: () => ready,
    /**
     * Draw `files` (name -> the student's text as written, over the lab's own: the worker makes
     * it plain, checks and tags it) on `scenes`; `lines` (per file, optional) the student's
     * line number of each line, for the tags. `latest`: a job of the same kind waiting (not
     * started) is answered { superseded: true } and replaced by this one.
     */
    render({ files = {}, lines = {}, scenes, limitMs: ms = limitMs, latest = null }) {
      return new Promise((resolve) => {
        if (latest) {
          for (let k = queue.length - 1; k >= 0; k--) {
            if (queue[k].latest === latest) { queue[k].resolve({ superseded: true }); queue.splice(k, 1); }
          }
        }
        queue.push({ job: { id: nextId++, files, lines, scenes, limitMs: ms }, resolve, latest });
        pump();
      });
    },
    /** Whether a job is being drawn now. */
    get busy() { return Boolean(running); },
    close() { worker.terminate(); },
  };
}
