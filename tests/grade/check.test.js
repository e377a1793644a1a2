// npm run check -- SUBMISSION: the grader's verdicts as tests, one per exercise scene (or JS
// case), for a student working locally. A failing scene writes the submission's picture, the
// reference and the difference map to GRADE_CHECK_OUT (default tests/grade/__diff__).
// Run by npm test without a submission, it grades the lab's own files, which must pass every
// scene of every exercise: shaders/ and src/mesh/normals.js, src/camera/camera.js are a full-score submission.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdirSync, mkdtempSync, copyFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadExercises, EXERCISES_DIR } from '../../src/grade/batch/exercise-files.js';
import { createGrader } from '../../src/grade/batch/batch.js';
import { differenceImage } from '../../src/grade/core/grade-images.js';
import { encodePNG } from '../../src/headless/headless-gl.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const only = process.env.GRADE_CHECK_EXERCISE;
const exercises = (await loadExercises(process.env.GRADE_CHECK_EXERCISES ? path.resolve(process.env.GRADE_CHECK_EXERCISES) : EXERCISES_DIR))
  .filter((e) => !only || only === 'all' || e.id === only);
const out = path.resolve(process.env.GRADE_CHECK_OUT ?? path.join(root, 'tests', 'grade', '__diff__'));

// Without a submission: the lab's own files, copied into one folder as a student would hand them in.
function labSubmission() {
  const dir = mkdtempSync(path.join(tmpdir(), 'shading-lab-own-'));
  for (const f of readdirSync(path.join(root, 'shaders'))) copyFileSync(path.join(root, 'shaders', f), path.join(dir, f));
  for (const f of ['mesh/normals.js', 'camera/camera.js']) copyFileSync(path.join(root, 'src', f), path.join(dir, path.basename(f)));
  return dir;
}
const submission = process.env.GRADE_CHECK_SUBMISSION ? path.resolve(process.env.GRADE_CHECK_SUBMISSION) : labSubmission();

let grader, graded;
beforeAll(async () => {
  grader = await createGrader({ exercises });
  [graded] = await grader.grade([{ name: path.basename(submission), path: submission }]);
}, 300_000);
afterAll(() => grader?.close());

const slug = (s) => s.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '');

describe(`npm run check: ${process.env.GRADE_CHECK_SUBMISSION ? submission : "the lab's own files"}`, () => {
  for (const ex of exercises) {
    describe(`${ex.id}: ${ex.title} (${ex.files.join(', ')})`, () => {
      const names = ex.kind === 'glsl' ? ex.scenes.map((s) => s.name) : ex.cases.map((c) => c.name);
      for (const name of names) {
        it(name, () => {
          const t = graded.exercises.find((e) => e.id === ex.id).tests.find((x) => x.name === name);
          if (!t.pass && t.image && t.reference) {
            mkdirSync(out, { recursive: true });
            const base = path.join(out, `${ex.id}-${slug(name)}`);
            writeFileSync(`${base}-yours.png`, encodePNG(t.image));
            writeFileSync(`${base}-reference.png`, encodePNG(t.reference));
            writeFileSync(`${base}-diff.png`, encodePNG(differenceImage(t.image, t.reference, { tolerance: ex.tolerance })));
          }
          const where = !t.pass && t.image ? `\n(pictures: ${path.relative(process.cwd(), path.join(out, `${ex.id}-${slug(name)}`))}-{yours,reference,diff}.png)` : '';
          expect(t.pass, `${t.verdict.message}${where}`).toBe(true);
          expect(t.score).toBe(t.max);
        });
      }
    });
  }
});
