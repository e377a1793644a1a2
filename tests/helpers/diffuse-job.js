// The diffuse exercise as a GPU job, for the tests of both GPU workers (the batch's and the
// page's): its shader file, the solution, its scenes, and the solution with a line put in at
// ANCHOR, a line of the function the exercise grades (code every scene compiles).
import { loadExercises } from '../../src/grade/batch/exercise-files.js';

const ex = (await loadExercises()).find((e) => e.id === 'diffuse');
export const file = ex.files[0];
export const solution = ex.solution[file];
export const scenes = ex.scenes.map((s) => ({ scene: s.scene, width: s.width, height: s.height }));
export const ANCHOR = 'float costheta = dot(i, n);';
export const at = (text) => solution.replace(ANCHOR, text);
