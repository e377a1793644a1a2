// The Practice page's exercises are the batch grader's: the bundle Vite builds into the page
// (import.meta.glob over exercises/) gives the same objects, texts and mistake files as
// src/node/grade-exercises.js reads from disk; a broken bundle names the file.
import { describe, it, expect } from 'vitest';
import { bundledExercises, assembleExercises } from '../../src/practice/exercises.js';
import { loadExercises } from '../../src/node/grade-exercises.js';

describe('the bundled exercises', () => {
  it('are the exercises the batch grader loads from disk, in the same (lecture) order', async () => {
    const page = bundledExercises();
    const disk = (await loadExercises()).map(({ dir, ...ex }) => ex);
    expect(page.map((e) => e.id)).toEqual(disk.map((e) => e.id));
    expect(page.length).toBeGreaterThanOrEqual(12);
    expect(page).toEqual(disk);
    // The mistakes' files are the solution with the mistake's region body spliced in.
    const diffuse = page.find((e) => e.id === 'diffuse');
    expect(diffuse.mistakes.find((m) => m.id === 'lightReversed').files['phong-reflection.glsl']).not.toBe(diffuse.solution['phong-reflection.glsl']);
  });

  it('name the missing file of a broken bundle', () => {
    const raw = { title: 'T', lecture: 'L', kind: 'js', files: ['normals.js'], task: 'x', function: { name: 'faceNormals', args: 'mesh', item: 3 }, cases: [{ name: 'c', mesh: { shape: 'cube' } }] };
    expect(() => assembleExercises({ '/exercises/broken/exercise.json': raw }, { '/exercises/broken/normals.js': '// ---- YOUR CODE (broken)\n// ---- END OF YOUR CODE (broken)\n' }))
      .toThrow(/exercises\/broken\/exercise.json: cannot read the solution file exercises\/broken\/solution\/normals.js: no such file/);
  });
});
