// The batch grader's references (src/grade/batch/batch.js) are drawn once per exercise scene
// and kept on disk: a later run (the next Gradescope submission) reads them back instead of
// drawing them, with the same verdicts, and any change to what they depend on (a scene, a
// mistake, the lab's shaders) draws them anew.
import { describe, it, expect } from 'vitest';
import { mkdtempSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { loadExercises } from '../../../src/grade/batch/exercise-files.js';
import { createGrader } from '../../../src/grade/batch/batch.js';
import { writeSubmission } from '../hostile-submissions.js';

const exercises = (await loadExercises()).filter((e) => e.id === 'diffuse');
const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-cache-'));
const cacheDir = path.join(tmp, 'cache');
const sub = writeSubmission(tmp, 'noMax', exercises[0].mistakes.find((m) => m.id === 'twoSided').files);

async function gradeWith(exs) {
  const grader = await createGrader({ exercises: exs, cacheDir });
  try {
    const [g] = await grader.grade([sub]);
    return { stats: grader.stats, tests: g.exercises[0].tests.map((t) => [t.name, t.score, t.verdict.message]) };
  } finally {
    grader.close();
  }
}

describe('references kept between runs', () => {
  it('are drawn on the first run, read back on the next, with the same verdicts', async () => {
    const first = await gradeWith(exercises);
    expect(first.stats.referencesFromCache).toBe(0);
    expect(readdirSync(cacheDir).filter((f) => f.endsWith('.v8'))).toHaveLength(1);
    const second = await gradeWith(exercises);
    expect(second.stats.referencesFromCache).toBe(1);
    expect(second.tests).toEqual(first.tests);
    expect(second.tests.some(([, score]) => score < 5)).toBe(true);
  }, 120_000);

  it('are drawn anew when a scene changes', async () => {
    const moved = structuredClone(exercises[0]);
    moved.scenes[0].scene.lights[0].position = [2.5, 0.5, 1];
    const r = await gradeWith([moved]);
    expect(r.stats.referencesFromCache).toBe(0);
    expect(readdirSync(cacheDir).filter((f) => f.endsWith('.v8'))).toHaveLength(2);
  }, 120_000);
});
