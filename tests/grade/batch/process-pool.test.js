// The pool of GLSL workers (src/grade/batch/process-pool.js) when a worker cannot start: a worker
// that dies before it says it is ready (a wrong import path, no headless-gl) fails the pool at
// once, naming the worker and quoting its stderr, instead of leaving every job to wait forever.
import { describe, it, expect, afterEach } from 'vitest';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { createPool } from '../../../src/grade/batch/process-pool.js';

const dir = mkdtempSync(path.join(tmpdir(), 'pool-'));
// A worker whose import fails, as glsl-worker.js did with a wrong path.
const broken = path.join(dir, 'broken-worker.js');
writeFileSync(broken, "import './no-such-module-here.js';\n");

let pool;
afterEach(() => pool?.close());

// Bounded here so that the old behaviour (waiting forever) fails the test instead of hanging it.
const within = (p, ms) => Promise.race([p, new Promise((_, reject) => setTimeout(() => reject(new Error(`still waiting after ${ms} ms`)), ms))]);

describe('a worker that dies before it is ready', () => {
  it('fails the pool when the lab\'s own worker cannot load', async () => {
    const throws = path.join(dir, 'throws.mjs');
    writeFileSync(throws, "throw new Error('boom before ready');\n");
    pool = createPool({ size: 1, env: { NODE_OPTIONS: `--import ${throws}` } });
    const err = await within(pool.render({}, []), 10_000).then(() => null, (e) => e);
    expect(err?.message).toMatch(/glsl-worker\.js could not start/);
    expect(err.message).toContain('boom before ready');
  });

  it('rejects the GL info with the worker and its stderr', async () => {
    pool = createPool({ size: 1, worker: broken });
    const err = await within(pool.glInfo, 10_000).then(() => null, (e) => e);
    expect(err?.message).toMatch(/could not start/);
    expect(err.message).toContain(broken);
    expect(err.message).toContain('no-such-module-here.js');
  });

  it('rejects a job asked for before the death and one asked for after it', async () => {
    pool = createPool({ size: 2, worker: broken });
    const before = pool.render({}, []);
    await within(pool.glInfo, 10_000).catch(() => {});
    const after = pool.render({}, []);
    for (const job of [before, after]) {
      const err = await within(job, 10_000).then(() => null, (e) => e);
      expect(err?.message).toMatch(/could not start/);
      expect(err.message).toContain('no-such-module-here.js');
    }
  });
});

describe('a job past its time limit', () => {
  it('is answered with a timeout, and its worker is already counted as replaced', async () => {
    // A worker that says it is ready and never answers a job.
    const hangs = path.join(dir, 'hangs.js');
    writeFileSync(hangs, "process.send({ ready: true, gl: { renderer: 'none' } });\nprocess.on('message', () => {});\n");
    pool = createPool({ size: 1, worker: hangs, timeoutMs: 300 });
    const answer = await within(pool.render({}, []), 10_000);
    expect(answer.error.kind).toBe('timeout');
    // Counted when the worker is killed, not when it has closed: a batch that ends right after
    // its last job reads a count that is already current.
    expect(pool.stats).toMatchObject({ timeouts: 1, restarts: 1 });
    // The replacement serves the next job (and times out in its turn).
    expect((await within(pool.render({}, []), 10_000)).error.kind).toBe('timeout');
    expect(pool.stats).toMatchObject({ timeouts: 2, restarts: 2 });
  });
});
