// The Practice page's exercises are the batch grader's: the bundle Vite builds into the page
// (import.meta.glob over exercises/) gives the same objects, texts and mistake files as
// src/grade/batch/exercise-files.js reads from disk; a broken bundle names the file.
import { describe, it, expect } from 'vitest';
import { bundledExercises, assembleExercises } from '../../src/practice/exercises.js';
import { loadExercises } from '../../src/grade/batch/exercise-files.js';
import { labPath } from '../../src/grade/core/exercise.js';
import { readFileSync } from 'node:fs';

const source = (rel) => readFileSync(new URL(`../../${rel}`, import.meta.url), 'utf8');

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
    const raw = { title: 'T', lecture: 'L', kind: 'js', files: ['normals.js'], region: 'face-normals', task: 'x', function: { name: 'faceNormals', args: 'mesh', item: 3 }, cases: [{ name: 'c', mesh: { shape: 'cube' } }], mistakes: [{ id: 'm', name: 'n', variant: { 'normals.js': 'mistakes/m.js' } }] };
    const lab = { '/src/mesh/normals.js': '// ---- YOUR CODE (face-normals)\nx\n// ---- END OF YOUR CODE (face-normals)\n' };
    expect(() => assembleExercises({ '/exercises/broken/exercise.json': raw }, {}, lab))
      .toThrow(/exercises\/broken\/exercise.json: cannot read the mistake m exercises\/broken\/mistakes\/m.js: no such file/);
    const noMistakes = { ...raw, mistakes: [] };
    expect(() => assembleExercises({ '/exercises/broken/exercise.json': noMistakes }, {}, lab))
      .toThrow(/exercises\/broken\/exercise.json: files\[0\]: no stub\/normals.js/);
    expect(() => assembleExercises({ '/exercises/broken/exercise.json': noMistakes }, { '/exercises/broken/stub/normals.js': 'y\n' }, {}))
      .toThrow(/exercises\/broken\/exercise.json: files\[0\]: the lab has no src\/mesh\/normals.js/);
  });

  // The page's glob must stay a literal for Vite, so the lab's JS files are named twice: in it and
  // in src/grade/core/exercise.js's LAB_MODULES. Both are read here as text.
  it('bundle the lab JS files that LAB_MODULES names, and those the JS exercises grade', async () => {
    const glob = /const lab = import\.meta\.glob\(\[([^\]]*)\]/.exec(source('src/practice/exercises.js'))[1];
    const globbed = [...glob.matchAll(/'\/(src\/[^']+)'/g)].map((m) => m[1]).sort();
    const table = /const LAB_MODULES = \{([^}]*)\}/.exec(source('src/grade/core/exercise.js'))[1];
    const named = [...table.matchAll(/'[^']+':\s*'([^']+)'/g)].map((m) => m[1]).sort();
    expect(globbed.length).toBeGreaterThanOrEqual(2);
    expect(named).toEqual(globbed);
    const graded = [...new Set((await loadExercises()).filter((e) => e.kind === 'js').flatMap((e) => e.files.map((f) => labPath('js', f))))].sort();
    expect(graded).toEqual(globbed);
  });
});
