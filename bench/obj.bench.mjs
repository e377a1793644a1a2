// npm run bench -- obj
// OBJ text to a mesh: parseOBJ (indexed and welded: shared positions, faces as indices)
// against three.js OBJLoader.parse (triangle soup: every face corner its own position, normal
// and uv), on generated text of at least 30 MB, interleaved in one process. Goal: at least 5x.
//  1. a sphere with v, vt and vn lines and `f v/vt/vn` faces, the form exporters write;
//  2. a sphere with v lines and `f v` faces only, where three builds positions alone.
// The text is generated before the timing, once, with 6 decimals (as most exporters print).
// MB/s counts the text's characters (all ASCII here: bytes) per second.
// Each pair is timed twice: as compareMs does by default, with a forced full collection before
// every run, and without it. three leaves a few hundred MB of garbage per parse; the forced
// collection of it leaves a concurrent sweep behind that, on a 2-core machine, slows whatever
// runs next. Without it each candidate pays for the garbage it makes, as it would in use.
import path from 'node:path';
import os from 'node:os';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { sphere } from '../src/mesh/sphere.js';
import { parseOBJ } from '../src/mesh/obj.js';
import { vertexNormals } from '../src/mesh/normals.js';
import { ROOT, compareMs, versionOf, writeResult, table } from './lib.mjs';

const quick = process.argv.includes('--quick');
const RUNS = quick ? 3 : 7;
const out = (s) => process.stdout.write(`${s}\n`);

function generate({ segments, rings, full }) {
  const m = sphere({ segments, rings });
  const V = m.positions.length / 3;
  const n = full ? vertexNormals(m.positions, m.cells) : null;
  const f = (x) => x.toFixed(6);
  const lines = [`# generated: UV sphere ${segments} x ${rings}, ${V} vertices, ${m.cells.length / 3} triangles`, 'o sphere'];
  for (let v = 0; v < V; v++) lines.push(`v ${f(m.positions[v * 3])} ${f(m.positions[v * 3 + 1])} ${f(m.positions[v * 3 + 2])}`);
  if (full) {
    for (let v = 0; v < V; v++) lines.push(`vt ${f((v % segments) / segments)} ${f(Math.floor(v / segments) / rings)}`);
    for (let v = 0; v < V; v++) lines.push(`vn ${f(n[v * 3])} ${f(n[v * 3 + 1])} ${f(n[v * 3 + 2])}`);
  }
  const ref = full ? (i) => `${i}/${i}/${i}` : (i) => `${i}`;
  for (let c = 0; c < m.cells.length; c += 3) lines.push(`f ${ref(m.cells[c] + 1)} ${ref(m.cells[c + 1] + 1)} ${ref(m.cells[c + 2] + 1)}`);
  lines.push('');
  return { text: lines.join('\n'), vertices: V, triangles: m.cells.length / 3 };
}

// compareMs calls gc() before each run when node has --expose-gc (bench/run.mjs gives it);
// this runs fn with that call switched off.
function withoutForcedCollections(fn) {
  const gc = globalThis.gc;
  globalThis.gc = undefined;
  try { return fn(); } finally { globalThis.gc = gc; }
}

const loader = new OBJLoader();
const rows = [];
const results = [];
out(`three ${versionOf('three')} OBJLoader, node ${process.version}, medians of ${RUNS} interleaved runs`);
out(`machine: ${os.cpus().length} cores, load average ${os.loadavg().map((x) => x.toFixed(2)).join(' ')}`);
for (const spec of [
  { name: 'v, vt, vn; f v/vt/vn', segments: 420, rings: 420, full: true },
  { name: 'v only; f v', segments: 650, rings: 650, full: false },
]) {
  let { text, vertices, triangles } = generate(spec);
  const mb = text.length / 1e6;
  // What each returns, checked once (untimed).
  const ours = parseOBJ(text);
  const group = loader.parse(text);
  const soup = group.children[0].geometry.getAttribute('position').count;
  if (ours.positions.length / 3 !== vertices || ours.cells.length / 3 !== triangles) throw new Error('parseOBJ read the wrong mesh');
  if (soup !== 3 * triangles) throw new Error('OBJLoader read the wrong mesh');
  const candidates = { three: () => loader.parse(text), ours: () => parseOBJ(text) };
  const forced = compareMs(candidates, { runs: RUNS, warmup: 2 });
  const t = withoutForcedCollections(() => compareMs(candidates, { runs: RUNS, warmup: 2 }));
  const ratio = t.three / t.ours, forcedRatio = forced.three / forced.ours;
  rows.push({
    text: spec.name, MB: mb.toFixed(1), triangles,
    'three ms': t.three.toFixed(0), 'three MB/s': (mb / (t.three / 1000)).toFixed(0),
    'ours ms': t.ours.toFixed(0), 'ours MB/s': (mb / (t.ours / 1000)).toFixed(0),
    'speed-up (three / ours)': `${ratio.toFixed(2)}x`,
    'forced gc: three / ours ms': `${forced.three.toFixed(0)} / ${forced.ours.toFixed(0)} = ${forcedRatio.toFixed(2)}x`,
    'three gives': `${soup} soup vertices`, 'ours gives': `${vertices} shared vertices`,
  });
  results.push({ ...spec, MB: mb, vertices, triangles, ms: t, ratio, forcedCollections: { ms: forced, ratio: forcedRatio }, goal: 5 });
  out(`  ${spec.name}: ${mb.toFixed(1)} MB, three ${t.three.toFixed(0)} ms, ours ${t.ours.toFixed(0)} ms: ${ratio.toFixed(2)}x (goal 5x); with forced collections ${forcedRatio.toFixed(2)}x`);
  text = null;
}
out(`\n${table(rows, Object.keys(rows[0]))}`);
const file = writeResult('obj', { peers: { three: versionOf('three') }, runs: RUNS, loadAverage: os.loadavg(), results });
out(`results: ${path.relative(ROOT, file)}`);
