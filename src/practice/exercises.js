// The exercises, bundled into the page at build time (no network at run time): each
// exercises/<id>/exercise.json with its stub/ and mistakes/, and the lab's own files they are
// made from, into the same objects src/grade/batch/exercise-files.js makes from disk
// (src/grade/core/exercise.js readExercise and exerciseTexts), in lecture order.
import { readExercise, exerciseTexts, ExerciseError } from '../grade/core/exercise.js';

/**
 * Exercises from `raws` ("/exercises/<id>/exercise.json" -> parsed JSON), `texts`
 * ("/exercises/<id>/<path>" -> text: stub/ and mistakes/) and `lab` ("/shaders/<file>",
 * "/src/<file>" -> text). Pure: the page passes Vite's globs, a test the disk. Throws an
 * ExerciseError naming the file and field, as the batch's loader does.
 */
export function assembleExercises(raws, texts, lab) {
  const parts = [];
  for (const [where, raw] of Object.entries(raws)) {
    const m = /\/exercises\/([^/]+)\/exercise\.json$/.exec(where);
    if (!m) continue;
    const id = m[1];
    const source = `exercises/${id}/exercise.json`;
    const exercise = readExercise(raw, { id, source });
    const read = (rel, what) => {
      const t = texts[`/exercises/${id}/${rel}`];
      if (typeof t !== 'string') throw new ExerciseError(source, null, `cannot read ${what} exercises/${id}/${rel}: no such file`);
      return t.replace(/\r\n/g, '\n');
    };
    const stubs = {};
    for (const key of Object.keys(texts).sort()) {
      const s = new RegExp(`^/exercises/${id}/stub/([^/]+)$`).exec(key);
      if (s) stubs[s[1]] = read(`stub/${s[1]}`, 'the stub');
    }
    const variants = {};
    for (const mistake of exercise.mistakes) {
      if (!mistake.variant) continue;
      variants[mistake.id] = {};
      for (const [f, body] of Object.entries(mistake.variant)) variants[mistake.id][f] = read(body, `the mistake ${mistake.id}`);
    }
    parts.push({ exercise, source, stubs, variants });
  }
  const files = Object.fromEntries(Object.entries(lab).map(([k, t]) => [k.replace(/^\//, ''), t.replace(/\r\n/g, '\n')]));
  return exerciseTexts(parts, files);
}

/** The bundled exercises (Vite's import.meta.glob: read when the page is built). */
export function bundledExercises() {
  const raws = import.meta.glob('/exercises/*/exercise.json', { eager: true, import: 'default' });
  const texts = import.meta.glob(['/exercises/*/stub/*', '/exercises/*/mistakes/*'], { eager: true, query: '?raw', import: 'default' });
  // The lab's files exercises are made from: its shaders, and the JS modules a JS exercise grades.
  const lab = import.meta.glob(['/shaders/*.{glsl,vert,frag}', '/src/mesh/normals.js', '/src/camera/camera.js'], { eager: true, query: '?raw', import: 'default' });
  return assembleExercises(raws, texts, lab);
}
