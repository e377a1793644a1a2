// Exercises from one source: the starters and solutions are made from the lab's own files by their
// region markers, no starter shows another exercise's answer, the grader's splice puts the lab's
// code back in the other regions, and a broken exercise folder is named by its file and field.
import { describe, it, expect } from 'vitest';
import { mkdtempSync, mkdirSync, writeFileSync, readFileSync, cpSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { loadExercises } from '../../../src/grade/batch/exercise-files.js';
import { exerciseTexts, gradedFiles, readExercise, labPath } from '../../../src/grade/core/exercise.js';
import { findRegions, regionBody, replaceRegion, withLabRegions } from '../../../src/grade/core/regions.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', '..');
const exercises = await loadExercises();
const byId = new Map(exercises.map((e) => [e.id, e]));
const lab = (ex, f) => readFileSync(path.join(root, labPath(ex.kind, f)), 'utf8');
// A line of code that says something: not blank, not a comment, not a preprocessor line, not a lone brace.
const significant = (body) => body.split('\n').map((l) => l.trim()).filter((l) => l && !l.startsWith('//') && !l.startsWith('#') && !/^[{}()[\];,]*$/.test(l));

describe('the exercises are made from the lab\'s files', () => {
  it('every solution is the lab\'s own file, every starter the lab\'s file with each region stubbed', () => {
    for (const ex of exercises) {
      for (const f of ex.files) {
        const text = lab(ex, f);
        expect(ex.solution[f], `${ex.id}: ${f}`).toBe(text);
        // Outside the regions the starter is the lab's file, line for line.
        const strip = (t) => [...new Set(findRegions(t).map((r) => r.id))].reduce((acc, id) => replaceRegion(acc, id, ''), t);
        expect(strip(ex.starter[f]), `${ex.id}: ${f}`).toBe(strip(text));
        expect(regionBody(ex.starter[f], ex.region), `${ex.id}: ${f}`).toBe(readFileSync(path.join(ex.dir, 'stub', f), 'utf8').replace(/\n$/, ''));
      }
    }
  });

  it('no exercise folder holds a copy of a lab file: only exercise.json, stub/ and mistakes/', () => {
    for (const ex of exercises) expect(readdirSync(ex.dir).sort(), ex.id).toEqual(['exercise.json', 'mistakes', 'stub']);
  });

  it('no starter shows another exercise\'s answer (the other regions of its file are stubbed too)', () => {
    let pairs = 0;
    for (const a of exercises) {
      for (const b of exercises) {
        if (a === b) continue;
        for (const f of a.files.filter((x) => b.files.includes(x))) {
          const text = lab(a, f);
          const outside = new Set(significant([...new Set(findRegions(text).map((r) => r.id))].reduce((acc, id) => replaceRegion(acc, id, ''), text)));
          const answer = significant(regionBody(text, b.region)).filter((l) => !outside.has(l));
          expect(answer.length, `${b.id}: ${f}`).toBeGreaterThan(0);
          const starter = new Set(significant(a.starter[f]));
          for (const line of answer) expect(starter.has(line), `${a.id}'s starter shows ${b.id}'s "${line}"`).toBe(false);
          pairs++;
        }
      }
    }
    expect(pairs).toBe(14); // ordered pairs: 3 exercises share phong-reflection.glsl, 3 lights.glsl, 2 normals.js
    // The two the issue found: exercise 1's file held the specular term and Blinn-Phong's n . h.
    const diffuse = byId.get('diffuse').starter['phong-reflection.glsl'];
    expect(diffuse).not.toContain('dot(n, h)');
    expect(diffuse).not.toContain('2.0 * costheta * n - i');
    expect(diffuse).not.toContain('costhetag0 = costheta > 0.0');
    expect(byId.get('specular').starter['phong-reflection.glsl']).not.toMatch(/max\(costheta, 0\.0\)|dot\(n, h\)/);
    expect(byId.get('vertex-normals').starter['normals.js']).not.toContain('Math.hypot(nx, ny, nz)');
  });

  it('a mistake\'s file is the lab\'s file with only the exercise\'s region changed', () => {
    for (const ex of exercises) {
      for (const m of ex.mistakes.filter((x) => x.variant)) {
        for (const [f, t] of Object.entries(m.files)) {
          expect(t, `${ex.id}: ${m.id}`).not.toBe(ex.solution[f]);
          expect(replaceRegion(t, ex.region, ''), `${ex.id}: ${m.id}`).toBe(replaceRegion(ex.solution[f], ex.region, ''));
        }
      }
    }
  });
});

describe('the grader\'s splice (gradedFiles, withLabRegions)', () => {
  it('gives the starter the lab\'s code in the regions of the exercises before it, keeps the later ones stubbed, and leaves the solution and the mistakes as they are', () => {
    for (const ex of exercises) {
      const { files, lines } = gradedFiles(ex, ex.starter);
      for (const f of ex.files) {
        const ids = [...new Set(findRegions(ex.solution[f]).map((r) => r.id))];
        const orderOf = (id) => exercises.find((e) => e.region === id).order;
        expect(ex.given.sort(), ex.id).toEqual(ids.filter((id) => id !== ex.region && orderOf(id) < ex.order).sort());
        for (const id of ids) {
          const want = ex.given.includes(id) ? ex.solution[f] : ex.starter[f];
          expect(regionBody(files[f], id), `${ex.id}: region ${id}`).toBe(regionBody(want, id));
        }
        expect(lines[f]).toHaveLength(files[f].split('\n').length);
      }
      expect(gradedFiles(ex, ex.solution).files).toEqual(ex.solution);
      for (const m of ex.mistakes.filter((x) => x.variant)) expect(gradedFiles(ex, m.files).files).toEqual(m.files);
    }
    // The later exercise's answer is not the earlier one's to call: face-normals keeps vertexNormals' stub.
    const fn = byId.get('face-normals');
    expect(fn.given).toEqual([]);
    expect(gradedFiles(fn, fn.starter).files['normals.js']).toBe(fn.starter['normals.js']);
    expect(byId.get('vertex-normals').given).toEqual(['face-normals']);
    expect(byId.get('blinn-phong').given.sort()).toEqual(['diffuse', 'specular']);
    expect(byId.get('diffuse').given).toEqual([]);
  });

  it('keeps what the student wrote outside the regions and maps each line back to theirs', () => {
    const labText = 'top\n// ---- YOUR CODE (a) ----\nA1\nA2\n// ---- END OF YOUR CODE (a) ----\nmid\n// ---- YOUR CODE (b) ----\nB1\n// ---- END OF YOUR CODE (b) ----\nend';
    const student = 'top\nhelper\n// ---- YOUR CODE (a) ----\nstub\n// ---- END OF YOUR CODE (a) ----\nmid\n// ---- YOUR CODE (b) ----\nmine1\nmine2\n// ---- END OF YOUR CODE (b) ----\nend';
    const r = withLabRegions(student, labText, ['a']);
    expect(r.text).toBe('top\nhelper\n// ---- YOUR CODE (a) ----\nA1\nA2\n// ---- END OF YOUR CODE (a) ----\nmid\n// ---- YOUR CODE (b) ----\nmine1\nmine2\n// ---- END OF YOUR CODE (b) ----\nend');
    // mine1 is the student's line 8, now line 9 of what is drawn: a compiler's line 9 is theirs 8;
    // the lab's A1, A2 are put at the student's marker of region a (line 3).
    expect(r.lines).toEqual([1, 2, 3, 3, 3, 5, 6, 7, 8, 9, 10, 11]);
  });

  it('leaves a region the student split differently, or a file whose markers do not read, as the student wrote it', () => {
    const labText = '// ---- YOUR CODE (a) ----\nA\n// ---- END OF YOUR CODE (a) ----\n// ---- YOUR CODE (a) ----\nA2\n// ---- END OF YOUR CODE (a) ----\n';
    const oneBlock = '// ---- YOUR CODE (a) ----\nmine\n// ---- END OF YOUR CODE (a) ----\n';
    expect(withLabRegions(oneBlock, labText, ['a'])).toMatchObject({ text: oneBlock, lost: ['a'] });
    const unclosed = '// ---- YOUR CODE (a) ----\nmine\n';
    expect(withLabRegions(unclosed, labText, ['a'])).toEqual({ text: unclosed, lines: [1, 2, 3], lost: ['a'] });
    // Both blocks there: put back, nothing lost.
    const twoBlocks = '// ---- YOUR CODE (a) ----\nx\n// ---- END OF YOUR CODE (a) ----\n// ---- YOUR CODE (a) ----\ny\n// ---- END OF YOUR CODE (a) ----\n';
    expect(withLabRegions(twoBlocks, labText, ['a'])).toMatchObject({ text: labText, lost: [] });
  });
});

describe('a broken exercise is named by its file and field', () => {
  const labFiles = { 'shaders/x.glsl': 'a\n// ---- YOUR CODE (ex): do ----\nanswer;\n// ---- END OF YOUR CODE (ex) ----\n// ---- YOUR CODE (other): do ----\nother answer;\n// ---- END OF YOUR CODE (other) ----\n' };
  const raw = { title: 'T', lecture: 'L', kind: 'glsl', files: ['x.glsl'], task: 't', scenes: byId.get('diffuse').scenes.map(({ name, scene }) => ({ name, scene })) };
  const part = (over = {}, stubs = { 'x.glsl': 'stub;\n' }, id = 'ex') => ({ exercise: readExercise({ ...raw, ...over }, { id }), source: `exercises/${id}/exercise.json`, stubs, variants: {} });
  const other = part({}, { 'x.glsl': 'other stub;\n' }, 'other');

  it('makes the starter with every region stubbed', () => {
    const [ex] = exerciseTexts([part(), other], labFiles).filter((e) => e.id === 'ex');
    expect(ex.starter['x.glsl']).toBe('a\n// ---- YOUR CODE (ex): do ----\nstub;\n// ---- END OF YOUR CODE (ex) ----\n// ---- YOUR CODE (other): do ----\nother stub;\n// ---- END OF YOUR CODE (other) ----\n');
  });

  it('a region missing from the lab\'s file', () => {
    expect(() => exerciseTexts([part({ region: 'gone' }), other], labFiles)).toThrow(/exercises\/ex\/exercise.json: region: the lab's shaders\/x.glsl has no region "gone"/);
    expect(() => exerciseTexts([part({}, { 'x.glsl': 's\n' }, 'nope'), other], labFiles)).toThrow(/exercises\/nope\/exercise.json: files\[0\]: the lab's shaders\/x.glsl has no region "nope"/);
  });

  it('a stub for a block that does not exist, a stub for another file, no stub', () => {
    expect(() => exerciseTexts([part({}, { 'x.glsl': 'one;\n// ---- NEXT BLOCK ----\ntwo;\n' }), other], labFiles))
      .toThrow(/exercises\/ex\/exercise.json: stub\/x.glsl: .*region "ex" has 1 block, the replacement 2/);
    expect(() => exerciseTexts([part({}, { 'x.glsl': 's;\n', 'y.glsl': 's;\n' }), other], labFiles)).toThrow(/exercises\/ex\/exercise.json: stub\/y.glsl: "y.glsl" is not one of the exercise's files/);
    expect(() => exerciseTexts([part({}, {}), other], labFiles)).toThrow(/exercises\/ex\/exercise.json: files\[0\]: no stub\/x.glsl/);
  });

  it('a region of the lab\'s file that no exercise stubs (its answer would show)', () => {
    expect(() => exerciseTexts([part()], labFiles)).toThrow(/exercises\/ex\/exercise.json: files\[0\]: the lab's shaders\/x.glsl has a region "other" that no exercise gives a stub for/);
  });

  it('a region that is not an id', () => {
    expect(() => readExercise({ ...raw, region: 'Diffuse term' }, { id: 'ex' })).toThrow(/exercises\/ex\/exercise.json: region: expected the id of a region of the lab's files/);
    expect(readExercise(raw, { id: 'ex' }).region).toBe('ex');
  });

  it('a file the lab does not have', () => {
    expect(() => exerciseTexts([part({ files: ['nope.glsl'] }, { 'nope.glsl': 's\n' })], labFiles)).toThrow(/exercises\/ex\/exercise.json: files\[0\]: the lab has no shaders\/nope.glsl/);
  });

  it('from disk: the mistake file and the stub file by their paths; a course\'s folder takes the lab\'s stubs for the regions it does not write', async () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'shading-lab-course-'));
    cpSync(path.join(root, 'exercises', 'spot'), path.join(dir, 'my-spot'), { recursive: true });
    const json = JSON.parse(readFileSync(path.join(dir, 'my-spot', 'exercise.json'), 'utf8'));
    writeFileSync(path.join(dir, 'my-spot', 'exercise.json'), JSON.stringify({ ...json, region: 'spot' }));
    const [mine] = await loadExercises(dir);
    expect(mine.starter).toEqual(byId.get('spot').starter);
    writeFileSync(path.join(dir, 'my-spot', 'stub', 'lights.glsl'), 'a;\n// ---- NEXT BLOCK ----\nb;\n');
    await expect(loadExercises(dir)).rejects.toThrow(/my-spot\/exercise.json: stub\/lights.glsl: .*region "spot" has 1 block, the replacement 2/);
    mkdirSync(path.join(dir, 'my-spot', 'stub'), { recursive: true });
    writeFileSync(path.join(dir, 'my-spot', 'stub', 'lights.glsl'), 'f;\n');
    writeFileSync(path.join(dir, 'my-spot', 'exercise.json'), JSON.stringify({ ...json }));
    await expect(loadExercises(dir)).rejects.toThrow(/my-spot\/exercise.json: files\[0\]: the lab's shaders\/lights.glsl has no region "my-spot"/);
  });
});

describe('npm run grade -- --write-starters DIR', () => {
  const grade = (...args) => spawnSync(process.execPath, [path.join(root, 'scripts', 'grade.mjs'), ...args], { encoding: 'utf8', cwd: root });

  it('writes what each student receives, as DIR/<id>/<file>', () => {
    const out = path.join(mkdtempSync(path.join(tmpdir(), 'shading-lab-starters-')), 'handout');
    const r = grade('--write-starters', out);
    expect(r.status, r.stderr).toBe(0);
    expect(r.stdout).toMatch(/wrote 12 starter files of 12 exercises/);
    expect(readdirSync(out).sort()).toEqual(exercises.map((e) => e.id).sort());
    for (const ex of exercises) {
      expect(readdirSync(path.join(out, ex.id))).toEqual(ex.files);
      for (const f of ex.files) expect(readFileSync(path.join(out, ex.id, f), 'utf8')).toBe(ex.starter[f]);
    }
  });

  it('--exercise picks one; an unknown one is a usage error', () => {
    const out = mkdtempSync(path.join(tmpdir(), 'shading-lab-starters-'));
    const r = grade('--write-starters', out, '--exercise', 'spot');
    expect(r.status, r.stderr).toBe(0);
    expect(readdirSync(out)).toEqual(['spot']);
    const bad = grade('--write-starters', out, '--exercise', 'nope');
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(/no exercise "nope"/);
  });
});
