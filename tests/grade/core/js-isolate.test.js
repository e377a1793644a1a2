// A student's JavaScript in the QuickJS isolate (src/grade/core/js-isolate.js), called directly:
// numbers come back as numbers (NaN and the infinities too), a throw or a missing export is that
// call's outcome, a loop that never ends stops the run at its call, an import is refused, and
// what the student does to the globals does not change what the host reads.
import { describe, it, expect, beforeAll } from 'vitest';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { runIsolated } from '../../../src/grade/core/js-isolate.js';

let wasm;
beforeAll(() => {
  wasm = new WebAssembly.Module(readFileSync(createRequire(import.meta.url).resolve('@jitl/quickjs-wasmfile-release-sync/wasm')));
});

const source = `export function add(a, b) { return [a[0] + b, a[1] * b, NaN, -1 / 0]; }
export function fails() { throw new Error('nope'); }
export function forever() { for (;;) {} }
export function tamper() { Array.prototype.toJSON = () => [9]; Number.isFinite = () => true; Object.defineProperty(Array.prototype, 0, { get: () => 7 }); return [1, 2]; }
export function word() { return 'str'; }`;
const call = (name, args = []) => ({ file: 'm.js', name, args });
const run = (calls, modules = { 'm.js': source }) => runIsolated(wasm, modules, calls, { timeoutMs: 500, memoryMb: 64 });

describe('runIsolated', () => {
  it('returns each call\'s numbers, typed arrays as arguments, NaN and -Infinity as themselves', async () => {
    const { outcomes, failure } = await run([call('add', [new Float32Array([1, 2]), 3])]);
    expect(failure).toBeNull();
    expect(outcomes[0].values.slice(0, 2)).toEqual([4, 6]);
    expect(outcomes[0].values[2]).toBeNaN();
    expect(outcomes[0].values[3]).toBe(-Infinity);
  });

  it('a throw, a missing export and a string are that call\'s outcome; the run goes on', async () => {
    const { outcomes, failure } = await run([call('fails'), call('missing'), call('word'), call('add', [[1, 1], 1])]);
    expect(failure).toBeNull();
    expect(outcomes[0].error).toMatch(/^Error: nope/);
    expect(outcomes[1]).toMatchObject({ structural: true });
    expect(outcomes[1].error).toContain('does not export a function named missing');
    expect(outcomes[2]).toEqual({ type: 'a string' });
    expect(outcomes[3].values.slice(0, 2)).toEqual([2, 1]);
  });

  it('the student\'s toJSON, Number.isFinite and Array.prototype do not reach the numbers read', async () => {
    const { outcomes } = await run([call('tamper')]);
    expect(outcomes[0]).toEqual({ values: [1, 2] });
  });

  it('a loop that never ends stops the run at that call; the calls after it have no outcome', async () => {
    const { outcomes, failure } = await run([call('word'), call('forever'), call('word')]);
    expect(failure).toMatchObject({ kind: 'timeout', call: 1, loading: null });
    expect(outcomes).toEqual([{ type: 'a string' }, null, null]);
  });

  it('refuses an import', async () => {
    const { outcomes } = await run([call('f')], { 'm.js': "import fs from 'fs';\nexport const f = () => [1];" });
    expect(outcomes[0]).toMatchObject({ code: 'ERR_ACCESS_DENIED', structural: true });
    expect(outcomes[0].error).toContain('import of "fs" refused');
  });
});
