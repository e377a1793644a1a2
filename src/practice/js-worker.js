// The Practice page's JavaScript runner: a dedicated Worker (no DOM, no access to the page, a
// fresh one per run, terminated by the page when it runs past its time limit) that imports a
// student's self-contained ES module from its text and calls its function on the grader's
// inputs — the page's counterpart of src/node/grade-js-child.js, whose outcomes it reproduces.
//
// Before the student's module is imported, what a module could reach out with is taken away
// (network, storage, more workers): the code is a stranger's, even in a student's own browser.
// What it posts itself carries no nonce and is ignored by the page.
//
// In: { nonce, modules: { file: source }, calls: [{ file, name, args }] } (typed arrays as they
// are). Out, per call: { nonce, call: k } when it starts, { nonce, result: k, outcome } when it
// is done, then { nonce, done: true }. An outcome is { values } (NaN and the infinities as
// themselves), { type } (not a list of numbers) or { error, structural? }: the outcome rule is
// src/grade/outcome.js, the batch's sandbox's too.
import { outcomeOf } from '../grade/outcome.js';

const post = self.postMessage.bind(self);
const createURL = URL.createObjectURL.bind(URL);
const revokeURL = URL.revokeObjectURL.bind(URL);
const BlobCtor = Blob;

const TAKEN = ['fetch', 'XMLHttpRequest', 'WebSocket', 'EventSource', 'WebTransport', 'importScripts', 'indexedDB', 'caches', 'Worker', 'SharedWorker', 'BroadcastChannel', 'Request', 'Response'];
function lockDown() {
  for (const name of TAKEN) {
    for (let o = self; o; o = Object.getPrototypeOf(o)) {
      try { if (Object.prototype.hasOwnProperty.call(o, name)) delete o[name]; } catch { /* not configurable: shadowed below */ }
    }
    try { Object.defineProperty(self, name, { value: undefined, writable: false, configurable: false }); } catch { /* already locked */ }
  }
}

function describeError(err) {
  if (err === null || typeof err !== 'object') return { error: `threw ${typeof err === 'string' ? JSON.stringify(err.slice(0, 200)) : String(err)} (not an Error)` };
  const message = String(err.message ?? err).slice(0, 500);
  const at = /blob:[^\s)]*?:(\d+):(\d+)/.exec(String(err.stack ?? ''));
  return { error: `${err.name ?? 'Error'}: ${message}${at ? ` (at line ${at[1]})` : ''}` };
}

self.onmessage = async ({ data }) => {
  self.onmessage = null; // one run per worker
  const { nonce, modules, calls } = data;
  const urls = Object.fromEntries(Object.entries(modules).map(([file, source]) => [file, createURL(new BlobCtor([source], { type: 'text/javascript' }))]));
  lockDown();
  const loaded = {};
  for (const [file, url] of Object.entries(urls)) {
    try {
      loaded[file] = { module: await import(/* @vite-ignore */ url) };
    } catch (err) {
      loaded[file] = { failure: describeError(err) };
    }
    revokeURL(url);
  }
  for (let k = 0; k < calls.length; k++) {
    const c = calls[k];
    post({ nonce, call: k });
    const m = loaded[c.file];
    let out;
    if (!m) out = { error: `no module ${c.file}`, structural: true };
    else if (m.failure) out = { error: `${c.file} did not load: ${m.failure.error}`, structural: true };
    else if (typeof m.module[c.name] !== 'function') out = { error: `${c.file} does not export a function named ${c.name} (export function ${c.name}(...) { ... })`, structural: true };
    else {
      try {
        out = outcomeOf(m.module[c.name](...c.args));
      } catch (err) {
        out = describeError(err);
      }
    }
    post({ nonce, result: k, outcome: out });
  }
  post({ nonce, done: true });
};
