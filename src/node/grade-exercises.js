// Exercises from disk: exercises/<id>/exercise.json with its starter files, solution/ and
// mistakes/ (or any folder of the same form: --exercises DIR). Returns the pure core's exercise
// objects (src/grade/exercise.js) with the texts attached:
//   starter:  { file: text }   what the student starts from (the region to write stubbed)
//   solution: { file: text }   a full-score submission
//   mistakes[k].files: { file: text }   the solution with the mistake's region body spliced in
import { readFile, readdir, stat } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { readExercise, ExerciseError } from '../grade/exercise.js';
import { findRegions, replaceRegion, sameOutsideRegion } from '../grade/regions.js';

export const EXERCISES_DIR = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', 'exercises');

async function text(file, source, what) {
  try {
    return (await readFile(file, 'utf8')).replace(/\r\n/g, '\n');
  } catch (err) {
    throw new ExerciseError(source, null, `cannot read ${what} ${file}: ${err.code === 'ENOENT' ? 'no such file' : err.message}`);
  }
}

/** One exercise from its folder. */
export async function loadExercise(folder) {
  const id = path.basename(folder);
  const source = path.join(folder, 'exercise.json');
  let raw;
  try {
    raw = JSON.parse(await text(source, source, 'the exercise'));
  } catch (err) {
    if (err instanceof ExerciseError) throw err;
    throw new ExerciseError(source, null, `not valid JSON: ${err.message}`);
  }
  const ex = readExercise(raw, { id, source });
  ex.dir = folder;
  ex.starter = {};
  ex.solution = {};
  for (const f of ex.files) {
    ex.starter[f] = await text(path.join(folder, f), source, 'the starter file');
    ex.solution[f] = await text(path.join(folder, 'solution', f), source, 'the solution file');
    for (const [what, t] of [['starter', ex.starter[f]], ['solution', ex.solution[f]]]) {
      if (!findRegions(t, `${id}/${what}/${f}`).some((r) => r.id === id)) throw new ExerciseError(source, 'files', `the ${what} ${f} has no region "${id}" (a "// ---- YOUR CODE (${id})" line and its "// ---- END OF YOUR CODE (${id})")`);
    }
    if (!sameOutsideRegion(ex.starter[f], ex.solution[f], id, f)) throw new ExerciseError(source, 'files', `the starter and the solution of ${f} differ outside the region "${id}": a starter may only stub what the student writes`);
  }
  for (const m of ex.mistakes) {
    m.files = {};
    if (!m.variant) continue;
    for (const [f, body] of Object.entries(m.variant)) {
      m.files[f] = replaceRegion(ex.solution[f], id, await text(path.join(folder, body), source, `the mistake ${m.id}`), f);
    }
  }
  return ex;
}

/** Every exercise under `dir` (folders holding an exercise.json), in lecture order. */
export async function loadExercises(dir = EXERCISES_DIR) {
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
    if (s?.isFile()) out.push(await loadExercise(folder));
  }
  if (!out.length) throw new Error(`no exercises in ${dir} (each is a folder with an exercise.json)`);
  return out.sort((a, b) => a.order - b.order || (a.id < b.id ? -1 : 1));
}
