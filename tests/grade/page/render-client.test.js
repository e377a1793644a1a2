// The page's side of the GPU worker, with a stand-in Worker: one job at a time, the newest
// student job replacing an older one still waiting, and a job the worker does not answer in
// time answered "timeout" while the worker is terminated and a fresh one serves the next job.
import { describe, it, expect, beforeEach, afterEach, vi } from 'vitest';
import { createRenderClient } from '../../../src/grade/page/render-client.js';

let workers;
class FakeWorker {
  constructor(url, options) {
    this.url = String(url);
    this.options = options;
    this.listeners = { message: [], error: [] };
    this.jobs = [];
    this.terminated = false;
    workers.push(this);
    queueMicrotask(() => this.emit({ ready: true }));
  }
  addEventListener(type, fn) { this.listeners[type].push(fn); }
  removeEventListener(type, fn) { this.listeners[type] = this.listeners[type].filter((f) => f !== fn); }
  emit(data) { for (const fn of [...this.listeners.message]) fn({ data }); }
  postMessage(job) {
    this.jobs.push(job);
    // A job whose files say "hang" never answers; the others answer at once.
    if (!job.files.hang) queueMicrotask(() => this.emit({ id: job.id, images: [], files: job.files }));
  }
  terminate() { this.terminated = true; }
}

beforeEach(() => {
  workers = [];
  vi.stubGlobal('Worker', FakeWorker);
  vi.useFakeTimers();
});
afterEach(() => {
  vi.useRealTimers();
  vi.unstubAllGlobals();
});

describe('render client', () => {
  it('starts a module worker for render-worker.js and answers a job with its pictures', async () => {
    const gpu = createRenderClient({ limitMs: 100 });
    const r = await gpu.render({ files: { a: '1' }, scenes: [] });
    expect(r.images).toEqual([]);
    expect(workers).toHaveLength(1);
    expect(workers[0].url).toMatch(/render-worker\.js/);
    expect(workers[0].options).toEqual({ type: 'module' });
  });

  it('answers "timeout" for a job not answered within its limit (plus the margin), restarts the worker, and serves the next job with the new one', async () => {
    const restarts = [];
    const gpu = createRenderClient({ limitMs: 100, onRestart: () => restarts.push(1) });
    const hung = gpu.render({ files: { hang: true }, scenes: [] });
    const next = gpu.render({ files: { a: '2' }, scenes: [] });
    await vi.advanceTimersByTimeAsync(100 + 2400);
    expect(workers[0].terminated).toBe(false); // not before the limit
    await vi.advanceTimersByTimeAsync(200);
    const r = await hung;
    expect(r.error.kind).toBe('timeout');
    expect(r.error.message).toMatch(/took longer than 2\.6 s and was stopped \(the GPU worker was restarted\)/);
    expect(workers[0].terminated).toBe(true);
    expect(restarts).toHaveLength(1);
    const n = await next;
    expect(n.files).toEqual({ a: '2' });
    expect(workers).toHaveLength(2);
    expect(workers[1].jobs.map((j) => j.files)).toEqual([{ a: '2' }]);
    expect(gpu.stats).toMatchObject({ restarts: 1, timeouts: 1 });
  });

  it('a newer student job replaces one still waiting (answered superseded); other jobs keep their place', async () => {
    const gpu = createRenderClient({ limitMs: 100 });
    const first = gpu.render({ files: { hang: true }, scenes: [], limitMs: 10_000 }); // keeps the worker busy
    const reference = gpu.render({ files: { ref: '1' }, scenes: [] });
    const older = gpu.render({ files: { s: 'old' }, scenes: [], latest: 'student' });
    const newer = gpu.render({ files: { s: 'new' }, scenes: [], latest: 'student' });
    expect(await older).toEqual({ superseded: true });
    await vi.advanceTimersByTimeAsync(12_600);
    expect((await first).error.kind).toBe('timeout');
    expect((await reference).files).toEqual({ ref: '1' });
    expect((await newer).files).toEqual({ s: 'new' });
    expect(workers[1].jobs.map((j) => j.files)).toEqual([{ ref: '1' }, { s: 'new' }]);
  });

  it('a worker without WebGL answers every job with a "context" error that says why', async () => {
    class NoGL extends FakeWorker {
      constructor(...a) { super(...a); this.listeners.message.unshift(({ data }) => { if (data.ready) data.ready = false; data.error = 'no OffscreenCanvas WebGL'; }); }
    }
    vi.stubGlobal('Worker', NoGL);
    const gpu = createRenderClient({ limitMs: 100 });
    const r = await gpu.render({ files: {}, scenes: [] });
    expect(r.error).toEqual({ kind: 'context', message: 'no OffscreenCanvas WebGL' });
  });
});
