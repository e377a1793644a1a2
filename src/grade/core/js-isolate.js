// A student's JavaScript in a real isolate: QuickJS compiled to WebAssembly, the same engine in
// the batch's sandbox thread (src/grade/batch/js-child.js) and the page's worker
// (src/grade/page/js-worker.js); a fresh runtime and memory per run, a memory cap and a deadline
// (docs/exercises.md, "Untrusted submissions"). Results cross only as numbers the host reads
// from a Float64Array in the isolate's memory: no toJSON, Number.isFinite or prototype of the
// student's is ever called by us.
//
//   await runIsolated(wasmModule, { file: source }, [{ file, name, args }], { timeoutMs, memoryMb })
//     -> { outcomes: [outcome | null per call], failure: null | { kind, message, call, loading } }
//
// An outcome is { values } | { type } | { error, code?, structural? } (src/grade/core/grade-values.js);
// `failure` is a run that stopped ('timeout', 'memory', 'crash') in call `call` (null: while
// loading module `loading`); the calls from there on have no outcome.
import { newQuickJSWASMModuleFromVariant, newVariant } from 'quickjs-emscripten-core';
import RELEASE_SYNC from '@jitl/quickjs-wasmfile-release-sync';
import { resultShape, elementType, OUTCOME_LENGTH_LIMIT } from './outcome.js';

/** The deepest the student's calls may go, in bytes of the engine's stack. */
const STACK_BYTES = 128 * 1024;
/** The WebAssembly memory beyond the JS heap's limit: the engine's own data and stack. */
const ENGINE_MB = 16;
const PAGES_PER_MB = 16; // 64 KiB pages

// Evaluated first, as a script: its closure holds the intrinsics the student's code may replace.
// TYPED is the host's list of argument kinds (src/grade/core/js-cases.js makes them).
const HARNESS = `(() => {
  'use strict';
  const AB = ArrayBuffer, F64 = Float64Array, isView = ArrayBuffer.isView, isArray = Array.isArray;
  const apply = Reflect.apply, parse = JSON.parse, define = Object.defineProperty, freeze = Object.freeze;
  const TYPED = { __proto__: null, Float32Array, Float64Array, Uint32Array, Uint16Array, Int32Array, Uint8Array };
  const resultShape = ${resultShape};
  const elementType = ${elementType};
  const quiet = () => undefined;
  define(globalThis, 'console', { value: freeze({ __proto__: null, log: quiet, info: quiet, warn: quiet, error: quiet, debug: quiet, trace: quiet }), writable: true, configurable: true });
  // Arguments from JSON (own data properties only), typed arrays as { typed, data }.
  const decode = (a) => {
    if (a === null || typeof a !== 'object') return a;
    if (isArray(a)) { for (let k = 0; k < a.length; k++) a[k] = decode(a[k]); return a; }
    const d = a.data, t = new TYPED[a.typed](d.length);
    for (let k = 0; k < d.length; k++) t[k] = d[k];
    return t;
  };
  return (fn, json) => {
    const result = apply(fn, undefined, decode(parse(json)));
    const n = resultShape(result, isView, ${OUTCOME_LENGTH_LIMIT});
    if (typeof n === 'string') return n;
    const buffer = new AB(8 * n), out = new F64(buffer);
    for (let k = 0; k < n; k++) {
      const x = result[k];
      if (typeof x !== 'number') return elementType(x, k, isView, isArray);
      out[k] = x;
    }
    return buffer;
  };
})()`;

// Arguments as JSON text: typed arrays as { typed, data } (the batch sends them so already).
const argsJson = (args) => JSON.stringify(args, (k, v) => (ArrayBuffer.isView(v) ? { typed: v.constructor.name, data: Array.from(v) } : v));

const escapeRe = (s) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

// A property of a handle as a host string or number (a getter of the student's may run: it is
// still inside the limits), or undefined.
function read(ctx, handle, key) {
  try {
    const h = ctx.getProp(handle, key);
    try {
      const t = ctx.typeof(h);
      return t === 'string' ? ctx.getString(h) : t === 'number' ? ctx.getNumber(h) : undefined;
    } finally { h.dispose(); }
  } catch { return undefined; }
}

/** A thrown value as { error, line?, column? }: "Name: message (at line L, column C)" in `file`. */
function describe(ctx, err, file) {
  const kind = ctx.typeof(err);
  if (kind === 'string') return { error: `threw ${JSON.stringify(ctx.getString(err).slice(0, 200))} (not an Error)` };
  if (kind === 'number') return { error: `threw ${ctx.getNumber(err)} (not an Error)` };
  if (kind !== 'object' && kind !== 'function') return { error: `threw ${kind} (not an Error)` };
  const name = String(read(ctx, err, 'name') ?? 'Error').slice(0, 100);
  const message = String(read(ctx, err, 'message') ?? '').slice(0, 500);
  const stack = String(read(ctx, err, 'stack') ?? '');
  const at = new RegExp(`${escapeRe(file)}:(\\d+):(\\d+)`).exec(stack);
  const line = at ? Number(at[1]) : undefined, column = at ? Number(at[2]) : undefined;
  return { error: `${name}: ${message}${at ? ` (at line ${line}, column ${column})` : ''}`, name, message };
}

/**
 * Run `calls` on `modules` in a fresh instance of QuickJS (`wasmModule`: the release-sync
 * variant's WebAssembly.Module, compiled once by the host). `onCall(k)` / `onLoad(file)` are told
 * before each call and module, so a host that has to stop the thread from outside knows where it
 * was. The student's code runs synchronously, within `timeoutMs` of the instance being ready.
 */
export async function runIsolated(wasmModule, modules, calls, { timeoutMs = 10_000, memoryMb = 256, now = Date.now, onCall, onLoad } = {}) {
  const wasmMemory = new WebAssembly.Memory({ initial: ENGINE_MB * PAGES_PER_MB, maximum: (memoryMb + ENGINE_MB) * PAGES_PER_MB });
  const QuickJS = await newQuickJSWASMModuleFromVariant(newVariant(RELEASE_SYNC, { wasmModule, wasmMemory }));
  const outcomes = new Array(calls.length).fill(null);
  const deadline = now() + timeoutMs;
  let late = false;
  let refused = null;
  const runtime = QuickJS.newRuntime();
  runtime.setMemoryLimit(memoryMb * 1024 * 1024);
  runtime.setMaxStackSize(STACK_BYTES);
  runtime.setInterruptHandler(() => (late ||= now() > deadline));
  // Every import is refused: a submission is one self-contained module.
  runtime.setModuleLoader((name) => {
    refused = name;
    return { error: new Error(`import of "${name}" refused: a submission is one self-contained module, with no imports`) };
  });
  const ctx = runtime.newContext();
  let at = null, loading = null;
  // A thrown value as { stop } (the run's end: a limit) or { thrown } (the student's answer).
  const caught = (err, file) => {
    if (late) return { stop: { kind: 'timeout', message: `did not finish within ${timeoutMs / 1000} s and was stopped` } };
    const d = describe(ctx, err, file);
    err.dispose();
    if (d.name === 'InternalError' && /out of memory/.test(d.message)) return { stop: { kind: 'memory', message: `ran out of memory (its limit is ${memoryMb} MB) and was stopped` } };
    return { thrown: d };
  };
  // A module with a top-level await evaluates to a promise of its exports (an import() in it is
  // refused as any import is): its jobs are run here and the promise read as settled or not.
  const settled = (r) => {
    if (r.error) return r;
    const state = ctx.getPromiseState(r.value);
    if (state.notAPromise) return r;
    runtime.executePendingJobs();
    const after = ctx.getPromiseState(r.value);
    r.value.dispose();
    return after.type === 'fulfilled' ? { value: after.value } : after.type === 'rejected' ? { error: after.error } : { pending: true };
  };
  const body = () => {
    const h = ctx.evalCode(HARNESS, 'harness.js');
    if (h.error) { h.error.dispose(); throw new Error('the isolate\'s harness did not start'); }
    const harness = h.value;
    const loaded = {};
    for (const [file, source] of Object.entries(modules)) {
      onLoad?.(file);
      loading = file;
      refused = null;
      const r = settled(ctx.evalCode(source, file, { type: 'module' }));
      if (r.error) {
        const { stop, thrown } = caught(r.error, file);
        if (stop) return { outcomes, failure: { ...stop, call: null, loading: file } };
        loaded[file] = { failure: refused ? { error: thrown.message, code: 'ERR_ACCESS_DENIED' } : { error: thrown.error } };
      } else if (r.pending) loaded[file] = { failure: { error: 'its top-level await never finished: a submission is evaluated at once, with nothing to wait for' } };
      else loaded[file] = { module: r.value };
    }
    loading = null;
    for (let k = 0; k < calls.length; k++) {
      const c = calls[k];
      onCall?.(k);
      at = k;
      const m = loaded[c.file];
      // structural: the function could not be called at all (never an answer, not even a throw).
      if (!m) { outcomes[k] = { error: `no module ${c.file}`, structural: true }; continue; }
      if (m.failure) { outcomes[k] = { ...m.failure, error: `${c.file} did not load: ${m.failure.error}`, structural: true }; continue; }
      const fn = ctx.getProp(m.module, c.name);
      try {
        if (ctx.typeof(fn) !== 'function') { outcomes[k] = { error: `${c.file} does not export a function named ${c.name} (export function ${c.name}(...) { ... })`, structural: true }; continue; }
        const json = ctx.newString(argsJson(c.args));
        const r = ctx.callFunction(harness, ctx.undefined, fn, json);
        json.dispose();
        if (r.error) {
          const { stop, thrown } = caught(r.error, c.file);
          if (stop) return { outcomes, failure: { ...stop, call: k, loading: null } };
          outcomes[k] = { error: thrown.error };
          continue;
        }
        outcomes[k] = ctx.typeof(r.value) === 'string' ? { type: ctx.getString(r.value) } : { values: numbersOf(ctx, r.value) };
        r.value.dispose();
      } finally { fn.dispose(); }
    }
    return { outcomes, failure: null };
  };
  // The runtime is not disposed: the whole instance, its memory with it, is dropped with the run.
  try {
    return body();
  } catch (err) {
    // The engine itself gave way (a native stack overflow, say), not a student's throw: the run stops.
    return { outcomes, failure: { kind: 'crash', message: `stopped before it finished (${err?.message ?? err})`, call: at, loading } };
  }
}

// The harness's Float64Array, copied out of the WebAssembly memory into the host's own numbers.
function numbersOf(ctx, buffer) {
  return Array.from(new Float64Array(new Uint8Array(ctx.getArrayBuffer(buffer).value).buffer));
}
