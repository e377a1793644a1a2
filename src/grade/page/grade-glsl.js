// A GLSL exercise graded in the page: the pictures come from the GPU worker (render-client.js),
// everything else from the grading core (src/grade/core/grade.js), the one the batch grader
// (src/grade/batch/batch.js) calls: the references, the starter's and the mistakes' pictures, the
// verdicts and the entries. A verdict that is not a picture (does not compile, does not link,
// time limit) is src/grade/core/glsl-text.js drawFailure's, the batch's own, so the page and the batch
// say the same thing about the same file.
import { drawFailure } from '../core/glsl-text.js';
import { gradedFiles } from '../core/exercise.js';
import { glslReferences, glslTests, failAll, scenesOf } from '../core/grade.js';

export { totalOf } from '../core/grade.js';

// The lab's own programs (the reference, the starter, the mistakes) are trusted: a generous limit.
const TRUSTED_LIMIT_MS = 20_000;

/**
 * The exercise's references (core.glslReferences). Throws when the lab's own programs do not
 * draw (a broken exercise or a browser without WebGL in workers).
 */
export function prepareReferences(gpu, ex) {
  return glslReferences(ex, (files, scenes) => gpu.render({ files, scenes, limitMs: TRUSTED_LIMIT_MS }));
}

// The student's files drawn (the one step that is the page's own): the earlier exercises'
// regions put back from the lab; the GPU worker makes the text plain, checks it and tags its
// lines with the student's own numbers. { images } | { reason, message, marks } | { superseded: true }.
async function drawStudent(gpu, ex, student, limitMs) {
  const { files, lines } = gradedFiles(ex, student);
  const result = await gpu.render({ files, lines, scenes: scenesOf(ex), limitMs, latest: 'student' });
  if (result.superseded) return result;
  return result.error ? drawFailure(result.error, ex.files) : { images: result.images };
}

/**
 * Grade the student's `files` (name -> text) on `ex` with `refs` from prepareReferences.
 * Returns { drawn, reason, message, messages: [{ file, line, severity, message }] (for the
 * editor), tests: [{ name, score, max, pass, verdict, image?, reference? }] } or
 * { superseded: true } when a newer text took its place before it was drawn.
 */
export async function gradeGlsl(gpu, ex, refs, files, { limitMs } = {}) {
  const missing = ex.files.find((f) => typeof files[f] !== 'string');
  if (missing) return { drawn: false, reason: 'missing', message: `no ${missing}: this exercise grades ${ex.files.join(' and ')}`, messages: [], tests: failAll(ex, 'missing', `no ${missing}: this exercise grades ${ex.files.join(' and ')}`) };
  const student = Object.fromEntries(ex.files.map((f) => [f, files[f]]));
  const drawn = await drawStudent(gpu, ex, student, limitMs);
  if (drawn.superseded) return drawn;
  const tests = glslTests(ex, refs, drawn, student);
  return drawn.images
    ? { drawn: true, reason: null, message: null, messages: [], tests }
    : { drawn: false, reason: drawn.reason, message: drawn.message, messages: drawn.marks ?? [], tests };
}
