// npm run bench -- grade: a class's batch, 200 submissions x every exercise, graded end to end
// as `npm run grade -- --exercise all` does it (references drawn once per exercise scene, GLSL
// drawn by the worker pool, JS run in the QuickJS isolate, one run per submission, results.json,
// grades.csv and report.html written). Goal: at most 20 s of wall time on 2 cores at load <= 2.
//
// The submissions are all different programs, as a class's are: each exercise's region is the
// solution or one of its mistakes (seeded), and every shader file carries a constant of its own
// (a factor 1 + m 2^-23 with m its own, from a salt drawn per run: a float32 of its own, a change
// of far less than a level) so that no two compile to the same text and no shader cache, in
// memory or on disk, can answer for the compiler.
//
// The machine is shared: besides the wall-clock time, the CPU time of this process and all its
// children (the workers, the sandboxes) is reported, which other people's load does not inflate
// much, and the wall time it would take on two idle cores (CPU time / 2) beside it.
// Side by side in the same run: Mesa's softpipe (the grader's default) and llvmpipe on the same
// first submissions.
import { mkdtempSync, mkdirSync, writeFileSync, rmSync, readFileSync } from 'node:fs';
import { tmpdir, cpus } from 'node:os';
import path from 'node:path';
import { loadExercises } from '../src/grade/batch/exercise-files.js';
import { createGrader } from '../src/grade/batch/batch.js';
import { writeOutputs } from '../src/grade/batch/report.js';
import { replaceRegion } from '../src/grade/core/regions.js';
import { writeResult, table } from './lib.mjs';

const arg = (name, dflt) => { const a = process.argv.find((x) => x.startsWith(`--${name}=`)); return a ? Number(a.split('=')[1]) : dflt; };
const N = arg('submissions', 200);
const COMPARE = arg('compare', 20);

function rng(seed) {
  let a = seed >>> 0;
  return () => { a = (a + 0x6d2b79f5) >>> 0; let t = a; t = Math.imul(t ^ (t >>> 15), t | 1); t ^= t + Math.imul(t ^ (t >>> 7), t | 61); return ((t ^ (t >>> 14)) >>> 0) / 4294967296; };
}

// A line each shader file has, and the same line scaled by a factor of the submission's own.
const SALTED = {
  'phong-reflection.glsl': ['  return Ra + Rd + Rs;', (f) => `  return (Ra + Rd + Rs) * ${f};`],
  'lights.glsl': ['  return R;', (f) => `  return R * ${f};`],
  'gouraud.vert': ['  gl_Position = u_projection * p;', (f) => `  gl_Position = u_projection * (p * ${f});`],
  'phong.frag': ['  vec3 R = lighting(v_position, n, v);', (f) => `  vec3 R = lighting(v_position, n, v) * ${f};`],
  'phong.vert': ['  gl_Position = u_projection * p;', (f) => `  gl_Position = u_projection * (p * ${f});`],
};

function writeClass(dir, exercises, n, salt) {
  const random = rng(2026);
  const subs = [];
  for (let k = 0; k < n; k++) {
    const files = {};
    for (const ex of exercises) for (const f of ex.files) files[f] ??= ex.solution[f];
    for (const ex of exercises) {
      if (random() < 0.7) continue; // most students get most exercises right
      const variants = ex.mistakes.filter((m) => m.variant);
      const f = ex.files[0];
      const body = variants.length && random() < 0.8 ? Object.values(variants[Math.floor(random() * variants.length)].variant)[0] : null;
      const text = body ? ex.mistakes.find((m) => m.variant && Object.values(m.variant)[0] === body).files[f] : ex.starter[f];
      // Only this exercise's region: the rest of the file stays as the student had it.
      files[f] = replaceRegion(files[f], ex.id, extract(text, ex.id), f);
    }
    const factor = 1 + (1 + ((salt + k) % 8000)) * 2 ** -23;
    for (const [f, [line, salted]] of Object.entries(SALTED)) {
      if (files[f]?.includes(line)) files[f] = files[f].replace(line, salted(factor.toPrecision(12)));
    }
    const p = path.join(dir, `student-${String(k).padStart(3, '0')}`);
    mkdirSync(p, { recursive: true });
    for (const [f, t] of Object.entries(files)) writeFileSync(path.join(p, f), t);
    subs.push({ name: path.basename(p), path: p });
  }
  return subs;
}

function extract(text, id) {
  const lines = text.split('\n');
  const out = [];
  let inside = false;
  for (const l of lines) {
    if (new RegExp(`// -{4} END OF YOUR CODE \\(${id}\\)`).test(l)) { inside = false; out.push('// ---- NEXT BLOCK ----'); continue; }
    if (inside) out.push(l);
    if (new RegExp(`// -{4} YOUR CODE \\(${id}\\)`).test(l)) inside = true;
  }
  out.pop();
  return out.join('\n');
}

// CPU seconds of this process and of its children that have exited (Linux: /proc/self/stat
// utime, stime, cutime, cstime, in clock ticks of 1/100 s).
function cpuSeconds() {
  const f = readFileSync('/proc/self/stat', 'utf8').split(') ')[1].split(' ');
  return (Number(f[11]) + Number(f[12]) + Number(f[13]) + Number(f[14])) / 100;
}

async function run(exercises, subs, driver, out) {
  const c0 = cpuSeconds();
  const t0 = performance.now();
  const grader = await createGrader({ exercises, driver, cacheDir: null }); // drawn here, not read back from an earlier run
  const t1 = performance.now();
  const graded = await grader.grade(subs);
  const t2 = performance.now();
  if (out) await writeOutputs(out, graded, exercises, { executionTime: (t2 - t0) / 1000 });
  const t3 = performance.now();
  const stats = { ...grader.stats, ...grader.pool.stats };
  grader.close();
  await new Promise((r) => setTimeout(r, 500)); // the workers exit and are reaped: their CPU counts
  const cpu = cpuSeconds() - c0;
  const full = graded.filter((g) => g.exercises.every((e) => e.score === e.max)).length;
  return { references: (t1 - t0) / 1000, grading: (t2 - t1) / 1000, outputs: (t3 - t2) / 1000, total: (t3 - t0) / 1000, cpu, stats, full };
}

const exercises = await loadExercises();
const dir = mkdtempSync(path.join(tmpdir(), 'shading-lab-grade-bench-'));
const salt = Math.floor(Math.random() * 1e6);
const subs = writeClass(dir, exercises, N, salt);
process.stdout.write(`${N} submissions x ${exercises.length} exercises (${exercises.filter((e) => e.kind === 'glsl').length} GLSL, ${exercises.filter((e) => e.kind === 'js').length} JS), ${cpus().length} CPUs\n`);

const main = await run(exercises, subs, 'softpipe', path.join(dir, 'out'));
process.stdout.write(`\nThe batch (softpipe, the default), end to end:\n${table([
  { stage: 'references (drawn once per scene)', s: main.references.toFixed(1) },
  { stage: `grading (${main.stats.glslJobs} GLSL jobs, ${main.stats.jsChildren} JS children)`, s: main.grading.toFixed(1) },
  { stage: 'results.json, grades.csv, report.html', s: main.outputs.toFixed(1) },
  { stage: 'total', s: main.total.toFixed(1) },
  { stage: 'CPU time, all processes', s: main.cpu.toFixed(1) },
  { stage: 'on 2 idle cores (CPU time / 2)', s: (main.cpu / 2).toFixed(1) },
], ['stage', 's'])}
Load average while it ran: ${readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(', ')} (2 cores).\nInside the GLSL workers: ${(main.stats.workerMs / main.stats.glslJobs).toFixed(0)} ms a job (the first scene, with the compile, ${(main.stats.firstSceneMs / main.stats.glslJobs).toFixed(0)} ms; each further scene ${(main.stats.otherScenesMs / main.stats.glslJobs).toFixed(0)} ms); a JS child ${(main.stats.sandboxMs / Math.max(1, main.stats.jsChildren)).toFixed(0)} ms.
${main.full} of ${N} submissions at full marks. Goal: at most 20 s: ${main.total <= 20 ? 'met' : 'not met'} in wall time as measured here, ${main.cpu / 2 <= 20 ? 'met' : 'not met'} on two idle cores.\n`);

// The driver, side by side on the same first submissions (fresh salt: no cache between them).
const few = writeClass(mkdtempSync(path.join(tmpdir(), 'shading-lab-grade-bench-drivers-')), exercises, COMPARE, salt + 7919);
const soft = await run(exercises, few, 'softpipe', null);
const few2 = writeClass(mkdtempSync(path.join(tmpdir(), 'shading-lab-grade-bench-drivers-')), exercises, COMPARE, salt + 104729);
const llvm = await run(exercises, few2, 'llvmpipe', null);
process.stdout.write(`\nMesa driver, ${COMPARE} submissions each (references + grading, no outputs):\n${table([
  { driver: 'softpipe', 'references s': soft.references.toFixed(1), 'grading s': soft.grading.toFixed(1), 'per submission ms': ((soft.grading * 1000) / COMPARE).toFixed(0) },
  { driver: 'llvmpipe', 'references s': llvm.references.toFixed(1), 'grading s': llvm.grading.toFixed(1), 'per submission ms': ((llvm.grading * 1000) / COMPARE).toFixed(0) },
], ['driver', 'references s', 'grading s', 'per submission ms'])}\nsoftpipe / llvmpipe grading time: ${(soft.grading / llvm.grading).toFixed(2)}\n`);

const file = writeResult('grade', { submissions: N, exercises: exercises.length, cpus: cpus().length, batch: main, drivers: { submissions: COMPARE, softpipe: soft, llvmpipe: llvm } });
process.stdout.write(`\nwrote ${file}\n`);
rmSync(dir, { recursive: true, force: true });
