#!/usr/bin/env node
// npm run grade -- --list
// npm run grade -- --write-starters DIR [--exercise <id>|all]   what each student receives: DIR/<id>/<file>
// npm run grade -- --table [--exercises DIR]   the starter's, each mistake's and the solution's scores
// npm run grade -- --exercise <id>|all SUBMISSION... [--out DIR] [--exercises DIR] [--timeout S] [--workers N]
// Grades each submission (a folder holding the exercise's files, or a .json { "files": {...} })
// and writes results.json (Gradescope's format), grades.csv and report.html into --out
// (default grades/). Exit status 0 whenever grading ran, whatever the scores; 2 for a bad
// command line, 1 when grading could not run at all (no exercises, no headless-gl).
import { register } from 'node:module';
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { parseArgs } from 'node:util';

const USAGE = `usage: npm run grade -- --list [--exercises DIR]
       npm run grade -- --write-starters DIR [--exercise <id>|all] [--exercises DIR]
       npm run grade -- --table [--exercises DIR] [--exercise <id>|all]
       npm run grade -- --exercise <id>|all SUBMISSION... [--out DIR] [--exercises DIR] [--timeout SECONDS] [--workers N] [--no-report] [--no-cache]
  SUBMISSION: a folder with the files the exercise names (e.g. phong-reflection.glsl, normals.js),
              or a .json file { "files": { "<name>": "<text>" } }`;

function fail(message, code = 2) {
  process.stderr.write(`grade: ${message}\n`);
  process.exit(code);
}

let args;
try {
  args = parseArgs({
    allowPositionals: true,
    options: {
      list: { type: 'boolean' }, table: { type: 'boolean' }, 'write-starters': { type: 'string' }, exercise: { type: 'string' }, exercises: { type: 'string' },
      out: { type: 'string', default: 'grades' }, timeout: { type: 'string', default: '10' },
      workers: { type: 'string' }, driver: { type: 'string', default: 'softpipe' },
      'no-report': { type: 'boolean' }, 'no-cache': { type: 'boolean' }, quiet: { type: 'boolean' }, help: { type: 'boolean', short: 'h' },
    },
  });
} catch (err) {
  fail(`${err.message}\n${USAGE}`);
}
const o = args.values;
if (o.help) { process.stdout.write(`${USAGE}\n`); process.exit(0); }
if (!o.list && !o.table && !o.exercise && !o['write-starters']) fail(`--list, --table, --write-starters or --exercise is required\n${USAGE}`);
if (o.exercise && !o.table && !o['write-starters'] && !args.positionals.length) fail(`--exercise needs at least one SUBMISSION folder\n${USAGE}`);
const timeout = Number(o.timeout);
if (!(timeout > 0 && timeout <= 600)) fail(`--timeout must be a number of seconds from 0 to 600, got "${o.timeout}"`);
const workers = o.workers === undefined ? undefined : Number(o.workers);
if (workers !== undefined && !(Number.isInteger(workers) && workers >= 1 && workers <= 32)) fail(`--workers must be an integer from 1 to 32, got "${o.workers}"`);
if (!['softpipe', 'llvmpipe'].includes(o.driver)) fail(`--driver must be softpipe or llvmpipe, got "${o.driver}"`);

register('./raw-hooks.mjs', import.meta.url);
const { loadExercises, EXERCISES_DIR } = await import('../src/grade/batch/exercise-files.js');

let exercises;
try {
  exercises = await loadExercises(o.exercises ? path.resolve(o.exercises) : EXERCISES_DIR);
} catch (err) {
  fail(err.message, 1);
}

if (o.list) {
  const w = Math.max(...exercises.map((e) => e.id.length));
  for (const e of exercises) process.stdout.write(`${e.id.padEnd(w)}  ${e.kind.padEnd(4)}  ${e.files.join(', ')}  — ${e.title}\n`);
  process.exit(0);
}

const chosen = o.exercise === 'all' || ((o.table || o['write-starters']) && !o.exercise) ? exercises : exercises.filter((e) => e.id === o.exercise);
if (!chosen.length) fail(`no exercise "${o.exercise}"; there are: ${exercises.map((e) => e.id).join(', ')} (or all)`);

if (o['write-starters']) {
  const { writeStarters } = await import('../src/grade/batch/exercise-files.js');
  const dir = path.resolve(o['write-starters']);
  const written = await writeStarters(dir, chosen).catch((err) => fail(`cannot write the starters: ${err.message}`, 1));
  process.stdout.write(`grade: wrote ${written.length} starter file${written.length === 1 ? '' : 's'} of ${chosen.length} exercise${chosen.length === 1 ? '' : 's'} into ${path.relative(process.cwd(), dir).startsWith('..') ? dir : path.relative(process.cwd(), dir) || '.'}/<id>/\n`);
  process.exit(0);
}

// headless-gl needs a display: without one, run again under xvfb-run -a (GLSL exercises only).
if (chosen.some((e) => e.kind === 'glsl') && !process.env.DISPLAY && !process.env.SHADING_LAB_UNDER_XVFB) {
  const r = spawnSync('xvfb-run', ['-a', '-s', '-screen 0 640x480x24', process.execPath, ...process.execArgv, ...process.argv.slice(1)], {
    stdio: 'inherit', env: { ...process.env, SHADING_LAB_UNDER_XVFB: '1' },
  });
  if (r.error) fail(`no display, and xvfb-run could not be started (${r.error.code}): apt-get install -y xvfb`, 1);
  process.exit(r.status ?? 1);
}

const { createGrader } = await import('../src/grade/batch/batch.js');
const { submissionsFrom } = await import('../src/grade/batch/read-submission.js');
const { writeOutputs } = await import('../src/grade/batch/report.js');
const { totalOf, scoreTableMarkdown } = await import('../src/grade/core/grade.js');
const t0 = performance.now();
let grader;
try {
  grader = await createGrader({ exercises: chosen, timeoutMs: timeout * 1000, workers, driver: o.driver, ...(o['no-cache'] ? { cacheDir: null } : {}) });
} catch (err) {
  fail(err.message, 1);
}
if (o.table) {
  // A markdown table: the untouched starter, each listed mistake and the solution, per exercise.
  try {
    process.stdout.write(scoreTableMarkdown(await grader.table()));
  } finally {
    grader.close();
  }
  process.exit(0);
}
try {
  const submissions = submissionsFrom(args.positionals);
  const graded = await grader.grade(submissions, {
    onProgress: o.quiet ? undefined : (n, total) => { if (n === total || n % 25 === 0) process.stderr.write(`grade: ${n}/${total} submissions\n`); },
  });
  const out = path.resolve(o.out);
  await writeOutputs(out, graded, chosen, { executionTime: (performance.now() - t0) / 1000, report: !o['no-report'], references: grader.references });
  for (const s of graded) {
    const { score, max } = totalOf(s.exercises);
    if (!o.quiet || graded.length <= 10) process.stdout.write(`${s.name}: ${score}/${max}\n`);
  }
  process.stdout.write(`grade: ${graded.length} submission${graded.length === 1 ? '' : 's'} in ${((performance.now() - t0) / 1000).toFixed(1)} s; wrote ${path.relative(process.cwd(), out) || '.'}/results.json, grades.csv${o['no-report'] ? '' : ', report.html'}\n`);
} finally {
  grader.close();
}
process.exit(0);
