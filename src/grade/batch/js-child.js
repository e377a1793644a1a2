// The batch's sandbox thread: a worker_thread holding QuickJS's compiled WebAssembly, which runs
// each submission's JavaScript in an isolate of its own (src/grade/core/js-isolate.js: the language and
// nothing else, a memory cap, a deadline). The student's code never touches this thread's Node:
// no process, require, import, file, socket or signal reaches into the isolate. It is a thread
// and not a process, so it ends with the grader, whatever the grader dies of.
//
// In: { id, modules, calls, timeoutMs, memoryMb }. Out: { id, load: file } and { id, call: k }
// as it goes (so the parent still knows where it was if it has to terminate the thread), then
// { id, result: { outcomes, failure } }.
import { parentPort } from 'node:worker_threads';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { runIsolated } from '../core/js-isolate.js';

// Compiled once per thread; each run instantiates it afresh, with its own memory.
const wasmModule = new WebAssembly.Module(readFileSync(createRequire(import.meta.url).resolve('@jitl/quickjs-wasmfile-release-sync/wasm')));

parentPort.on('message', async ({ id, modules, calls, timeoutMs, memoryMb }) => {
  const result = await runIsolated(wasmModule, modules, calls, {
    timeoutMs, memoryMb,
    onLoad: (file) => parentPort.postMessage({ id, load: file }),
    onCall: (k) => parentPort.postMessage({ id, call: k }),
  });
  parentPort.postMessage({ id, result });
});
parentPort.postMessage({ ready: true });
