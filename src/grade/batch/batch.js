// The batch grader (Node only): submissions from disk, each exercise's references drawn once,
// GLSL drawn by a pool of headless-gl workers with a time limit per job, JavaScript run in the
// permission-model sandbox, one child per submission; every verdict from the pure core
// (src/grade/core/grade.js; this file only transports). Nothing a submission does stops the batch:
// a broken, hostile or hanging file gets a score of 0 and a reason, and the next one is graded.
//
//   const grader = await createGrader({ exercises });            // references drawn here
//   const graded = await grader.grade([{ name, path }, ...]);    // [{ name, exercises: [...] }]
//   grader.close();
import { createHash } from 'node:crypto';
import { readFile, readdir, mkdir, writeFile, rename } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { serialize, deserialize } from 'node:v8';
import { encodeArgs } from '../core/js-cases.js';
import { decodeNumbers } from '../core/outcome.js';
import { drawFailure } from '../core/glsl-text.js';
import { gradedFiles } from '../core/exercise.js';
import { glslReferences, glslTests, jsReferences, jsTests, jsCalls, perCase, runCalls, stoppedAt, failAll, totalOf, scenesOf, scoreTable } from '../core/grade.js';
import { createPool } from './process-pool.js';
import { runSandboxed } from './js-sandbox.js';
import { readSubmission } from './read-submission.js';

const hash = (x) => createHash('sha256').update(JSON.stringify(x)).digest('hex');

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', '..');
/** Where the references are kept between runs (a Gradescope image can carry them warm). */
const CACHE_DIR = path.join(ROOT, 'node_modules', '.cache', 'shading-lab-grade');
const CACHE_FORMAT = 2;

// Everything the lab draws with: its shaders and its code (the app's aside). A reference kept on
// disk is used only while all of it, the exercise, the driver and the GL are what they were.
let labHash = null;
async function labSourceHash() {
  if (labHash) return labHash;
  const h = createHash('sha256');
  const walk = async (dir) => {
    for (const e of (await readdir(dir, { withFileTypes: true })).sort((a, b) => (a.name < b.name ? -1 : 1))) {
      const p = path.join(dir, e.name);
      if (e.isDirectory()) { if (e.name !== 'app') await walk(p); } else if (/\.(js|glsl|vert|frag)$/.test(e.name)) h.update(`${path.relative(ROOT, p)}\0`).update(await readFile(p));
    }
  };
  await walk(path.join(ROOT, 'shaders'));
  await walk(path.join(ROOT, 'src'));
  labHash = h.digest('hex');
  return labHash;
}

// At most `n` calls of `run` at once: a sandbox's time limit is wall-clock, and a batch that
// started every submission's child together would starve them all past it.
function limited(n, run) {
  let free = n;
  const waiting = [];
  return async (...args) => {
    if (free > 0) free--; else await new Promise((r) => waiting.push(r));
    try { return await run(...args); } finally { const next = waiting.shift(); if (next) next(); else free++; }
  };
}

// The core's JS runner, given a time limit: the calls' arguments encoded for the child (once per
// case's arguments), the outcomes decoded back.
function jsRunner(stats, memoryMb, workers) {
  const sandboxed = limited(workers, runSandboxed);
  const encoded = new WeakMap();
  const encode = (args) => { let e = encoded.get(args); if (!e) { e = encodeArgs(args); encoded.set(args, e); } return e; };
  return (limitMs) => async (modules, calls) => {
    stats.jsChildren++;
    const run = await sandboxed(modules, calls.map((c) => ({ ...c, args: encode(c.args) })), { timeoutMs: limitMs, memoryMb });
    stats.sandboxMs += run.ms;
    return { ...run, outcomes: run.outcomes.map((o) => (o ? decodeOutcome(o) : o)) };
  };
}

// A GLSL exercise's references: the lab's own program on each scene (with coverage), the
// starter's and each mistake's pictures, kept in `cacheDir` between runs (none: drawn each run).
// { refs, kept } (kept: read from the cache).
async function glslReferencesKept(ex, pool, { driver, cacheDir }) {
  const key = async () => hash([CACHE_FORMAT, driver, await pool.glInfo, await labSourceHash(), ex.scenes, ex.tolerance, ex.starter, ex.mistakes.map((m) => [m.id, m.pitfall, m.files])]);
  const file = cacheDir ? path.join(cacheDir, `${ex.id}-${(await key()).slice(0, 24)}.v8`) : null;
  if (file) {
    const kept = await readFile(file).then((b) => deserialize(b), () => null);
    if (kept) {
      const byId = new Map(kept.mistakes.map((m) => [m.id, m.images]));
      return { refs: { ...kept, mistakes: ex.mistakes.map((m) => ({ ...m, images: byId.get(m.id) })) }, kept: true };
    }
  }
  const r = await glslReferences(ex, (files, scenes) => pool.render(files, scenes));
  if (file) {
    // Written whole, then renamed: a run stopped halfway leaves no half a file to read.
    const tmp = `${file}.${process.pid}.tmp`;
    await mkdir(cacheDir, { recursive: true });
    await writeFile(tmp, serialize({ ...r, mistakes: r.mistakes.map((m) => ({ id: m.id, images: m.images })) }));
    await rename(tmp, file);
  }
  return { refs: r, kept: false };
}

// The student's GLSL, checked, tagged and drawn (the one step that is the batch's own), each
// distinct text once: { images } or { reason, message }.
function studentDrawer(pool, stats) {
  const drawn = new Map();
  return async (ex, student) => {
    const key = hash([ex.id, student]);
    let result = drawn.get(key);
    if (result) stats.glslCached++;
    else {
      // The earlier exercises' regions put back from the lab; the worker makes the text plain,
      // checks it and tags its lines with the student's own line numbers (`lines`).
      const { files, lines } = gradedFiles(ex, student);
      stats.glslJobs++;
      result = await pool.render(files, scenesOf(ex), lines);
      if (result.images) {
        stats.workerMs += result.ms;
        stats.firstSceneMs += result.images[0].ms;
        for (const img of result.images.slice(1)) stats.otherScenesMs += img.ms;
      } else if (result.error.kind === 'timeout') stats.timeouts++;
      drawn.set(key, result);
    }
    return result.error ? drawFailure(result.error, ex.files) : { images: result.images };
  };
}

// One child runs every JS exercise `exs` of a submission (core.runCalls reruns the rest after a
// call that stops it): Map id → tests.
async function gradeJsExercises(exs, files, refs, run) {
  const out = new Map();
  const modules = {};
  const calls = [];
  for (const ex of exs) {
    const f = ex.files[0];
    const got = files[f];
    if (got.problem) { out.set(ex.id, failAll(ex, got.problem === 'missing' ? 'missing' : 'file', got.problem === 'missing' ? `no ${f} in the submission: this exercise grades ${f}` : got.problem)); continue; }
    // Each exercise its own module: the regions of earlier exercises put back from the lab.
    modules[`${ex.id}/${f}`] = gradedFiles(ex, { [f]: got.text }).files[f];
    calls.push(...jsCalls(ex, refs.get(ex.id).cases, `${ex.id}/${f}`));
  }
  const outcomes = calls.length ? await runCalls(run, modules, calls, stoppedAt) : new Map();
  for (const ex of exs) {
    if (out.has(ex.id)) continue;
    const r = refs.get(ex.id);
    const each = perCase(ex, r.cases, calls, outcomes);
    out.set(ex.id, jsTests(ex, r, (ci) => each[ci], { [ex.files[0]]: files[ex.files[0]].text }));
  }
  return out;
}

/**
 * Set up grading for `exercises` (loaded by exercise-files.js): starts the GLSL workers and
 * draws every GLSL exercise's references, starter and mistakes once (src/grade/core/grade.js). options:
 * workers (default: the CPU count, at most 4), timeoutMs (per GLSL job and per JS submission,
 * default 10 s), driver ('softpipe' | 'llvmpipe'), memoryMb (the JS sandbox's heap).
 */
export async function createGrader({ exercises, workers = Math.min(4, Math.max(1, os.cpus().length)), timeoutMs = 10_000, driver = 'softpipe', memoryMb = 256, cacheDir = CACHE_DIR } = {}) {
  const glsl = exercises.filter((e) => e.kind === 'glsl');
  const js = exercises.filter((e) => e.kind === 'js');
  const pool = glsl.length ? createPool({ size: workers, timeoutMs, driver }) : null;
  const stats = { glslJobs: 0, glslCached: 0, jsChildren: 0, referenceMs: 0, referencesFromCache: 0, timeouts: 0, workerMs: 0, firstSceneMs: 0, otherScenesMs: 0, sandboxMs: 0 };
  const runJs = jsRunner(stats, memoryMb, workers);

  const t0 = performance.now();
  const refs = new Map();
  try {
    await Promise.all(glsl.map(async (ex) => {
      const { refs: r, kept } = await glslReferencesKept(ex, pool, { driver, cacheDir });
      if (kept) stats.referencesFromCache++;
      refs.set(ex.id, r);
    }));
    // JS references: the lab's functions in this process; the starter and the mistakes sandboxed.
    await Promise.all(js.map(async (ex) => refs.set(ex.id, await jsReferences(ex, runJs(Math.max(timeoutMs, 30_000))))));
  } catch (err) {
    pool?.close();
    throw err;
  }
  stats.referenceMs = performance.now() - t0;

  const drawStudent = pool ? studentDrawer(pool, stats) : null;
  async function gradeGlsl(ex, files) {
    for (const f of ex.files) {
      const got = files[f];
      if (got.problem === 'missing') return failAll(ex, 'missing', `no ${f} in the submission: this exercise grades ${ex.files.join(' and ')}`);
      if (got.problem) return failAll(ex, 'file', got.problem);
    }
    const student = Object.fromEntries(ex.files.map((f) => [f, files[f].text]));
    return glslTests(ex, refs.get(ex.id), await drawStudent(ex, student), student);
  }
  const gradeJs = (exs, files) => gradeJsExercises(exs, files, refs, runJs(timeoutMs));

  const exerciseOf = (ex, tests) => ({ id: ex.id, title: ex.title, kind: ex.kind, ...totalOf(tests), tests });

  return {
    exercises,
    stats,
    pool,
    references: refs,
    /**
     * Grade submissions [{ name, path, only? }] (only: the ids of the exercises to grade it on,
     * default all): [{ name, path, exercises: [{ id, title, score, max, exact, exactMax, tests }] }].
     */
    async grade(submissions, { onProgress } = {}) {
      let done = 0;
      return Promise.all(submissions.map(async (sub) => {
        const mine = sub.only ? exercises.filter((e) => sub.only.includes(e.id)) : exercises;
        const needed = [...new Set(mine.flatMap((e) => e.files))];
        let files, problem = null;
        try { files = await readSubmission(sub.path, needed); } catch (err) { problem = err.message; }
        const results = new Map();
        if (problem) for (const ex of mine) results.set(ex.id, failAll(ex, 'submission', problem));
        else {
          const myJs = mine.filter((e) => e.kind === 'js');
          const jsPart = myJs.length ? gradeJs(myJs, files) : Promise.resolve(new Map());
          const glslPart = Promise.all(mine.filter((e) => e.kind === 'glsl').map(async (ex) => results.set(ex.id, await gradeGlsl(ex, files))));
          const [jsResults] = await Promise.all([jsPart, glslPart]);
          for (const [id, r] of jsResults) results.set(id, r);
        }
        onProgress?.(++done, submissions.length);
        return { name: sub.name, path: sub.path, exercises: mine.map((ex) => exerciseOf(ex, results.get(ex.id))) };
      }));
    },
    /**
     * Per exercise, the scores of the untouched starter, of each known mistake and of the
     * solution (graded as a student's): [{ id, starter, mistakes: [{ id, name, score }], solution, max }].
     */
    async table() {
      return Promise.all(exercises.map(async (ex) => {
        const files = Object.fromEntries(ex.files.map((f) => [f, { text: ex.solution[f] }]));
        const solution = ex.kind === 'glsl' ? await gradeGlsl(ex, files) : (await gradeJs([ex], files)).get(ex.id);
        return { id: ex.id, ...scoreTable(ex, refs.get(ex.id), solution) };
      }));
    },
    close() { pool?.close(); },
  };
}

function decodeOutcome(o) {
  return o.values ? { values: decodeNumbers(o.values) } : o;
}
