// The Practice page's JavaScript runner: a dedicated Worker (a fresh one per run, terminated by
// the page should it run past its time limit) in which the student's module runs in the same
// QuickJS isolate as in the batch (src/grade/core/js-isolate.js): the language and nothing else, no
// worker globals (postMessage, fetch, importScripts), a memory cap and a deadline. The page's
// counterpart of src/grade/batch/js-child.js, with the same outcomes.
//
// In: { nonce, modules: { file: source }, calls: [{ file, name, args }], limitMs }. Out: { nonce,
// load: file } before each module (the isolate is ready: the page's limit starts), { nonce,
// call: k } before each call, { nonce, result: k, outcome } per call that ran, then { nonce,
// done: true } or { nonce, failure: { kind, message, call, loading } } (a time or memory limit).
// An outcome is { values } (NaN and the infinities as themselves), { type } or { error, ... }.
import wasmUrl from '@jitl/quickjs-wasmfile-release-sync/wasm?url';
import { runIsolated } from '../core/js-isolate.js';

// The page's own asset (bundled at build time), compiled while the page sends the run.
const wasmModule = WebAssembly.compileStreaming(fetch(wasmUrl));

/** The page's isolate's memory: a few of the exercises' meshes need well under a megabyte. */
const MEMORY_MB = 64;

self.onmessage = async ({ data }) => {
  self.onmessage = null; // one run per worker
  const { nonce, modules, calls, limitMs = 2000 } = data;
  const run = await runIsolated(await wasmModule, modules, calls, {
    timeoutMs: limitMs, memoryMb: MEMORY_MB,
    onLoad: (file) => self.postMessage({ nonce, load: file }),
    onCall: (k) => self.postMessage({ nonce, call: k }),
  });
  run.outcomes.forEach((outcome, k) => { if (outcome) self.postMessage({ nonce, result: k, outcome }); });
  self.postMessage(run.failure ? { nonce, failure: run.failure } : { nonce, done: true });
};
