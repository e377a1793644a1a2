// The batch grader (Node only): submissions from disk, each exercise's references drawn once,
// GLSL drawn by a pool of headless-gl workers with a time limit per job, JavaScript run in the
// permission-model sandbox, one child per submission; every verdict from the pure core
// (src/grade). Nothing a submission does stops the batch: a broken, hostile or hanging file
// gets a score of 0 and a reason, and the next one is graded.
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
import { gradeImages, invisibleMistakes } from '../grade/images.js';
import { nameMistakes } from '../grade/diagnosis.js';
import { encodeArgs } from '../grade/cases.js';
import { decodeNumbers } from '../grade/outcome.js';
import { labCase, concatOutcomes, invisibleCases, stoppedOutcome, notRun, stoppedIn, caseVerdicts } from '../grade/js.js';
import { explainLog, formatMessages, drawFailure } from '../grade/glsl.js';
import { pointsEach } from '../grade/exercise.js';
import { createPool } from './grade-pool.js';
import { runSandboxed } from './grade-sandbox.js';
import { readSubmission } from './grade-submission.js';

const hash = (x) => createHash('sha256').update(JSON.stringify(x)).digest('hex');

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
/** Where the references are kept between runs (a Gradescope image can carry them warm). */
export const CACHE_DIR = path.join(ROOT, 'node_modules', '.cache', 'shading-lab-grade');
const CACHE_FORMAT = 1;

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

// One scene's (or case's) test result: what results.json, grades.csv and the report show.
function entry(exercise, name, max, verdict, extra = {}) {
  const score = Math.round(verdict.score * max * 100) / 100;
  return { exercise: exercise.id, name, score, max, pass: verdict.pass, verdict, ...extra };
}

function failAll(exercise, names, reason, message) {
  const max = pointsEach(exercise);
  return names.map((n) => entry(exercise, n, max, { pass: false, score: 0, reason, diagnosis: null, message }));
}

/**
 * Set up grading for `exercises` (loaded by grade-exercises.js): starts the GLSL workers and
 * draws every GLSL exercise's references and mistakes once. options: workers (default: the
 * CPU count, at most 4), timeoutMs (per GLSL job and per JS submission, default 10 s), driver
 * ('softpipe' | 'llvmpipe'), memoryMb (the JS sandbox's heap).
 */
export async function createGrader({ exercises, workers = Math.min(4, Math.max(1, os.cpus().length)), timeoutMs = 10_000, driver = 'softpipe', memoryMb = 256, cacheDir = CACHE_DIR } = {}) {
  const glsl = exercises.filter((e) => e.kind === 'glsl');
  const js = exercises.filter((e) => e.kind === 'js');
  const pool = glsl.length ? createPool({ size: workers, timeoutMs, driver }) : null;
  const scenesOf = (ex, extra = {}) => ex.scenes.map((s) => ({ scene: s.scene, width: s.width, height: s.height, ...extra }));
  const stats = { glslJobs: 0, glslCached: 0, jsChildren: 0, referenceMs: 0, referencesFromCache: 0, timeouts: 0, workerMs: 0, firstSceneMs: 0, otherScenesMs: 0, sandboxMs: 0 };

  // References: the lab's own program on each scene (with coverage), and each mistake's picture.
  const t0 = performance.now();
  const refs = new Map();
  const keyOf = async (ex) => hash([CACHE_FORMAT, driver, await pool.glInfo, await labSourceHash(), ex.scenes, ex.tolerance, ex.mistakes.map((m) => [m.id, m.pitfall, m.files])]);
  try {
    await Promise.all(glsl.map(async (ex) => {
      const file = cacheDir ? path.join(cacheDir, `${ex.id}-${(await keyOf(ex)).slice(0, 24)}.v8`) : null;
      if (file) {
        const kept = await readFile(file).then((b) => deserialize(b), () => null);
        if (kept) {
          const byId = new Map(kept.mistakes.map((m) => [m.id, m.images]));
          refs.set(ex.id, { images: kept.images, mistakes: ex.mistakes.map((m) => ({ ...m, images: byId.get(m.id) })), invisible: kept.invisible });
          stats.referencesFromCache++;
          return;
        }
      }
      const lab = await pool.render({}, scenesOf(ex, { coverage: true }));
      if (lab.error) throw new Error(`exercise ${ex.id}: the lab's own shaders did not draw its scenes: ${lab.error.message ?? lab.error.log}`);
      lab.images.forEach((img, k) => {
        if (img.nonFinite) throw new Error(`exercise ${ex.id}, scene "${ex.scenes[k].name}": the reference has NaN pixels`);
        if (!img.coverage.some((c) => c)) throw new Error(`exercise ${ex.id}, scene "${ex.scenes[k].name}": the surface covers no pixel`);
      });
      const mistakes = await Promise.all(ex.mistakes.map(async (m) => {
        const r = await pool.render(m.variant ? m.files : {}, scenesOf(ex, m.pitfall ? { pitfalls: { [m.pitfall]: true } } : {}));
        if (r.error) throw new Error(`exercise ${ex.id}: mistake ${m.id} did not draw: ${r.error.message ?? formatMessages(explainLog(r.error.log, r.error.source, r.error.names))}`);
        return { ...m, images: r.images };
      }));
      // Per scene, the mistakes that do not show there (their picture passes as the reference).
      const invisible = lab.images.map((img, k) => invisibleMistakes(img, mistakes.map((m) => ({ id: m.id, image: m.images[k] })), { tolerance: ex.tolerance }));
      refs.set(ex.id, { images: lab.images, mistakes, invisible });
      if (file) {
        // Written whole, then renamed: a run stopped halfway leaves no half a file to read.
        const tmp = `${file}.${process.pid}.tmp`;
        await mkdir(cacheDir, { recursive: true });
        await writeFile(tmp, serialize({ images: lab.images, mistakes: mistakes.map((m) => ({ id: m.id, images: m.images })), invisible }));
        await rename(tmp, file);
      }
    }));
  } catch (err) {
    pool?.close();
    throw err;
  }
  stats.referenceMs = performance.now() - t0;

  // JS references: the lab's functions in this process, and the mistakes in one sandbox run.
  const jsRefs = new Map();
  for (const ex of js) {
    let cases;
    try {
      cases = ex.cases.map((c) => labCase(ex, c)).map((c) => ({ ...c, calls: c.calls.map(encodeArgs) }));
    } catch (err) {
      throw new Error(`exercise ${ex.id}${/^case /.test(err.message) ? ', ' : ': '}${err.message}`);
    }
    jsRefs.set(ex.id, { cases, mistakes: [] });
  }
  if (js.some((ex) => ex.mistakes.length)) {
    const modules = {}, calls = [], where = [];
    for (const ex of js) {
      for (const m of ex.mistakes) {
        for (const [f, t] of Object.entries(m.files)) modules[`${ex.id}/${m.id}/${f}`] = t;
        jsRefs.get(ex.id).cases.forEach((c, ci) => c.calls.forEach((args, k) => { calls.push({ file: `${ex.id}/${m.id}/${ex.files[0]}`, name: ex.fn.name, args }); where.push([ex, m, ci, k]); }));
      }
    }
    const run = await runSandboxed(modules, calls, { timeoutMs: Math.max(timeoutMs, 30_000), memoryMb });
    if (run.failure) throw new Error(`the JS exercises' mistakes did not run: ${run.failure.message}`);
    const got = new Map();
    run.outcomes.forEach((o, i) => {
      const [ex, m, ci, k] = where[i];
      const key = `${ex.id}|${m.id}|${ci}`;
      if (!got.has(key)) got.set(key, []);
      got.get(key)[k] = o;
    });
    for (const ex of js) {
      const r = jsRefs.get(ex.id);
      r.mistakes = ex.mistakes.map((m) => ({ ...m, outcomes: ex.cases.map((_, ci) => concatOutcomes(got.get(`${ex.id}|${m.id}|${ci}`).map(decodeOutcome))) }));
      r.invisible = invisibleCases(ex, r.cases, r.mistakes);
    }
  }

  const glslCache = new Map();
  // At most `workers` sandboxes at once: their time limit is wall-clock, and a batch that
  // started every submission's child together would starve them all past it.
  const slots = { free: workers, waiting: [] };
  const sandboxed = async (...args) => {
    if (slots.free > 0) slots.free--; else await new Promise((r) => slots.waiting.push(r));
    try { return await runSandboxed(...args); } finally { const next = slots.waiting.shift(); if (next) next(); else slots.free++; }
  };

  async function gradeGlsl(ex, files) {
    const names = ex.scenes.map((s) => s.name);
    for (const f of ex.files) {
      const got = files[f];
      if (got.problem === 'missing') return failAll(ex, names, 'missing', `no ${f} in the submission: this exercise grades ${ex.files.join(' and ')}`);
      if (got.problem) return failAll(ex, names, 'file', got.problem);
    }
    const student = Object.fromEntries(ex.files.map((f) => [f, files[f].text]));
    const key = hash([ex.id, student]);
    let result = glslCache.get(key);
    if (result) stats.glslCached++;
    else {
      stats.glslJobs++;
      // The student's files as they are: the worker makes them plain, checks and tags them.
      result = await pool.render(student, scenesOf(ex));
      if (result.images) {
        stats.workerMs += result.ms;
        stats.firstSceneMs += result.images[0].ms;
        for (const img of result.images.slice(1)) stats.otherScenesMs += img.ms;
      }
      glslCache.set(key, result);
    }
    if (result.error) {
      if (result.error.kind === 'timeout') stats.timeouts++;
      const { reason, message } = drawFailure(result.error, ex.files);
      return failAll(ex, names, reason, message);
    }
    const ref = refs.get(ex.id);
    const max = pointsEach(ex);
    const verdicts = nameMistakes(ex.scenes.map((s, k) => {
      const mistakes = ref.mistakes.map((m) => ({ ...m, image: m.images[k] }));
      return gradeImages(result.images[k], ref.images[k], mistakes, { tolerance: ex.tolerance, partialCredit: ex.partialCredit });
    }), ref.invisible);
    return ex.scenes.map((s, k) => entry(ex, s.name, max, verdicts[k], { image: result.images[k], reference: ref.images[k] }));
  }

  async function gradeJs(exs, files) {
    const out = new Map();
    const modules = {};
    const calls = [];
    for (const ex of exs) {
      const names = ex.cases.map((c) => c.name);
      const f = ex.files[0];
      const got = files[f];
      if (got.problem) { out.set(ex.id, failAll(ex, names, got.problem === 'missing' ? 'missing' : 'file', got.problem === 'missing' ? `no ${f} in the submission: this exercise grades ${f}` : got.problem)); continue; }
      modules[f] = got.text;
      jsRefs.get(ex.id).cases.forEach((c, ci) => c.calls.forEach((args, k) => calls.push({ file: f, name: ex.fn.name, args, ex, ci, k })));
    }
    // One child runs everything; a call that hangs or crashes it is charged to its function,
    // whose later calls are not run, and the rest goes to a fresh child.
    const outcomes = new Map();
    let pending = calls;
    while (pending.length) {
      stats.jsChildren++;
      const run = await sandboxed(modules, pending.map(({ file, name, args }) => ({ file, name, args })), { timeoutMs, memoryMb });
      stats.sandboxMs += run.ms;
      run.outcomes.forEach((o, i) => { if (o) outcomes.set(pending[i], decodeOutcome(o)); });
      if (!run.failure) break;
      const at = run.failure.call;
      const culprit = at !== null && at !== undefined ? pending[at] : null;
      const failed = stoppedOutcome(run.failure, culprit ? stoppedIn(culprit.ex, culprit.ex.cases[culprit.ci].name) : `loading ${run.failure.loading ?? 'the module'}`);
      const next = [];
      for (const c of pending) {
        if (outcomes.has(c)) continue;
        if (c === culprit || (culprit && c.name === culprit.name && c.file === culprit.file) || (!culprit && c.file === (run.failure.loading ?? c.file))) outcomes.set(c, c === culprit || !culprit ? { ...failed } : notRun(failed));
        else next.push(c);
      }
      if (next.length === pending.length) { for (const c of next) outcomes.set(c, failed); break; }
      pending = next;
    }
    for (const ex of exs) {
      if (out.has(ex.id)) continue;
      const ref = jsRefs.get(ex.id);
      const max = pointsEach(ex);
      const studentOf = (ci) => concatOutcomes(calls.filter((x) => x.ex === ex && x.ci === ci).sort((a, b) => a.k - b.k).map((x) => outcomes.get(x) ?? { error: 'not run', harness: true }));
      const verdicts = caseVerdicts(ex, ref, studentOf);
      out.set(ex.id, ref.cases.map((c, ci) => entry(ex, c.spec.name, max, verdicts[ci])));
    }
    return out;
  }

  return {
    exercises,
    stats,
    pool,
    references: refs,
    /**
     * Grade submissions [{ name, path, only? }] (only: the ids of the exercises to grade it on,
     * default all): [{ name, path, exercises: [{ id, title, score, max, tests }] }].
     */
    async grade(submissions, { onProgress } = {}) {
      let done = 0;
      return Promise.all(submissions.map(async (sub) => {
        const mine = sub.only ? exercises.filter((e) => sub.only.includes(e.id)) : exercises;
        const needed = [...new Set(mine.flatMap((e) => e.files))];
        let files, problem = null;
        try { files = await readSubmission(sub.path, needed); } catch (err) { problem = err.message; }
        const results = new Map();
        if (problem) for (const ex of mine) results.set(ex.id, failAll(ex, ex.kind === 'glsl' ? ex.scenes.map((s) => s.name) : ex.cases.map((c) => c.name), 'submission', problem));
        else {
          const myJs = mine.filter((e) => e.kind === 'js');
          const jsPart = myJs.length ? gradeJs(myJs, files) : Promise.resolve(new Map());
          const glslPart = Promise.all(mine.filter((e) => e.kind === 'glsl').map(async (ex) => results.set(ex.id, await gradeGlsl(ex, files))));
          const [jsResults] = await Promise.all([jsPart, glslPart]);
          for (const [id, r] of jsResults) results.set(id, r);
        }
        onProgress?.(++done, submissions.length);
        return {
          name: sub.name,
          path: sub.path,
          exercises: mine.map((ex) => {
            const tests = results.get(ex.id);
            return { id: ex.id, title: ex.title, kind: ex.kind, score: Math.round(tests.reduce((a, t) => a + t.score, 0) * 100) / 100, max: Math.round(tests.reduce((a, t) => a + t.max, 0) * 100) / 100, tests };
          }),
        };
      }));
    },
    close() { pool?.close(); },
  };
}

function decodeOutcome(o) {
  if (!o) return { error: 'no result' };
  return o.values ? { values: decodeNumbers(o.values) } : o;
}
