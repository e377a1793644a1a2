// The batch's sandbox thread (src/grade/batch/js-child.js) spoken to directly: it says it is
// ready, then for a job reports each module it loads and each call it starts (so the parent
// knows where a run was if it must end the thread), and answers the isolate's outcomes.
import { describe, it, expect, afterAll } from 'vitest';
import { Worker } from 'node:worker_threads';

const worker = new Worker(new URL('../../../src/grade/batch/js-child.js', import.meta.url), { env: {}, argv: [] });
afterAll(() => worker.terminate());

// Every message up to the job's result.
const messages = [];
const result = new Promise((resolve) => worker.on('message', (m) => { messages.push(m); if (m.result) resolve(m); }));

describe('js-child', () => {
  it('is ready, reports what it loads and calls, and answers the outcomes', async () => {
    await new Promise((resolve) => { if (messages.some((m) => m.ready)) resolve(); else worker.once('message', (m) => m.ready && resolve()); });
    worker.postMessage({
      id: 7,
      modules: { 'a/m.js': 'export function twice(x) { return [2 * x[0], 2 * x[1]]; }\nexport function bad() { throw new Error("no"); }' },
      calls: [{ file: 'a/m.js', name: 'twice', args: [[1.5, -2]] }, { file: 'a/m.js', name: 'bad', args: [] }],
      timeoutMs: 2000,
      memoryMb: 64,
    });
    const m = await result;
    expect(m.id).toBe(7);
    expect(messages.filter((x) => x.id === 7 && !x.result)).toEqual([{ id: 7, load: 'a/m.js' }, { id: 7, call: 0 }, { id: 7, call: 1 }]);
    expect(m.result.failure).toBeNull();
    expect(m.result.outcomes[0]).toEqual({ values: [3, -4] });
    expect(m.result.outcomes[1].error).toMatch(/^Error: no/);
  });
});
