// Exercises from disk: exercises/<id>/ holds exercise.json, stub/<file> (the starter's body of
// the exercise's region in <file>) and mistakes/ (or any folder of the same form: --exercises
// DIR). The starter and the solution are made from the lab's own files, shaders/ and src/, by
// their regions (src/grade/core/exercise.js exerciseTexts): nothing of the lab is copied here.
// Returns the pure core's exercise objects with the texts attached:
//   starter:  { file: text }   what the student starts from (every region of the file stubbed)
//   solution: { file: text }   the lab's file: a full-score submission
//   mistakes[k].files: { file: text }   the lab's file with the mistake's region body spliced in
import { mkdir, readFile, readdir, stat, writeFile } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { readExercise, exerciseTexts, labPath, ExerciseError } from '../core/exercise.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', '..');
export const EXERCISES_DIR = path.join(ROOT, 'exercises');

async function text(file, source, what) {
  try {
    return (await readFile(file, 'utf8')).replace(/\r\n/g, '\n');
  } catch (err) {
    throw new ExerciseError(source, null, `cannot read ${what} ${file}: ${err.code === 'ENOENT' ? 'no such file' : err.message}`);
  }
}

// One folder's exercise.json, stubs and mistake variants, not yet made into texts.
async function readParts(folder) {
  const id = path.basename(folder);
  const source = path.join(folder, 'exercise.json');
  let raw;
  try {
    raw = JSON.parse(await text(source, source, 'the exercise'));
  } catch (err) {
    if (err instanceof ExerciseError) throw err;
    throw new ExerciseError(source, null, `not valid JSON: ${err.message}`);
  }
  const exercise = readExercise(raw, { id, source });
  exercise.dir = folder;
  const stubs = {};
  const names = await readdir(path.join(folder, 'stub')).catch(() => []);
  for (const f of names.sort()) stubs[f] = await text(path.join(folder, 'stub', f), source, 'the stub');
  const variants = {};
  for (const m of exercise.mistakes) {
    if (!m.variant) continue;
    variants[m.id] = {};
    for (const [f, body] of Object.entries(m.variant)) variants[m.id][f] = await text(path.join(folder, body), source, `the mistake ${m.id}`);
  }
  return { exercise, source, stubs, variants };
}

async function folders(dir) {
  let names;
  try {
    names = await readdir(dir);
  } catch (err) {
    throw new Error(`cannot read the exercises folder ${dir}: ${err.code === 'ENOENT' ? 'no such folder' : err.message}`);
  }
  const out = [];
  for (const name of names.sort()) {
    const folder = path.join(dir, name);
    const s = await stat(path.join(folder, 'exercise.json')).catch(() => null);
    if (s?.isFile()) out.push(folder);
  }
  return out;
}

/**
 * Every exercise under `dir` (folders holding an exercise.json), in lecture order. A course's
 * folder may leave out the lab's exercises: the stubs of the regions it does not write come from
 * the lab's own (exercises/), so its starters show no answer either.
 */
export async function loadExercises(dir = EXERCISES_DIR) {
  const parts = [];
  for (const folder of await folders(dir)) parts.push(await readParts(folder));
  if (!parts.length) throw new Error(`no exercises in ${dir} (each is a folder with an exercise.json)`);
  const stubs = {}, orders = {};
  if (path.resolve(dir) !== EXERCISES_DIR) {
    for (const folder of await folders(EXERCISES_DIR)) {
      const { exercise: ex, stubs: s } = await readParts(folder);
      stubs[ex.region] = { ...s, ...stubs[ex.region] };
      orders[ex.region] ??= ex.order;
    }
  }
  const lab = {};
  for (const { exercise: ex } of parts) {
    for (const f of ex.files) {
      const where = labPath(ex.kind, f);
      if (!(where in lab)) lab[where] = await readFile(path.join(ROOT, where), 'utf8').then((t) => t.replace(/\r\n/g, '\n'), () => undefined);
    }
  }
  return exerciseTexts(parts, lab, { stubs, orders });
}

/**
 * What each student receives, as `dir`/<id>/<file>: every exercise's starter files (the
 * assignment's template to hand out or upload to Gradescope). Returns the paths written.
 */
export async function writeStarters(dir, exercises) {
  const written = [];
  for (const ex of exercises) {
    await mkdir(path.join(dir, ex.id), { recursive: true });
    for (const f of ex.files) {
      const file = path.join(dir, ex.id, f);
      await writeFile(file, ex.starter[f]);
      written.push(file);
    }
  }
  return written;
}
