// An exercise's description read and checked (src/grade/core/exercise.js): defaults filled in,
// a bad field refused with a message naming it, points split over the scenes or cases, and the
// lab file a graded file comes from.
import { describe, it, expect } from 'vitest';
import { readExercise, pointsEach, labPath, ExerciseError } from '../../../src/grade/core/exercise.js';

const js = { title: 'Face normals', lecture: 'Meshes', kind: 'js', files: ['normals.js'], task: 'Write it.', function: { name: 'faceNormals', args: 'mesh', item: 3 }, cases: [{ name: 'cube', mesh: { shape: 'cube' } }, { name: 'soup', generate: 'triangles', seed: 2 }, { name: 'bad', call: [1], expect: 'throws' }], mistakes: [{ id: 'flip', name: 'Flipped', variant: { 'normals.js': 'mistakes/flip.js' } }] };
const read = (raw, id = 'face-normals') => readExercise(raw, { id });
const refused = (raw, id) => { try { read(raw, id); } catch (err) { return err; } return null; };

describe('readExercise', () => {
  it('fills in the defaults', () => {
    const ex = read(js);
    expect(ex).toMatchObject({ id: 'face-normals', region: 'face-normals', points: 10, order: 1000, partialCredit: true, tolerance: {}, hints: [], hintFor: [] });
    expect(ex.fn).toEqual({ name: 'faceNormals', args: 'mesh', item: 3, per: 'result' });
    expect(ex.cases.map((c) => c.why)).toEqual(['', '', '']);
    expect(ex.mistakes).toEqual([{ id: 'flip', name: 'Flipped', slide: '', explain: '', pitfall: null, variant: { 'normals.js': 'mistakes/flip.js' } }]);
  });

  it('reads a hint linked to mistakes and places', () => {
    const ex = read({ ...js, hints: ['plain', { text: 'linked', mistakes: ['flip'], where: ['rim'], unwritten: true, blank: false }] });
    expect(ex.hints).toEqual(['plain', 'linked']);
    expect(ex.hintFor).toEqual([{}, { mistakes: ['flip'], where: ['rim'], unwritten: true }]);
  });

  it('refuses a bad field by its name, in the file it is in', () => {
    const cases = [
      [{ ...js, Title: 'x' }, 'exercises/face-normals/exercise.json: Title: unknown key (did you mean "title"?)'],
      [{ ...js, tolerence: {} }, 'tolerence: unknown key (did you mean "tolerance"?)'],
      [{ ...js, extra: 1 }, 'extra: unknown key; allowed: title, order'],
      [{ ...js, kind: 'python' }, 'kind: expected "glsl" or "js", got "python"'],
      [{ ...js, files: ['../normals.js'] }, 'files[0]: "../normals.js" is not a plain file name'],
      [{ ...js, files: ['normals.glsl'] }, 'files[0]: a JS exercise\'s file ends in .js or .mjs'],
      [{ ...js, points: 0 }, 'points: expected a positive number, got 0'],
      [{ ...js, tolerance: { abs: -1 } }, 'tolerance.abs: expected a number >= 0, got -1'],
      [{ ...js, hints: [{ text: 'h', mistakes: ['nope'] }] }, 'hints[0].mistakes[0]: no mistake "nope" in this exercise (flip)'],
      [{ ...js, title: ' ' }, 'title: expected a non-empty string'],
      [{ ...js, function: { ...js.function, args: 'scene' } }, 'function.args: expected "mesh"'],
      [{ ...js, cases: [js.cases[0], js.cases[0]] }, 'cases[1].name: "cube" is used twice'],
      [{ ...js, mistakes: [{ id: 'p', name: 'P', pitfall: 'noMax' }] }, 'mistakes[0].pitfall: pitfall programs exist for GLSL exercises only'],
      [{ ...js, mistakes: [{ id: 'v', name: 'V', variant: { 'other.js': 'mistakes/v.js' } }] }, 'mistakes[0].variant: "other.js" is not one of the exercise\'s files (normals.js)'],
      [{ ...js, mistakes: [{ id: 'n', name: 'N' }] }, 'mistakes[0]: a mistake needs a "pitfall" or a "variant"'],
    ];
    for (const [raw, message] of cases) {
      const err = refused(raw);
      expect(err, message).toBeInstanceOf(ExerciseError);
      expect(err.message).toContain(message);
    }
    expect(refused(js, 'Bad_Id').message).toContain('the folder name "Bad_Id" is not an exercise id');
  });

  it('a GLSL exercise needs its scenes, each named once and sized from 8 to 1024', () => {
    const glsl = { ...js, kind: 'glsl', files: ['phong-reflection.glsl'], mistakes: [], function: undefined, cases: undefined };
    expect(refused(glsl).message).toContain('scenes: expected a list of the scenes');
    const scene = { name: 's', scene: {}, width: 4 };
    expect(refused({ ...glsl, scenes: [scene] }).message).toContain('scenes[0].width: expected an integer from 8 to 1024, got 4');
  });
});

describe('pointsEach and labPath', () => {
  it('splits the points evenly in hundredths', () => {
    expect(pointsEach({ kind: 'js', points: 10, cases: [1, 2, 3] })).toBe(3.33);
    expect(pointsEach({ kind: 'glsl', points: 10, scenes: [1, 2, 3, 4] })).toBe(2.5);
  });

  it('finds a shader in shaders/ and a JS module where the lab keeps it', () => {
    expect(labPath('glsl', 'phong.frag')).toBe('shaders/phong.frag');
    expect(labPath('js', 'normals.js')).toBe('src/mesh/normals.js');
    expect(labPath('js', 'camera.js')).toBe('src/camera/camera.js');
  });
});
