// A submission read as students upload it: files at the top, inside one folder (a zipped
// folder), under shaders/ and src/ as in the lab's repository, or one folder down and then
// there; the same file in two places is an error naming both; and every submission keeps a
// name of its own, whatever its folder is called.
import { describe, it, expect, afterAll } from 'vitest';
import { mkdtempSync, mkdirSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { readSubmission, submissionsFrom, uniqueNames } from '../../../src/grade/batch/read-submission.js';
import { loadExercises } from '../../../src/grade/batch/exercise-files.js';
import { createGrader } from '../../../src/grade/batch/batch.js';

const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-submission-'));
function tree(name, files) {
  const dir = path.join(tmp, name);
  for (const [f, t] of Object.entries(files)) {
    mkdirSync(path.dirname(path.join(dir, f)), { recursive: true });
    writeFileSync(path.join(dir, f), t);
  }
  mkdirSync(dir, { recursive: true });
  return dir;
}
const NAMES = ['phong.frag', 'normals.js', 'lights.glsl'];
const FRAG = 'void main() { gl_FragColor = vec4(1.0); }\n';
const JS = 'export function faceNormals() { return []; }\n';

describe('readSubmission finds the files in the layouts students upload', () => {
  const layouts = {
    'at the top': { 'phong.frag': FRAG, 'normals.js': JS },
    'inside one folder (a zipped folder)': { 'alice/phong.frag': FRAG, 'alice/normals.js': JS },
    'under shaders/ and src/ as in the repository': { 'shaders/phong.frag': FRAG, 'src/mesh/normals.js': JS, 'README.md': 'mine' },
    'one folder down, then shaders/ and src/': { 'shading-lab-main/shaders/phong.frag': FRAG, 'shading-lab-main/src/normals.js': JS, 'shading-lab-main/package.json': '{}' },
    'inside one folder beside what an archiver adds': { 'bob/phong.frag': FRAG, 'bob/normals.js': JS, '__MACOSX/bob/._phong.frag': 'junk', '.DS_Store': 'junk' },
  };
  for (const [what, files] of Object.entries(layouts)) {
    it(what, async () => {
      const dir = tree(what.replace(/\W+/g, '-'), files);
      const got = await readSubmission(dir, NAMES);
      expect(got['phong.frag'].text).toBe(FRAG);
      expect(got['normals.js'].text).toBe(JS);
      expect(got['lights.glsl']).toEqual({ problem: 'missing' });
      const where = Object.keys(files).find((f) => f.endsWith('phong.frag'));
      expect(got['phong.frag'].at).toBe(where);
    });
  }

  it('a file found twice is an error naming both paths; the other files are still read', async () => {
    const dir = tree('twice', { 'phong.frag': FRAG, 'shaders/phong.frag': FRAG.replace('1.0', '0.5'), 'src/mesh/normals.js': JS });
    const got = await readSubmission(dir, NAMES);
    expect(got['phong.frag'].problem).toMatch(/phong\.frag is in the submission twice, as phong\.frag and shaders\/phong\.frag/);
    expect(got['normals.js'].text).toBe(JS);
    const nested = tree('twice-nested', { 'carol/shaders/normals.js': JS, 'carol/src/normals.js': JS });
    expect((await readSubmission(nested, NAMES))['normals.js'].problem).toMatch(/as carol\/shaders\/normals\.js and carol\/src\/normals\.js/);
  });

  it('two folders at the top are not guessed between: the files are missing', async () => {
    const dir = tree('two-folders', { 'a/phong.frag': FRAG, 'b/phong.frag': FRAG });
    expect((await readSubmission(dir, NAMES))['phong.frag']).toEqual({ problem: 'missing' });
  });

  it('CRLF line ends are read as LF', async () => {
    const dir = tree('crlf', { 'phong.frag': FRAG.replace(/\n/g, '\r\n') });
    expect((await readSubmission(dir, NAMES))['phong.frag'].text).toBe(FRAG);
  });
});

describe('every submission has a name of its own', () => {
  it('folders of the same name, and a later folder already named like the renamed one', () => {
    const subs = submissionsFrom([path.join(tmp, 'x', 'alice'), path.join(tmp, 'y', 'alice'), path.join(tmp, 'z', 'alice-2'), path.join(tmp, 'w', 'bob.json')]);
    expect(subs.map((s) => s.name)).toEqual(['alice', 'alice-3', 'alice-2', 'bob']);
    expect(new Set(subs.map((s) => s.path)).size).toBe(4);
  });

  it('uniqueNames keeps the first of each and gives later ones a free suffix', () => {
    expect(uniqueNames(['ann-lee', 'ann-lee', 'ann-lee-2', 'ann-lee'])).toEqual(['ann-lee', 'ann-lee-3', 'ann-lee-2', 'ann-lee-4']);
    expect(uniqueNames(['a', 'b'])).toEqual(['a', 'b']);
  });
});

describe('graded in those layouts', () => {
  const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', '..');
  const lab = (f) => readFileSync(path.join(root, f), 'utf8');
  let grader;
  afterAll(() => grader?.close());

  it('the lab\'s files score full marks inside a zipped folder and in the repository\'s layout; twice is 0 naming both', async () => {
    const exercises = (await loadExercises()).filter((e) => ['phong', 'face-normals'].includes(e.id));
    grader = await createGrader({ exercises });
    const subs = submissionsFrom([
      tree('graded-zipped', { 'alice/phong.frag': lab('shaders/phong.frag'), 'alice/normals.js': lab('src/mesh/normals.js') }),
      tree('graded-repository', { 'shaders/phong.frag': lab('shaders/phong.frag'), 'src/mesh/normals.js': lab('src/mesh/normals.js'), 'README.md': '' }),
      tree('graded-twice', { 'phong.frag': lab('shaders/phong.frag'), 'shaders/phong.frag': lab('shaders/phong.frag'), 'src/mesh/normals.js': lab('src/mesh/normals.js') }),
    ]);
    const [zipped, repository, twice] = await grader.grade(subs);
    for (const g of [zipped, repository]) for (const e of g.exercises) expect(e.score, `${g.name} / ${e.id}: ${e.tests.map((t) => t.verdict.message).join(' | ')}`).toBe(e.max);
    const phong = twice.exercises.find((e) => e.id === 'phong');
    expect(phong.score).toBe(0);
    for (const t of phong.tests) expect(t.verdict.message).toMatch(/phong\.frag is in the submission twice, as phong\.frag and shaders\/phong\.frag/);
    expect(twice.exercises.find((e) => e.id === 'face-normals').score).toBe(10);
  }, 300_000);
});
