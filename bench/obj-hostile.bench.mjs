// npm run bench -- obj-hostile
// parseOBJ on hostile text: how long each 1-3 MB pathological input takes (goal: linear in the
// text, under 2 s each here, where a quadratic pass would take hours), and the slowest of 500
// random mutations of a small valid file (goal: under 1 s; it takes well under a millisecond).
// tests/mesh/obj.test.js checks what parseOBJ returns for the same inputs; the time lives here.
import os from 'node:os';
import path from 'node:path';
import { readFileSync } from 'node:fs';
import { parseOBJ, OBJError } from '../src/mesh/obj.js';
import { ROOT, medianMs, writeResult, table } from './lib.mjs';

const out = (s) => process.stdout.write(`${s}\n`);
const parse = (text) => { try { parseOBJ(text); } catch (err) { if (!(err instanceof OBJError)) throw err; } };

const TEXTS = [
  ['a 500,000-vertex polygon', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf ' + '1 2 3 '.repeat(166666) + '\n'],
  ['a million-digit number', `v 1${'0'.repeat(1e6)} 0 0\nf 1 1 1\n`],
  ['a million continuations', `v 0 0 0${' \\\n'.repeat(1e6)}\nf 1 1 1\n`],
  ['a million slashes', `v 0 0 0\nf 1${'/'.repeat(1e6)}\n`],
  ['a million comment characters', `#${'#'.repeat(1e6)}\nv 0 0 0\nf 1 1 1\n`],
  ['a million unknown statements', 'x\n'.repeat(5e5) + 'v 0 0 0\nf 1 1 1\n'],
];
const GOAL_MS = 2000, MUTATION_GOAL_MS = 1000;

out(`node ${process.version}; machine: ${os.cpus().length} cores, load average ${os.loadavg().map((x) => x.toFixed(2)).join(' ')}`);
const rows = [];
let failed = 0;
for (const [name, text] of TEXTS) {
  const ms = medianMs(() => parse(text), { runs: 5, warmup: 1 });
  const mb = text.length / 1e6;
  if (ms > GOAL_MS) failed++;
  rows.push({ text: name, MB: mb.toFixed(1), 'median ms': ms.toFixed(1), 'MB/s': (mb / (ms / 1000)).toFixed(0), goal: `< ${GOAL_MS} ms`, met: ms < GOAL_MS ? 'yes' : 'NO' });
}

// The same mutations as the test's (seeded), each timed.
let s = 12345 >>> 0;
const random = () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 2 ** 32; };
const base = readFileSync(path.join(ROOT, 'tests', 'fixtures', 'forms.obj'), 'utf8');
const alphabet = ' \t\n\r/\\#-+.e0123456789vfnt';
let worst = 0;
for (let k = 0; k < 500; k++) {
  let text = base;
  const edits = 1 + Math.floor(random() * 8);
  for (let e = 0; e < edits; e++) {
    const at = Math.floor(random() * text.length);
    const ch = alphabet[Math.floor(random() * alphabet.length)];
    const op = random();
    text = op < 0.33 ? text.slice(0, at) + text.slice(at + 1) : op < 0.66 ? text.slice(0, at) + ch + text.slice(at) : text.slice(0, at) + ch + text.slice(at + 1);
  }
  const t0 = performance.now();
  parse(text);
  worst = Math.max(worst, performance.now() - t0);
}
if (worst > MUTATION_GOAL_MS) failed++;
rows.push({ text: `the slowest of 500 mutations of forms.obj (${(base.length / 1000).toFixed(1)} KB)`, MB: (base.length / 1e6).toFixed(4), 'median ms': worst.toFixed(2), 'MB/s': '', goal: `< ${MUTATION_GOAL_MS} ms`, met: worst < MUTATION_GOAL_MS ? 'yes' : 'NO' });
out(`\n${table(rows, Object.keys(rows[0]))}`);
const file = writeResult('obj-hostile', { loadAverage: os.loadavg(), rows });
out(`results: ${path.relative(ROOT, file)}`);
process.exit(failed ? 1 : 0);
