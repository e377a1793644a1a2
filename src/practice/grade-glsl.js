// A GLSL exercise graded in the page: the pictures come from the GPU worker (render-client.js),
// every verdict from the pure core (src/grade), exactly as the batch grader (src/node/grade.js)
// makes them: the reference is the lab's own shaders on each scene (with coverage), each known
// mistake is drawn once, the student's program is drawn with their files over the lab's, and
// gradeImages + nameMistakes decide. A verdict that is not a picture (does not compile, does not
// link, time limit) is src/grade/glsl.js drawFailure's, the batch's own, so the page and the
// batch say the same thing about the same file.
import { gradeImages, invisibleMistakes } from '../grade/images.js';
import { nameMistakes } from '../grade/diagnosis.js';
import { drawFailure } from '../grade/glsl.js';
import { pointsEach } from '../grade/exercise.js';

const scenesOf = (ex, extra = {}) => ex.scenes.map((s) => ({ scene: s.scene, width: s.width, height: s.height, ...extra }));

// The lab's own programs (the reference, the mistakes) are trusted: a generous limit.
const TRUSTED_LIMIT_MS = 20_000;

/**
 * The exercise's references: { images, mistakes: [{ ...mistake, images }], invisible } (per
 * scene, the ids of the mistakes that do not show there). Throws when the lab's own programs do
 * not draw (a broken exercise or a browser without WebGL in workers).
 */
export async function prepareReferences(gpu, ex) {
  const lab = await gpu.render({ files: {}, scenes: scenesOf(ex, { coverage: true }), limitMs: TRUSTED_LIMIT_MS });
  if (lab.error) throw new Error(`the lab's own shaders did not draw this exercise's scenes: ${lab.error.message ?? lab.error.log}`);
  const mistakes = [];
  for (const m of ex.mistakes) {
    const r = await gpu.render({ files: m.variant ? m.files : {}, scenes: scenesOf(ex, m.pitfall ? { pitfalls: { [m.pitfall]: true } } : {}), limitMs: TRUSTED_LIMIT_MS });
    if (r.error) throw new Error(`the known mistake "${m.name}" did not draw: ${r.error.message ?? r.error.log}`);
    mistakes.push({ ...m, images: r.images });
  }
  const invisible = lab.images.map((img, k) => invisibleMistakes(img, mistakes.map((m) => ({ id: m.id, image: m.images[k] })), { tolerance: ex.tolerance }));
  return { images: lab.images, mistakes, invisible };
}

function entry(name, max, verdict, extra = {}) {
  return { name, score: Math.round(verdict.score * max * 100) / 100, max, pass: verdict.pass, verdict, ...extra };
}

function failAll(ex, reason, message, messages = []) {
  const max = pointsEach(ex);
  return { drawn: false, reason, message, messages, tests: ex.scenes.map((s) => entry(s.name, max, { pass: false, score: 0, reason, diagnosis: null, message })) };
}

/** The total of graded tests: { score, max } rounded to hundredths, as the batch adds them. */
export function totalOf(tests) {
  return { score: Math.round(tests.reduce((a, t) => a + t.score, 0) * 100) / 100, max: Math.round(tests.reduce((a, t) => a + t.max, 0) * 100) / 100 };
}

/**
 * Grade the student's `files` (name -> text) on `ex` with `refs` from prepareReferences.
 * Returns { drawn, reason, message, messages: [{ file, line, severity, message }] (for the
 * editor), tests: [{ name, score, max, pass, verdict, image?, reference? }] } or
 * { superseded: true } when a newer text took its place before it was drawn.
 */
export async function gradeGlsl(gpu, ex, refs, files, { limitMs } = {}) {
  for (const f of ex.files) {
    const text = files[f];
    if (typeof text !== 'string') return failAll(ex, 'missing', `no ${f}: this exercise grades ${ex.files.join(' and ')}`);
  }
  // The student's files as they are: the GPU worker makes them plain, checks and tags them.
  const student = Object.fromEntries(ex.files.map((f) => [f, files[f]]));
  const result = await gpu.render({ files: student, scenes: scenesOf(ex), limitMs, latest: 'student' });
  if (result.superseded) return result;
  if (result.error) {
    const { reason, message, marks } = drawFailure(result.error, ex.files);
    return failAll(ex, reason, message, marks);
  }
  const max = pointsEach(ex);
  const verdicts = nameMistakes(ex.scenes.map((s, k) => {
    const mistakes = refs.mistakes.map((m) => ({ ...m, image: m.images[k] }));
    return gradeImages(result.images[k], refs.images[k], mistakes, { tolerance: ex.tolerance, partialCredit: ex.partialCredit });
  }), refs.invisible);
  return { drawn: true, reason: null, message: null, messages: [], tests: ex.scenes.map((s, k) => entry(s.name, max, verdicts[k], { image: result.images[k], reference: refs.images[k] })) };
}
