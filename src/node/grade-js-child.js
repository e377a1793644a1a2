// The sandbox's inside: runs one student's JavaScript modules on the grader's inputs. Started by
// src/node/grade-sandbox.js under Node's permission model (it may read this file and nothing
// else: no writes, no child processes, no worker threads) with a time and memory limit; a
// student's code is a stranger's code on the instructor's machine.
//
// It reads one JSON object from stdin: { modules: { file: source }, calls: [{ file, name, args }] },
// imports each module from its text (a data: URL, so nothing is resolved on disk and the module
// is an ES module wherever it lies), calls each function and writes one line per call to file
// descriptor 3 (a pipe of its own: what the student's code prints goes to stdout, apart),
// "@@<nonce> <json>", where json is { values } (NaN and the infinities as strings), { type }
// (not a list of numbers) or { error, code }. The nonce arrives on stdin, so lines the student's
// own code prints cannot pass for results; "@@<nonce> call k" before each call lets the parent say
// which call hung. It imports only src/grade/outcome.js (what a result is, the page's rule too),
// which imports nothing: the sandbox lets it read that file and its own script, nothing more.
import { writeSync } from 'node:fs';
import { outcomeOf, encodeNumber } from '../grade/outcome.js';

// Kept before any student code runs, which may replace the globals.
const stringify = JSON.stringify;
function write(text) {
  const buf = Buffer.from(`${text}\n`);
  for (let at = 0; at < buf.length;) {
    try { at += writeSync(3, buf, at); } catch (err) { if (err.code !== 'EAGAIN') throw err; }
  }
}
const TYPED = { Float32Array, Float64Array, Uint32Array, Uint16Array, Int32Array, Uint8Array };

function describeError(err) {
  if (err === null || typeof err !== 'object') return { error: `threw ${typeof err === 'string' ? JSON.stringify(err.slice(0, 200)) : String(err)} (not an Error)` };
  let message = String(err.message ?? err).slice(0, 500);
  if (err.code === 'ERR_ACCESS_DENIED') message = `${message} (${err.permission ?? 'permission'}${err.resource ? `: ${err.resource}` : ''})`;
  const at = /data:text\/javascript[^:]*:(\d+):(\d+)/.exec(String(err.stack ?? ''));
  return { error: `${err.name ?? 'Error'}: ${message}${at ? ` (at line ${at[1]})` : ''}`, code: typeof err.code === 'string' ? err.code : undefined };
}

function decodeArg(a) {
  if (a && typeof a === 'object' && typeof a.typed === 'string' && TYPED[a.typed]) return TYPED[a.typed].from(a.data);
  return Array.isArray(a) ? a.map(decodeArg) : a;
}

let text = '';
process.stdin.setEncoding('utf8');
for await (const chunk of process.stdin) text += chunk;
const { nonce, modules, calls } = JSON.parse(text);
const say = (k, obj) => write(`@@${nonce} ${k} ${stringify(obj)}`);

const loaded = {};
for (const [file, source] of Object.entries(modules)) {
  write(`@@${nonce} load ${stringify(file)}`);
  try {
    loaded[file] = { module: await import(`data:text/javascript;base64,${Buffer.from(source, 'utf8').toString('base64')}`) };
  } catch (err) {
    loaded[file] = { failure: describeError(err) };
  }
}
for (let k = 0; k < calls.length; k++) {
  const c = calls[k];
  write(`@@${nonce} call ${k}`);
  const m = loaded[c.file];
  let out;
  // structural: the function could not be called at all (never an answer, not even a throw).
  if (!m) out = { error: `no module ${c.file}`, structural: true };
  else if (m.failure) out = { ...m.failure, error: `${c.file} did not load: ${m.failure.error}`, structural: true };
  else if (typeof m.module[c.name] !== 'function') out = { error: `${c.file} does not export a function named ${c.name} (export function ${c.name}(...) { ... })`, structural: true };
  else {
    try {
      out = outcomeOf(m.module[c.name](...c.args.map(decodeArg)), encodeNumber);
    } catch (err) {
      out = describeError(err);
    }
  }
  say(`result ${k}`, out);
}
write(`@@${nonce} done`);
process.exit(0);
