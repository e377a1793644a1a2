// The exercises as a student meets them: each solution scores full marks, each starter does
// not, each known mistake (a variant of the solution, and the lab's pitfall programs turned
// into a student's file) scores below full on at least one scene and is named, and a syntax
// error scores 0 with the compiler's message at the student's own line. The references the
// grader draws with the lab's program are held against the JS reference renderer.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdirSync, mkdtempSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadExercises } from '../../src/grade/batch/exercise-files.js';
import { gradedFiles } from '../../src/grade/core/exercise.js';
import { regionBody, replaceRegion } from '../../src/grade/core/regions.js';
import { createGrader } from '../../src/grade/batch/batch.js';
import { gradeImages } from '../../src/grade/core/grade-images.js';
import { referenceImage } from '../../src/reference/reference.js';
import { loadMesh } from '../../src/mesh/load.js';
import { withNormals } from '../../src/mesh/prepare.js';
import { scoreTableMarkdown } from '../../src/grade/core/grade.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const lab = (f) => readFileSync(path.join(root, 'shaders', f), 'utf8');
const exercises = await loadExercises();
const byId = new Map(exercises.map((e) => [e.id, e]));
const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-exercises-'));

function folder(name, files) {
  const dir = path.join(tmp, name);
  mkdirSync(dir, { recursive: true });
  for (const [f, t] of Object.entries(files)) writeFileSync(path.join(dir, f), t);
  return { name, path: dir };
}

// The lab's pitfall programs, made into the file a student would hand in: the switch forced on
// in the lab's own file, or (where the renderer sets the pitfall on the CPU, or it needs the
// lab's vertex stage) the one line the pitfall changes.
function forced(text, from, to) {
  if (!text.includes(from)) throw new Error(`the lab's shader no longer contains ${JSON.stringify(from)}: update this test's pitfall file`);
  return text.replace(from, to);
}
const PITFALL_FILES = [
  { exercise: 'diffuse', pitfall: 'noMax', files: { 'phong-reflection.glsl': forced(lab('phong-reflection.glsl'), '#if PITFALL_NO_MAX', '#if 1') } },
  { exercise: 'specular', pitfall: 'noSpecularGuard', files: { 'phong-reflection.glsl': forced(lab('phong-reflection.glsl'), '#if PITFALL_NO_GUARD', '#if 1') } },
  { exercise: 'normal-matrix', pitfall: 'modelMatrixNormals', files: { 'phong.vert': forced(lab('phong.vert'), 'v_normal = u_normalMatrix * a_normal;', 'v_normal = mat3(u_modelView) * a_normal;') } },
  { exercise: 'gouraud', pitfall: 'modelMatrixNormals', files: { 'gouraud.vert': forced(lab('gouraud.vert'), 'normalize(u_normalMatrix * a_normal)', 'normalize(mat3(u_modelView) * a_normal)') } },
  { exercise: 'phong', pitfall: 'noRenormalize', files: { 'phong.frag': forced(lab('phong.frag'), 'vec3 n = normalize(v_normal);', 'vec3 n = v_normal;') } },
];

// A syntax error on a known line of the student's file: inside the code every scene compiles
// (code the lab's switches leave out, such as the specular term of a scene without one, is
// never compiled, so an error there cannot be seen).
const diffuseSolution = byId.get('diffuse').solution['phong-reflection.glsl'];
const SYNTAX_LINE = diffuseSolution.split('\n').findIndex((l) => l.includes('vec3 Rd = m.kd * Id * max(')) + 1;
function withSyntaxError(text) {
  const lines = text.split('\n');
  lines.splice(SYNTAX_LINE - 1, 0, 'float broken = ;');
  return lines.join('\n');
}

const subs = [];
for (const ex of exercises) {
  subs.push({ ...folder(`${ex.id}--solution`, ex.solution), ex: ex.id, kind: 'solution' });
  subs.push({ ...folder(`${ex.id}--starter`, ex.starter), ex: ex.id, kind: 'starter' });
  // What the grader draws for a student: the other exercises' regions put back as the lab has them.
  subs.push({ ...folder(`${ex.id}--starter-graded`, gradedFiles(ex, ex.starter).files), ex: ex.id, kind: 'starter-graded' });
  // A student who writes the lab's answer into their starter, every other region left stubbed.
  const answered = Object.fromEntries(ex.files.map((f) => [f, replaceRegion(ex.starter[f], ex.region, regionBody(ex.solution[f], ex.region))]));
  subs.push({ ...folder(`${ex.id}--answered`, gradedFiles(ex, answered).files), ex: ex.id, kind: 'answered' });
  for (const m of ex.mistakes) if (m.variant) subs.push({ ...folder(`${ex.id}--${m.id}`, m.files), ex: ex.id, kind: 'mistake', mistake: m });
}
for (const p of PITFALL_FILES) {
  const m = byId.get(p.exercise).mistakes.find((x) => x.pitfall === p.pitfall);
  subs.push({ ...folder(`${p.exercise}--pitfall-${p.pitfall}`, p.files), ex: p.exercise, kind: 'pitfall', mistake: m });
}
subs.push({ ...folder('diffuse--syntax', { 'phong-reflection.glsl': withSyntaxError(diffuseSolution) }), ex: 'diffuse', kind: 'syntax' });

let grader;
const results = new Map();
beforeAll(async () => {
  grader = await createGrader({ exercises });
  const graded = await grader.grade(subs);
  graded.forEach((g, k) => results.set(subs[k].name, g));
}, 600_000);
afterAll(() => grader?.close());

const exerciseOf = (sub) => results.get(sub.name).exercises.find((e) => e.id === sub.ex);

describe('every exercise', () => {
  it('there are at least 10, in lecture order, each graded on 2 to 4 scenes or cases', () => {
    expect(exercises.length).toBeGreaterThanOrEqual(10);
    expect(exercises.map((e) => e.id).slice(0, 9)).toEqual(['diffuse', 'specular', 'attenuation', 'gouraud', 'phong', 'normal-matrix', 'blinn-phong', 'spot', 'directional']);
    for (const e of exercises) {
      const n = e.kind === 'glsl' ? e.scenes.length : e.cases.length;
      expect(n, e.id).toBeGreaterThanOrEqual(2);
      expect(n, e.id).toBeLessThanOrEqual(4);
    }
  });

  for (const ex of exercises) {
    it(`${ex.id}: the solution scores full marks; the untouched starter 0 on every scene, not written yet, naming no mistake`, () => {
      const sol = exerciseOf(subs.find((s) => s.ex === ex.id && s.kind === 'solution'));
      expect(sol.score, sol.tests.map((t) => t.verdict.message).join('\n')).toBe(sol.max);
      const start = exerciseOf(subs.find((s) => s.ex === ex.id && s.kind === 'starter'));
      // As handed out (every region of the file stubbed): not written yet, 0 on every scene,
      // no mistake named; and it still compiles and draws (or runs).
      for (const t of start.tests) {
        expect(t.score, `${t.name}: ${t.verdict.message}`).toBe(0);
        expect(t.pass).toBe(false);
        expect(t.verdict.reason).toBe('unwritten');
        expect(t.verdict.diagnosis).toBeNull();
        expect(t.verdict.message).toMatch(new RegExp(`^Not written yet: the region "${ex.id}" is still the starter's`));
        expect(t.verdict.message).not.toMatch(/known mistake/);
        // Nor does its hint point at a mistake or a place: nothing is written there yet.
        const linked = ex.hints.filter((_, k) => ex.hintFor?.[k]?.mistakes || ex.hintFor?.[k]?.where);
        expect(linked, `${t.name}: ${t.verdict.hint}`).not.toContain(t.verdict.hint);
        // It is the exercise's hint for a region not written yet: where to start.
        expect(t.verdict.hint, t.name).toBe(ex.hints.find((_, k) => ex.hintFor?.[k]?.unwritten));
        if (ex.kind === 'glsl') expect(t.image, t.verdict.message).toBeTruthy();
      }
    });

    it(`${ex.id}: the starter as the grader draws it compiles, draws (or runs) and scores 0; the answer written into it scores full`, () => {
      const start = exerciseOf(subs.find((s) => s.ex === ex.id && s.kind === 'starter-graded'));
      for (const t of start.tests) {
        if (ex.kind === 'glsl') expect(t.image, t.verdict.message).toBeTruthy();
        expect(t.score, `${t.name}: ${t.verdict.message}`).toBe(0);
        expect(t.verdict.diagnosis).toBeNull();
      }
      const answered = exerciseOf(subs.find((s) => s.ex === ex.id && s.kind === 'answered'));
      expect(answered.score, answered.tests.map((t) => t.verdict.message).join('\n')).toBe(answered.max);
    });
  }

  it('the starter fails every scene (case) but the few that need nothing from the region, and each exercise has one it fails', () => {
    const passed = [];
    for (const ex of exercises) {
      const { starterPasses } = grader.references.get(ex.id);
      expect(starterPasses.some((p) => !p), ex.id).toBe(true);
      starterPasses.forEach((p, k) => { if (p) passed.push(`${ex.id} / ${ex.kind === 'glsl' ? ex.scenes[k].name : ex.cases[k].name}`); });
    }
    // Listed in docs/exercises.md "The grading rule": Rs = 0 is right where the light is behind.
    expect(passed).toEqual(['specular / light behind the sphere']);
  });
});

// Mistakes that draw what a blank answer draws (the starter's picture, or the region at 0)
// wherever they show: no picture can tell them from any other answer that gives nothing, so
// they are never named (docs/exercises.md says so, and which).
const UNNAMED = ['specular/reflectSign', 'spot/axisReversed'];

describe('known mistakes are scored below full and named', () => {
  for (const sub of subs.filter((s) => s.kind === 'mistake' || s.kind === 'pitfall')) {
    it(`${sub.ex}: ${sub.kind === 'pitfall' ? `the lab's pitfall program ${sub.mistake.pitfall} as a student's file` : sub.mistake.id}${UNNAMED.includes(`${sub.ex}/${sub.mistake.id}`) ? ' (not named: a blank answer draws it)' : ''}`, () => {
      const e = exerciseOf(sub);
      const failing = e.tests.filter((t) => !t.pass);
      expect(failing.length, `every scene passed: ${sub.name}`).toBeGreaterThan(0);
      expect(e.score).toBeLessThan(e.max);
      if (UNNAMED.includes(`${sub.ex}/${sub.mistake.id}`)) {
        for (const t of e.tests) expect(t.verdict.diagnosis, t.verdict.message).toBeNull();
        return;
      }
      const named = failing.filter((t) => t.verdict.diagnosis?.name === sub.mistake.name);
      expect(named.length, failing.map((t) => t.verdict.message).join('\n')).toBeGreaterThan(0);
      expect(named[0].verdict.message).toContain(sub.mistake.name);
      if (sub.mistake.slide) expect(named[0].verdict.message).toContain(sub.mistake.slide);
    });
  }

  it('exactly the UNNAMED mistakes draw a blank answer\'s picture on every scene where they show', () => {
    const blankLike = [];
    for (const ex of exercises) {
      const ref = grader.references.get(ex.id);
      for (const m of ref.mistakes) {
        const shows = ref.cases ? ref.cases.map((_, k) => !ref.invisible[k].includes(m.id)) : ex.scenes.map((_, k) => !ref.invisible[k].includes(m.id));
        if (shows.every((s, k) => !s || ref.likeStarter[k].includes(m.id))) blankLike.push(`${ex.id}/${m.id}`);
      }
    }
    expect(blankLike).toEqual(UNNAMED);
  });

  it('every mistake of every GLSL exercise shows on at least one of its scenes (its picture differs from the reference)', () => {
    for (const ex of exercises.filter((e) => e.kind === 'glsl')) {
      const ref = grader.references.get(ex.id);
      for (const m of ref.mistakes) {
        const shows = ex.scenes.some((s, k) => !gradeImages(m.images[k], ref.images[k], [], { tolerance: ex.tolerance }).pass);
        expect(shows, `${ex.id}: ${m.id}`).toBe(true);
      }
    }
  });
});

describe('a syntax error', () => {
  it("scores 0 on every scene, with the compiler's message at the student's own line", () => {
    const e = exerciseOf(subs.find((s) => s.kind === 'syntax'));
    expect(e.score).toBe(0);
    for (const t of e.tests) {
      expect(t.verdict.reason).toBe('compile');
      expect(t.verdict.message).toMatch(new RegExp(`phong-reflection\\.glsl:${SYNTAX_LINE}: error: .*(syntax error|unexpected)`, 'i'));
      expect(t.verdict.message).not.toMatch(/@@\d/); // the line tags are the grader's, never shown
    }
  });
});

describe("the grader's references", () => {
  // The references are the lab's own program drawn by the GPU; the JS reference renderer
  // emulates the same pipeline in float64. They must agree: an independent check of the
  // pictures every submission is held against.
  it('agree with the JS reference renderer within 3/255 on all but a few pixels', async () => {
    for (const ex of exercises.filter((e) => e.kind === 'glsl')) {
      const ref = grader.references.get(ex.id);
      for (const [k, s] of ex.scenes.entries()) {
        const mesh = withNormals(await loadMesh(s.scene.mesh), s.scene.normals);
        const mode = s.scene.shading === 'phong' && s.scene.material.specular === 'blinn-phong' ? 'blinn-phong' : s.scene.shading;
        const js = referenceImage(s.scene, mesh, { width: s.width, height: s.height, mode });
        const v = gradeImages(ref.images[k], js, [], { tolerance: { pixel: 3, interior: 0.01, silhouette: 0.2 } });
        expect(v.pass, `${ex.id} / ${s.name}: ${v.message}`).toBe(true);
      }
    }
  });
});

describe('the score table (npm run grade -- --table)', () => {
  const docs = readFileSync(path.join(root, 'docs', 'exercises.md'), 'utf8');
  const between = (a, b) => { const i = docs.indexOf(a), j = docs.indexOf(b); return i >= 0 && j > i ? docs.slice(i + a.length, j) : ''; };
  let rows;
  beforeAll(async () => { rows = await grader.table(); }, 600_000);

  it('each listed mistake scores below full, and above the untouched starter unless the docs say why it is worth no more', () => {
    // "- `exercise/mistake`: why" lines in docs/exercises.md's list of such mistakes.
    const listed = [...between('<!-- worth-nothing -->', '<!-- /worth-nothing -->').matchAll(/^- `([a-z-]+\/[A-Za-z]+)`: \S/gm)].map((m) => m[1]);
    const atMost = [];
    for (const r of rows) {
      expect(r.starter, r.id).toBe(0);
      expect(r.solution, r.id).toBe(r.max);
      for (const m of r.mistakes) {
        expect(m.score, `${r.id}/${m.id}`).toBeLessThan(r.max);
        if (m.score <= r.starter) atMost.push(`${r.id}/${m.id}`);
      }
    }
    expect(listed.sort()).toEqual(atMost.sort());
  });

  it('docs/exercises.md holds the table as the command prints it', () => {
    expect(between('<!-- score-table -->\n', '<!-- /score-table -->')).toBe(scoreTableMarkdown(rows));
  });
});
