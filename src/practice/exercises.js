// The exercises, bundled into the page at build time (no network at run time): each
// exercises/<id>/exercise.json with its starter files, solution/ and mistakes/, made into the
// same objects src/node/grade-exercises.js makes from disk (src/grade/exercise.js readExercise,
// with starter, solution and each mistake's files), in lecture order.
import { readExercise, ExerciseError } from '../grade/exercise.js';
import { findRegions, replaceRegion, sameOutsideRegion } from '../grade/regions.js';

/**
 * Exercises from `raws` ("/exercises/<id>/exercise.json" -> parsed JSON) and `texts`
 * ("/exercises/<id>/<path>" -> text). Pure: the page passes Vite's globs, a test the disk.
 * Throws an ExerciseError naming the file and field, as the batch's loader does.
 */
export function assembleExercises(raws, texts) {
  const out = [];
  for (const [where, raw] of Object.entries(raws)) {
    const m = /\/exercises\/([^/]+)\/exercise\.json$/.exec(where);
    if (!m) continue;
    const id = m[1];
    const source = `exercises/${id}/exercise.json`;
    const ex = readExercise(raw, { id, source });
    const read = (rel, what) => {
      const t = texts[`/exercises/${id}/${rel}`];
      if (typeof t !== 'string') throw new ExerciseError(source, null, `cannot read ${what} exercises/${id}/${rel}: no such file`);
      return t.replace(/\r\n/g, '\n');
    };
    ex.starter = {};
    ex.solution = {};
    for (const f of ex.files) {
      ex.starter[f] = read(f, 'the starter file');
      ex.solution[f] = read(`solution/${f}`, 'the solution file');
      for (const [what, t] of [['starter', ex.starter[f]], ['solution', ex.solution[f]]]) {
        if (!findRegions(t, `${id}/${what}/${f}`).some((r) => r.id === id)) throw new ExerciseError(source, 'files', `the ${what} ${f} has no region "${id}"`);
      }
      if (!sameOutsideRegion(ex.starter[f], ex.solution[f], id, f)) throw new ExerciseError(source, 'files', `the starter and the solution of ${f} differ outside the region "${id}"`);
    }
    for (const mistake of ex.mistakes) {
      mistake.files = {};
      if (!mistake.variant) continue;
      for (const [f, body] of Object.entries(mistake.variant)) mistake.files[f] = replaceRegion(ex.solution[f], id, read(body, `the mistake ${mistake.id}`), f);
    }
    out.push(ex);
  }
  return out.sort((a, b) => a.order - b.order || (a.id < b.id ? -1 : 1));
}

/** The bundled exercises (Vite's import.meta.glob: read when the page is built). */
export function bundledExercises() {
  const raws = import.meta.glob('/exercises/*/exercise.json', { eager: true, import: 'default' });
  const texts = import.meta.glob(['/exercises/*/*.{glsl,vert,frag,js,mjs}', '/exercises/*/solution/*', '/exercises/*/mistakes/*'], { eager: true, query: '?raw', import: 'default' });
  return assembleExercises(raws, texts);
}
