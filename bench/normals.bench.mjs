// npm run bench -- normals
// 1. Area-weighted vertex normals on a 1M-triangle welded sphere against three.js
//    BufferGeometry.computeVertexNormals on the same arrays (the BufferAttributes wrap our
//    Float32Array and Uint32Array, nothing is copied). three keeps its normal attribute between
//    calls and zeroes it each time; the fair match is ours writing into a kept `out` too, and
//    ours allocating its output is shown beside it. Goal: at least 5x.
// 2. Angle-weighted normals on the same sphere against the npm package angle-normals, which
//    takes arrays of arrays: they are built once, outside the timed region. Goal: at least 2.5x.
//    The 1.5 million small arrays make every full collection slow: this group runs after the
//    first, is timed with and without compareMs's forced collection between runs (see below),
//    and ours is also timed before the arrays exist.
// 3. The lecture's O(V*F) recipe (for every vertex, every face) against the O(F) scatter, at
//    2.5k, 10k and 40k triangles: the recipe's time grows 16x when the mesh grows 4x.
// All timings are medians of interleaved runs (compareMs), in one process, one run.
import path from 'node:path';
import os from 'node:os';
import { BufferGeometry, BufferAttribute } from 'three';
import angleNormals from 'angle-normals';
import { sphere } from '../src/mesh/sphere.js';
import { vertexNormals } from '../src/mesh/normals.js';
import { normalError } from '../src/mesh/normal-error.js';
import { sphereNormal } from '../src/mesh/analytic.js';
import { ROOT, compareMs, medianMs, versionOf, writeResult, table } from './lib.mjs';

const quick = process.argv.includes('--quick');
const RUNS = quick ? 3 : 9;
const AREA_RUNS = quick ? 3 : 21; // cheap (about 0.15 s a round), and the noisiest ratio: more runs steady the median
const out = (s) => process.stdout.write(`${s}\n`);

// The largest angle between two normal arrays, in degrees (a check that the peers and we
// compute the same thing, not a timing): atan2(|a x b|, a . b), since acos of a dot product
// near 1 turns float32 rounding into hundredths of a degree.
function maxAngle(a, b) {
  let worst = 0;
  for (let i = 0; i < a.length; i += 3) {
    const cx = a[i + 1] * b[i + 2] - a[i + 2] * b[i + 1], cy = a[i + 2] * b[i] - a[i] * b[i + 2], cz = a[i] * b[i + 1] - a[i + 1] * b[i];
    worst = Math.max(worst, Math.atan2(Math.hypot(cx, cy, cz), a[i] * b[i] + a[i + 1] * b[i + 1] + a[i + 2] * b[i + 2]));
  }
  return (worst * 180) / Math.PI;
}

// compareMs calls gc() before each run when node has --expose-gc (bench/run.mjs gives it);
// this runs fn with that call switched off.
function withoutForcedCollections(fn) {
  const gc = globalThis.gc;
  globalThis.gc = undefined;
  try { return fn(); } finally { globalThis.gc = gc; }
}

// The lecture's recipe, literally: for every vertex, sum the unit normals of the faces that
// contain it, testing every face. Typed arrays, so the comparison is about the loop, not
// about allocation.
function lectureVertexNormals(positions, cells) {
  const F = cells.length / 3, V = positions.length / 3;
  const fn = new Float64Array(F * 3);
  for (let f = 0; f < F; f++) {
    const a = cells[f * 3] * 3, b = cells[f * 3 + 1] * 3, c = cells[f * 3 + 2] * 3;
    const ux = positions[b] - positions[a], uy = positions[b + 1] - positions[a + 1], uz = positions[b + 2] - positions[a + 2];
    const vx = positions[c] - positions[a], vy = positions[c + 1] - positions[a + 1], vz = positions[c + 2] - positions[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const l = Math.hypot(nx, ny, nz) || 1;
    fn[f * 3] = nx / l; fn[f * 3 + 1] = ny / l; fn[f * 3 + 2] = nz / l;
  }
  const normals = new Float32Array(V * 3);
  for (let v = 0; v < V; v++) {
    let x = 0, y = 0, z = 0;
    for (let f = 0; f < F; f++) {
      if (cells[f * 3] === v || cells[f * 3 + 1] === v || cells[f * 3 + 2] === v) {
        x += fn[f * 3]; y += fn[f * 3 + 1]; z += fn[f * 3 + 2];
      }
    }
    const l = Math.hypot(x, y, z) || 1;
    normals[v * 3] = x / l; normals[v * 3 + 1] = y / l; normals[v * 3 + 2] = z / l;
  }
  return normals;
}

const big = sphere({ segments: 1000, rings: 501 });
const V = big.positions.length / 3, F = big.cells.length / 3;
out(`sphere 1000 x 501: ${F} triangles, ${V} vertices; three ${versionOf('three')}, angle-normals ${versionOf('angle-normals')}, node ${process.version}`);
out(`machine: ${os.cpus().length} cores, load average ${os.loadavg().map((x) => x.toFixed(2)).join(' ')} (other work on the machine shows up in every number below)`);

// 1. Area weights against three.js.
const geometry = new BufferGeometry();
geometry.setAttribute('position', new BufferAttribute(big.positions, 3));
geometry.setIndex(new BufferAttribute(big.cells, 1));
const kept = new Float32Array(V * 3);
const area = compareMs({
  three: () => geometry.computeVertexNormals(),
  ours: () => vertexNormals(big.positions, big.cells, { weighting: 'area', out: kept }),
  oursAllocating: () => vertexNormals(big.positions, big.cells, { weighting: 'area' }),
}, { runs: AREA_RUNS, warmup: 2 });
const areaRatio = area.three / area.ours;
const areaDiff = maxAngle(geometry.getAttribute('normal').array, kept);
// Against the sphere's true normal p / |p|: three sums in float32, which shows at the poles,
// where 1000 triangles meet.
const truth = (normals) => normalError(normals, big.positions, sphereNormal);
const areaTruth = { three: truth(geometry.getAttribute('normal').array), ours: truth(kept) };
out(`\n1. area weights, 1M triangles (medians of ${AREA_RUNS} interleaved runs):`);
out(`  three.js computeVertexNormals: ${area.three.toFixed(1)} ms`);
out(`  ours, into a kept array:       ${area.ours.toFixed(1)} ms  -> ${areaRatio.toFixed(2)}x faster (goal: 5x)`);
out(`  ours, allocating its output:   ${area.oursAllocating.toFixed(1)} ms  -> ${(area.three / area.oursAllocating).toFixed(2)}x`);
out(`  largest angle between the two results: ${areaDiff.toExponential(2)} degrees; largest error against p/|p|: three ${areaTruth.three.max.toExponential(2)}, ours ${areaTruth.ours.max.toExponential(2)} degrees`);
geometry.dispose();

// 2. Angle weights against angle-normals (its input built here, untimed). compareMs forces a
// full collection before every run; with the peer's 1.5 million small arrays in the heap, each
// one leaves a long concurrent sweep behind, which on a 2-core machine slows whatever runs
// next. So this group is timed twice: as the other groups are, and with the forced collection
// off (each candidate then pays for the garbage it makes, as it would in use). Ours is also
// timed alone first, before the peer's arrays exist.
const angleAlone = medianMs(() => vertexNormals(big.positions, big.cells, { weighting: 'angle', out: kept }), { runs: RUNS, warmup: 2 });
let nestedCells = [];
let nestedPositions = [];
for (let i = 0; i < big.cells.length; i += 3) nestedCells.push([big.cells[i], big.cells[i + 1], big.cells[i + 2]]);
for (let i = 0; i < big.positions.length; i += 3) nestedPositions.push([big.positions[i], big.positions[i + 1], big.positions[i + 2]]);
const angleCandidates = {
  angleNormals: () => angleNormals(nestedCells, nestedPositions),
  ours: () => vertexNormals(big.positions, big.cells, { weighting: 'angle', out: kept }),
};
const angleForced = compareMs(angleCandidates, { runs: RUNS, warmup: 2 });
const angle = withoutForcedCollections(() => compareMs(angleCandidates, { runs: RUNS, warmup: 2 }));
const angleRatio = angle.angleNormals / angle.ours;
const angleForcedRatio = angleForced.angleNormals / angleForced.ours;
const flatPeer = new Float32Array(V * 3);
angleNormals(nestedCells, nestedPositions).forEach((n, v) => flatPeer.set(n, v * 3));
const angleDiff = maxAngle(flatPeer, kept);
const angleTruth = { angleNormals: truth(flatPeer), ours: truth(kept) };
nestedCells = nestedPositions = null;
out(`\n2. angle weights, 1M triangles (arrays of arrays for angle-normals built outside the timing):`);
out(`  angle-normals: ${angle.angleNormals.toFixed(1)} ms`);
out(`  ours:          ${angle.ours.toFixed(1)} ms  -> ${angleRatio.toFixed(2)}x faster (goal: 2.5x)`);
out(`  with a forced full collection before each run: angle-normals ${angleForced.angleNormals.toFixed(1)} ms, ours ${angleForced.ours.toFixed(1)} ms -> ${angleForcedRatio.toFixed(2)}x`);
out(`  ours alone, before the peer's arrays were built: ${angleAlone.toFixed(1)} ms`);
out(`  largest angle between the two results: ${angleDiff.toExponential(2)} degrees; largest error against p/|p|: angle-normals ${angleTruth.angleNormals.max.toExponential(2)}, ours ${angleTruth.ours.max.toExponential(2)} degrees`);

// 3. The lecture's O(V*F) loop against the O(F) scatter.
const rows = [];
for (const [segments, rings] of [[50, 26], [100, 51], [200, 101]]) {
  const m = sphere({ segments, rings });
  const f = m.cells.length / 3, v = m.positions.length / 3;
  const runs = quick || f > 20000 ? 1 : 3;
  const lecture = medianMs(() => lectureVertexNormals(m.positions, m.cells), { runs, warmup: f > 20000 ? 0 : 1 });
  const ours = medianMs(() => vertexNormals(m.positions, m.cells), { runs: 15, warmup: 3 });
  rows.push({ triangles: f, vertices: v, 'V*F': (v * f).toExponential(2), 'lecture O(V*F) ms': lecture.toFixed(1), 'ours O(F) ms': ours.toFixed(3), 'lecture / ours': Math.round(lecture / ours), 'lecture ns per V*F': ((lecture * 1e6) / (v * f)).toFixed(2) });
}
out(`\n3. the lecture's recipe against the O(F) pass (unweighted):`);
out(table(rows, Object.keys(rows[0])));
out('  Each 4x in triangles makes the lecture loop about 16x slower (V and F both grow 4x) and the O(F) pass about 4x.');

const file = writeResult('normals', {
  mesh: { segments: 1000, rings: 501, triangles: F, vertices: V },
  peers: { three: versionOf('three'), 'angle-normals': versionOf('angle-normals') },
  runs: RUNS,
  areaRuns: AREA_RUNS,
  area: { ...area, ratio: areaRatio, goal: 5, maxAngleDeg: areaDiff, maxErrorDeg: { three: areaTruth.three.max, ours: areaTruth.ours.max } },
  angle: { ...angle, forcedCollections: { ...angleForced, ratio: angleForcedRatio }, oursAlone: angleAlone, ratio: angleRatio, goal: 2.5, maxAngleDeg: angleDiff, maxErrorDeg: { angleNormals: angleTruth.angleNormals.max, ours: angleTruth.ours.max } },
  loadAverage: os.loadavg(),
  lecture: rows,
});
out(`results: ${path.relative(ROOT, file)}`);
