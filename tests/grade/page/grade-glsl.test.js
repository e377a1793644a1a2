// A GLSL exercise graded the page's way (src/grade/page/grade-glsl.js), its GPU worker stood in
// for by the batch's headless-gl pool (the same job: files and scenes in, pictures out): the
// lab's solution scores full marks, the untouched starter 0, a file that does not compile 0
// with a mark at the student's line, a missing file is named, and a superseded draw says so.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { loadExercises } from '../../../src/grade/batch/exercise-files.js';
import { createPool } from '../../../src/grade/batch/process-pool.js';
import { prepareReferences, gradeGlsl, totalOf } from '../../../src/grade/page/grade-glsl.js';

const ex = (await loadExercises()).find((e) => e.id === 'diffuse');
const file = ex.files[0];
let pool, gpu, refs;
beforeAll(async () => {
  pool = createPool({ size: 1 });
  gpu = { render: ({ files, scenes, lines }) => pool.render(files, scenes, lines) };
  refs = await prepareReferences(gpu, ex);
}, 120_000);
afterAll(() => pool?.close());

describe('gradeGlsl', () => {
  it('the lab\'s own file scores full marks, the starter 0', async () => {
    const solution = await gradeGlsl(gpu, ex, refs, { [file]: ex.solution[file] });
    expect(solution.drawn).toBe(true);
    expect(totalOf(solution.tests).score).toBe(ex.points);
    const starter = await gradeGlsl(gpu, ex, refs, { [file]: ex.starter[file] });
    expect(totalOf(starter.tests).score).toBe(0);
  }, 60_000);

  it('a file that does not compile scores 0 with a mark at the student\'s line', async () => {
    const lines = ex.solution[file].split('\n');
    const at = lines.findIndex((l) => l.includes('YOUR CODE (diffuse)')) + 2; // the region's first line
    lines.splice(at - 1, 0, '  float broken = ;');
    const r = await gradeGlsl(gpu, ex, refs, { [file]: lines.join('\n') });
    expect(r.drawn).toBe(false);
    expect(totalOf(r.tests).score).toBe(0);
    expect(r.messages.some((m) => m.file === file && m.line === at)).toBe(true);
  }, 60_000);

  it('names a missing file, and passes a superseded draw on', async () => {
    expect(await gradeGlsl(gpu, ex, refs, {})).toMatchObject({ drawn: false, reason: 'missing', message: `no ${file}: this exercise grades ${file}` });
    const later = { render: async () => ({ superseded: true }) };
    expect(await gradeGlsl(later, ex, refs, { [file]: ex.solution[file] })).toEqual({ superseded: true });
  });
});
