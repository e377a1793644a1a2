// The pure grading core (src/grade): what the batch grader and, later, the page both call.
// Synthetic pictures and numbers, each with a known answer.
import { describe, it, expect } from 'vitest';
import { gradeImages, depthInside, differenceImage, invisibleMistakes } from '../../../src/grade/core/grade-images.js';
import { nameMistakes } from '../../../src/grade/core/diagnosis.js';
import { gradeValues } from '../../../src/grade/core/grade-values.js';
import { findRegions, regionBody, replaceRegion } from '../../../src/grade/core/regions.js';
import { tagFiles, untag, explainLog, prepareShaderFile } from '../../../src/grade/core/glsl-text.js';
import { readExercise } from '../../../src/grade/core/exercise.js';
import { caseCalls, seeded } from '../../../src/grade/core/js-cases.js';
import { gradesCsv, gradescopeResults } from '../../../src/grade/core/gradescope.js';
import { entryOf, totalOf, hintOf, blankFiles, glslTests } from '../../../src/grade/core/grade.js';

const W = 32, H = 32;
const BG = [20, 30, 60];
// A disc of radius 12 with brightness f(x, y) in 0..255 (grey), on the background.
function disc(f, { radius = 12 } = {}) {
  const data = new Uint8Array(W * H * 4), coverage = new Uint8Array(W * H);
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      const k = y * W + x, o = k * 4;
      const inside = (x - 15.5) ** 2 + (y - 15.5) ** 2 < radius * radius;
      const v = inside ? Math.max(0, Math.min(255, Math.round(f(x, y)))) : null;
      data[o] = inside ? v : BG[0]; data[o + 1] = inside ? v : BG[1]; data[o + 2] = inside ? v : BG[2]; data[o + 3] = 255;
      coverage[k] = inside ? 1 : 0;
    }
  }
  return { width: W, height: H, data, coverage, background: BG };
}
const plain = ({ width, height, data }) => ({ width, height, data }); // as the GPU gives it: no coverage
const shade = (x) => 100 + 4 * x;

describe('gradeImages', () => {
  const ref = disc(shade);
  it('passes a picture equal to the reference, and one off by the tolerance', () => {
    expect(gradeImages(plain(ref), ref).pass).toBe(true);
    const near = gradeImages(plain(disc((x, y) => shade(x, y) + 3)), ref, [], { tolerance: { pixel: 3 } });
    expect(near.pass).toBe(true);
    expect(near.score).toBe(1);
  });

  it('fails one a level beyond it everywhere, saying where, by how much and which way', () => {
    // neighbourhood 0: on this slope of 4 levels a pixel, 3 + half a pixel's 2 levels would allow +4 (see below).
    const v = gradeImages(plain(disc((x) => shade(x) + 4)), ref, [], { tolerance: { pixel: 3, neighbourhood: 0 } });
    expect(v.pass).toBe(false);
    expect(v.score).toBeLessThan(0.05);
    expect(v.message).toMatch(/Wrong on 100% of the surface/);
    expect(v.message).toMatch(/too bright by up to 4\/255/);
    expect(v.where.region).toBe('interior');
  });

  it('tells an error on the rim from one in the interior', () => {
    const rim = gradeImages(plain(disc((x, y) => shade(x) - (Math.hypot(x - 15.5, y - 15.5) > 10 ? 60 : 0))), ref);
    expect(['rim', 'silhouette']).toContain(rim.where.region);
    expect(rim.message).toMatch(/silhouette/);
    expect(rim.message).toMatch(/too dark/);
    const middle = gradeImages(plain(disc((x, y) => shade(x) - (Math.hypot(x - 15.5, y - 15.5) < 5 ? 60 : 0))), ref);
    expect(middle.where.region).toBe('interior');
    expect(middle.score).toBeGreaterThan(0.5); // partial credit: most of the surface is right
    expect(middle.score).toBeLessThan(1);
  });

  it('scores NaN output 0, naming the first bad pixel', () => {
    const v = gradeImages({ ...plain(ref), nonFinite: 7, firstNonFinite: [3, 4] }, ref);
    expect(v.score).toBe(0);
    expect(v.reason).toBe('non-finite');
    expect(v.message).toMatch(/NaN or infinite at 7 pixels \(the first at x = 3, y = 4/);
  });

  it('sees a surface left undrawn (discard), even where the reference is as dark as the background', () => {
    const blank = { width: W, height: H, data: disc(() => 0, { radius: 0 }).data };
    const v = gradeImages(blank, disc(() => 0));
    expect(v.pass).toBe(false);
    expect(v.score).toBe(0);
    expect(v.message).toMatch(/leaves 100% of the surface undrawn/);
  });

  it('names the mistake whose picture it matches, and only one that explains the error', () => {
    const mistakes = [
      { id: 'dark', name: 'too dark by 40', slide: 'Slide A', image: plain(disc((x) => shade(x) - 40)) },
      { id: 'bright', name: 'too bright by 40', slide: 'Slide B', image: plain(disc((x) => shade(x) + 40)) },
    ];
    const v = gradeImages(plain(disc((x) => shade(x) - 41)), ref, mistakes);
    expect(v.diagnosis?.id).toBe('dark');
    expect(v.message).toMatch(/^Looks like a known mistake: too dark by 40\. Lecture: Slide A\./);
    const none = gradeImages(plain(disc((x) => shade(x) - 90)), ref, mistakes);
    expect(none.diagnosis).toBeNull();
  });

  it('a mistake that shows on a scene the student passes is ruled out on every scene', () => {
    const m = (img) => [{ id: 'dark', name: 'dark', image: plain(img) }];
    const scene1 = gradeImages(plain(disc((x) => shade(x) - 40)), ref, m(disc((x) => shade(x) - 40)));
    const scene2 = gradeImages(plain(ref), ref, m(disc((x) => shade(x) - 40)));
    // On scene 2 the mistake shows (its picture fails) but the student passes: not that mistake.
    const named = nameMistakes([scene1, scene2], [[], invisibleMistakes(ref, [{ id: 'dark', image: plain(disc((x) => shade(x) - 40)) }])]);
    expect(scene1.diagnosis?.id).toBe('dark');
    expect(named[0].diagnosis).toBeNull();
    // Where the mistake does not show on scene 2, it stays named.
    const kept = nameMistakes([scene1, scene2], [[], ['dark']]);
    expect(kept[0].diagnosis?.id).toBe('dark');
  });

  it('depthInside measures how deep a pixel is in the surface', () => {
    const d = depthInside(ref.coverage, W, H);
    expect(d[0]).toBe(0);
    expect(d[16 * W + 16]).toBeGreaterThan(10);
    expect(d[16 * W + 16]).toBeLessThan(13);
  });

  it('the difference map is black where right and bright where wrong', () => {
    const img = differenceImage(plain(disc((x, y) => shade(x) + (x > 16 ? 80 : 0))), ref);
    expect(img.data[(16 * W + 10) * 4]).toBe(24); // right: the faint surface grey
    expect(img.data[(16 * W + 20) * 4]).toBe(255); // 80 levels off, past the 64 of white
  });
});

describe('gradeValues', () => {
  const ref = { values: [0, 0, 1, 1, 0, 0] };
  it('passes equal numbers within abs + rel, fails and names the first wrong item', () => {
    expect(gradeValues({ values: [0, 0, 1 + 1e-6, 1, 0, 0] }, ref, [], { item: 3 }).pass).toBe(true);
    const v = gradeValues({ values: [0, 0, 1, 0, 1, 0] }, ref, [], { item: 3, label: (k) => `normal ${k}` });
    expect(v.pass).toBe(false);
    expect(v.score).toBe(0.5);
    expect(v.message).toMatch(/1 of 2 wrong \(normal 1\); normal 1: got \(0, 1, 0\), expected \(1, 0, 0\)/);
  });
  it('never takes NaN for a number, and says what came back when it is not a list', () => {
    expect(gradeValues({ values: [NaN, 0, 1, 1, 0, 0] }, ref, [], { item: 3 }).message).toMatch(/1 number is NaN/);
    expect(gradeValues({ type: 'a Promise' }, ref, [], { item: 3 }).message).toMatch(/returned a Promise; expected 6 numbers/);
    expect(gradeValues({ values: [1] }, ref, [], { item: 3 }).reason).toBe('length');
  });
  it('a case whose answer is an Error passes a throw, and fails a number or a refusal', () => {
    expect(gradeValues({ error: 'RangeError: no' }, { throws: true }).pass).toBe(true);
    expect(gradeValues({ values: [NaN] }, { throws: true }).pass).toBe(false);
    expect(gradeValues({ error: 'denied', code: 'ERR_ACCESS_DENIED' }, { throws: true }).reason).toBe('refused');
    expect(gradeValues({ error: 'x', harness: true, code: 'timeout' }, { throws: true }).reason).toBe('timeout');
  });
});

describe('regions', () => {
  const text = 'a\n  // ---- YOUR CODE (x): do it ----\n  old\n  // ---- END OF YOUR CODE (x) ----\nb\n// ---- YOUR CODE (y) ----\nkeep\n// ---- END OF YOUR CODE (y) ----\n';
  it('finds, reads and replaces a region, keeping its markers', () => {
    expect(findRegions(text).map((r) => r.id)).toEqual(['x', 'y']);
    expect(regionBody(text, 'x')).toBe('  old');
    const t = replaceRegion(text, 'x', '  new\n  lines');
    expect(regionBody(t, 'x')).toBe('  new\n  lines');
    expect(regionBody(t, 'y')).toBe('keep');
  });
  it('names a broken marker', () => {
    expect(() => findRegions('// ---- YOUR CODE (x) ----\n', 'f.glsl')).toThrow(/f\.glsl:1: region "x" has no "END OF YOUR CODE \(x\)" line/);
    expect(() => findRegions('// ---- END OF YOUR CODE (x) ----\n', 'f.glsl')).toThrow(/without its "YOUR CODE \(x\)" line/);
  });
});

describe('GLSL before and after the compiler', () => {
  it("maps a compiler line back to the student's file and line through the pasted program", () => {
    const { files, names } = tagFiles({ 'a.glsl': 'float f() {\n  return 1.0;\n}', 'main.frag': '#include "a.glsl"\nvoid main() {\n  oops;\n}' });
    const pasted = `#define X 1\n${files['a.glsl']}\n${files['main.frag'].split('\n').slice(1).join('\n')}`;
    const line = pasted.split('\n').findIndex((l) => l.includes('oops')) + 1;
    const [m] = explainLog(`ERROR: 0:${line + 1}: 'oops' : undeclared identifier \n`, pasted, names, 1);
    expect(m).toEqual({ severity: 'error', file: 'main.frag', line: 3, message: "'oops' : undeclared identifier" });
    expect(untag(pasted)).not.toMatch(/@@/);
  });
  it("says where a missing ';' is, when the compiler names the next token on a later line", () => {
    const { files, names } = tagFiles({ 'a.glsl': 'vec3 f(vec3 x) {\n  vec3 Rd = x\n#if A\n  Rd = 2.0 * x;\n#endif\n\n  return Rd;\n}' });
    // The preprocessor has taken the #if block out, its lines kept: the next token is line 7's.
    const source = files['a.glsl'].split('\n').map((l, k) => (k >= 2 && k <= 4 ? '' : l)).join('\n');
    const [m] = explainLog("ERROR: 0:7: 'return' : syntax error", source, names);
    expect(m).toMatchObject({ file: 'a.glsl', line: 2 });
    expect(m.message).toBe("'return' : syntax error, at line 7: is a ';' missing at the end of line 2? The compiler names the token after it.");
    // A line that ends as a statement does: the message as the compiler gave it.
    const fine = tagFiles({ 'a.glsl': 'vec3 f(vec3 x) {\n  vec3 Rd = x;\n  retrun Rd;\n}' });
    expect(explainLog("ERROR: 0:3: 'Rd' : syntax error", fine.files['a.glsl'], fine.names)[0]).toEqual({ severity: 'error', file: 'a.glsl', line: 3, message: "'Rd' : syntax error" });
  });
  it('says that GLSL ES turns no int into a float, where a call or an operator refuses one', () => {
    const { files, names } = tagFiles({ 'a.glsl': 'float f(float c, float u[2]) {\n  float x = max(c, 0) * u[1];\n  return x;\n}' });
    const [m] = explainLog("ERROR: 0:2: 'max' : no matching overloaded function found", files['a.glsl'], names);
    expect(m).toMatchObject({ file: 'a.glsl', line: 2 });
    expect(m.message).toBe("'max' : no matching overloaded function found. GLSL ES 1.00 turns no int into a float: write 0.0, not 0.");
    const ok = tagFiles({ 'a.glsl': 'float f(float u[2]) {\n  return max(u[1], 1.0, 2.0);\n}' });
    expect(explainLog("ERROR: 0:2: 'max' : no matching overloaded function found", ok.files['a.glsl'], ok.names)[0].message).toBe("'max' : no matching overloaded function found");
  });
  it('refuses what needs no compiler to refuse', () => {
    expect(prepareShaderFile('a.frag', 'x'.repeat(70_000))?.reason).toMatch(/70,000 bytes; a shader file may have at most 65,536/);
    expect(prepareShaderFile('a.glsl', 'ok\n#extension GL_OES_standard_derivatives : enable\n')).toMatchObject({ line: 2 });
    expect(prepareShaderFile('a.glsl', '// #extension in a comment is fine\nfloat f;\n')).toEqual({ code: '\nfloat f;\n' });
    expect(prepareShaderFile('a.frag', 'void main() { }', { stage: 'fragment' })?.reason).toMatch(/never writes gl_FragColor/);
    expect(prepareShaderFile('a.vert', 'void mian() { gl_Position = vec4(0.0); }', { stage: 'vertex' })?.reason).toMatch(/no void main/);
    expect(prepareShaderFile('a.glsl', 'float\u0000f;')?.reason).toMatch(/control character \(code 0\)/);
  });
});

describe('exercise.json and its cases', () => {
  const base = { title: 't', lecture: 'l', task: 'x', kind: 'js', files: ['normals.js'], function: { name: 'faceNormals', args: 'mesh', item: 3 }, cases: [{ name: 'c', generate: 'triangles', seed: 1 }] };
  it('reads a good one and names the field of a bad one', () => {
    expect(readExercise(base, { id: 'ok' }).points).toBe(10);
    expect(() => readExercise({ ...base, tolerence: {} }, { id: 'ok' })).toThrow(/tolerence: unknown key \(did you mean "tolerance"\?\)/);
    expect(() => readExercise({ ...base, files: ['../x.js'] }, { id: 'ok' })).toThrow(/files\[0\]: "..\/x.js" is not a plain file name/);
    expect(() => readExercise({ ...base, mistakes: [{ id: 'm', name: 'n', pitfall: 'noMax' }] }, { id: 'ok' })).toThrow(/pitfall programs exist for GLSL exercises only/);
    expect(() => readExercise({ ...base, kind: 'glsl', files: ['a.glsl'], scenes: [{ name: 's', scene: { lights: 3 } }] }, { id: 'ok' })).toThrow(/scenes\[0\]\.scene: lights: expected an array/);
  });
  it('makes the same cases from the same seed, and different ones from another', () => {
    const a = caseCalls({ name: 'x', generate: 'bumpy', seed: 3 }).calls[0][0];
    expect(Array.from(caseCalls({ name: 'x', generate: 'bumpy', seed: 3 }).calls[0][0])).toEqual(Array.from(a));
    expect(Array.from(caseCalls({ name: 'x', generate: 'bumpy', seed: 4 }).calls[0][0])).not.toEqual(Array.from(a));
    expect(seeded(1)()).toBe(seeded(1)());
  });
});

describe('grades.csv', () => {
  it('quotes what needs quoting and keeps a name from becoming a formula', () => {
    const csv = gradesCsv([{ name: '=cmd|"x"', exercises: [{ id: 'a', score: 1, max: 2 }] }], [{ id: 'a' }]);
    expect(csv).toBe('submission,a,total,max\n"\'=cmd|""x""",1,1,2\n');
  });
});

// The grading rule's edges, each pinned so that a change to it fails here.
describe('the grading rule, pinned', () => {
  const flat = (v) => disc(() => v);
  const ZERO = { pixel: 0, interior: 0, silhouette: 0, neighbourhood: 0, match: { pixel: 0, fraction: 0, unexplained: 0 } };
  // The covered pixels of the disc, in scan order.
  const covered = [];
  for (let k = 0; k < W * H; k++) if (flat(0).coverage[k]) covered.push(k);
  const setPixels = (img, ks, v) => { const out = { ...img, data: img.data.slice() }; for (const k of ks) out.data.fill(v, k * 4, k * 4 + 3); return out; };

  it('a perfect picture passes with every tolerance at 0', () => {
    const r = disc(shade);
    const v = gradeImages(plain(r), r, [], { tolerance: ZERO });
    expect(v.pass).toBe(true);
    expect(v.score).toBe(1);
    expect(gradeImages(plain(setPixels(r, [covered[100]], 0)), r, [], { tolerance: ZERO }).pass).toBe(false);
  });

  it('a value the reference takes half a pixel away is right (neighbourhood 1), not with neighbourhood 0', () => {
    const r = disc(shade); // 4 levels a pixel along x
    const shifted = plain(disc((x) => shade(x + 0.5))); // 2 levels off, what a half-pixel shift gives
    // A whole pixel's shift (4 levels) is more than half a pixel and the 1 level allowed.
    expect(gradeImages(plain(disc((x) => shade(x + 1))), r, [], { tolerance: { pixel: 1 } }).measures.interior.wrong).toBeGreaterThan(300);
    // (The outline's last pixel of each row has no neighbour as bright: the silhouette is not counted here.)
    expect(gradeImages(shifted, r, [], { tolerance: { pixel: 1 } }).measures.interior.wrong).toBe(0);
    expect(gradeImages(shifted, r, [], { tolerance: { pixel: 1, neighbourhood: 0 } }).measures.interior.wrong).toBeGreaterThan(300);
    // On a flat surface there is no such value: 4 levels off is wrong either way.
    expect(gradeImages(plain(flat(104)), flat(100), [], { tolerance: { pixel: 3 } }).pass).toBe(false);
  });

  it('partial credit is the progress from the starter, floored to hundredths: (gained - broken) / starter wrong', () => {
    const r = flat(100);
    // The starter is wrong on the first 300 covered pixels; the student gets 205 of them right
    // and breaks 5 the starter had right: (205 - 5) / 300 = 0.6666…, floored 0.66 (rounded: 0.67).
    const starter = setPixels(r, covered.slice(0, 300), 200);
    const student = setPixels(setPixels(r, covered.slice(205, 300), 200), covered.slice(300, 305), 0);
    const v = gradeImages(plain(student), r, [], { starter });
    expect(v.measures.progress).toEqual({ starterWrong: 300, gained: 205, broken: 5 });
    expect(v.score).toBe(0.66);
    // Exactly 29 hundredths stays 0.29 (Math.floor(0.29 * 100) is 28).
    const s29 = setPixels(r, covered.slice(29, 100), 200);
    expect(gradeImages(plain(s29), r, [], { starter: setPixels(r, covered.slice(0, 100), 200) }).score).toBe(0.29);
    // The untouched starter: 0, and said to be the starter's picture.
    const same = gradeImages(plain(starter), r, [], { starter });
    expect(same.score).toBe(0);
    expect(same.asStarter).toBe(true);
    // Breaking more than it gains is 0, never negative.
    expect(gradeImages(plain(setPixels(r, covered.slice(0, 400), 200)), r, [], { starter }).score).toBe(0);
  });

  it('a mistake explains the error only while at most a tenth of the wrong pixels are left unexplained', () => {
    const r = flat(100);
    const student = setPixels(r, covered.slice(0, 20), 60); // 20 wrong pixels
    const mistakeFor = (unexplained) => [{ id: 'm', name: 'the mistake', image: plain(setPixels(r, covered.slice(unexplained, 20), 60)) }];
    expect(gradeImages(plain(student), r, mistakeFor(2)).diagnosis?.id).toBe('m'); // 2 of 20: at the limit
    expect(gradeImages(plain(student), r, mistakeFor(3)).diagnosis).toBeNull(); // 3 of 20: just over it
  });

  it('JS partial credit: of the items the starter gets wrong, the share right, less those broken', () => {
    const want = { values: [1, 0, 0, 0, 1, 0, 0, 0, 1] };
    const starter = { values: [1, 0, 0, 0, 0, 0, 0, 0, 0] }; // item 0 right, items 1 and 2 wrong
    expect(gradeValues({ values: [1, 0, 0, 0, 1, 0, 0, 0, 0] }, want, [], { item: 3, starter }).score).toBe(0.5);
    expect(gradeValues({ values: [0, 0, 0, 0, 1, 0, 0, 0, 0] }, want, [], { item: 3, starter }).score).toBe(0); // 1 gained, 1 broken
    const same = gradeValues(starter, want, [], { item: 3, starter });
    expect(same.score).toBe(0);
    expect(same.asStarter).toBe(true);
  });

  it('totals round the sum of exact points: 0.1 + 0.2 is 0.3, and three thirds of 10 are 10', () => {
    const ex = { id: 'x', kind: 'glsl', points: 10, scenes: [{ name: 'a' }, { name: 'b' }, { name: 'c' }] };
    const tests = ex.scenes.map((s) => entryOf(ex, s.name, { pass: true, score: 1 }));
    expect(tests.map((t) => t.score)).toEqual([3.33, 3.33, 3.33]);
    expect(totalOf(tests).score).toBe(10);
    const sub = (parts) => ({ name: 's', exercises: parts.map(([id, e]) => ({ id, score: e, exact: e, max: 1, exactMax: 1, tests: [{ name: 'a', score: e, max: 1, pass: false, verdict: { message: '' } }] })) });
    const results = gradescopeResults([sub([['a', 0.1], ['b', 0.2]])]);
    expect(results.score).toBe(0.3);
    expect(results.output).toMatch(/^0\.3 of 2 points/);
    expect(gradesCsv([sub([['a', 0.1], ['b', 0.2]])], [{ id: 'a' }, { id: 'b' }]).split('\n')[1]).toBe('s,0.1,0.2,0.3,2');
    const thirds = { name: 't', exercises: [{ id: 'x', ...totalOf(tests), tests }] };
    expect(gradescopeResults([thirds]).score).toBe(10);
  });
});

describe('the hint a failing verdict gets', () => {
  const base = { title: 't', lecture: 'l', task: 'x', kind: 'js', files: ['normals.js'], function: { name: 'faceNormals', args: 'mesh', item: 3 }, cases: [{ name: 'c', generate: 'triangles', seed: 1 }], mistakes: [{ id: 'flip', name: 'flipped', variant: { 'normals.js': 'mistakes/flip.js' } }] };
  const ex = readExercise({ ...base, hints: ['plain', { text: 'about flip', mistakes: ['flip'] }, { text: 'at the rim', where: ['rim'] }, { text: 'start here', unwritten: true }, { text: 'gives nothing', blank: true }] }, { id: 'h' });
  const failing = (extra) => ({ pass: false, score: 0, reason: 'differs', diagnosis: null, ...extra });
  it('is chosen by what is wrong: the nearest mistake, where, an unwritten region or a blank answer, else the plain one', () => {
    expect(ex.hints).toEqual(['plain', 'about flip', 'at the rim', 'start here', 'gives nothing']);
    expect(hintOf(ex, failing({ nearest: { id: 'flip' } }))).toBe('about flip');
    expect(hintOf(ex, failing({ where: { region: 'rim' } }))).toBe('at the rim');
    expect(hintOf(ex, failing({ reason: 'unwritten', asStarter: true }))).toBe('start here');
    expect(hintOf(ex, failing({ asStarter: false, asBlank: true, nearest: { id: 'flip' } }))).toBe('gives nothing');
    expect(hintOf(ex, failing({ asStarter: false, asBlank: false, nearest: { id: 'flip' } }))).toBe('about flip');
    expect(hintOf(ex, failing({ where: { region: 'interior' } }))).toBe('plain');
    // None where the verdict names the mistake (its explanation is there), passes, or did not run.
    expect(hintOf(ex, failing({ diagnosis: { id: 'flip' } }))).toBeNull();
    expect(hintOf(ex, { pass: true, score: 1 })).toBeNull();
    expect(hintOf(ex, failing({ reason: 'compile' }))).toBeNull();
  });
  it("exercise.json's hints name their links' problems", () => {
    expect(() => readExercise({ ...base, hints: [{ text: 'x', mistakes: ['nope'] }] }, { id: 'h' })).toThrow(/hints\[0\]\.mistakes\[0\]: no mistake "nope" in this exercise \(flip\)/);
    expect(() => readExercise({ ...base, hints: [{ text: 'x', where: ['edge'] }] }, { id: 'h' })).toThrow(/hints\[0\]\.where: expected a list of "silhouette", "rim", "interior"/);
    expect(() => readExercise({ ...base, hints: [{ txt: 'x' }] }, { id: 'h' })).toThrow(/hints\[0\]\.txt: unknown key/);
    expect(() => readExercise({ ...base, hints: [7] }, { id: 'h' })).toThrow(/hints\[0\]: expected a string or/);
  });
});

describe('a blank answer', () => {
  it("is the starter with its region's decimal numbers at 0, comments and the rest of the file kept", () => {
    const starter = 'float a = 1.5;\n// ---- YOUR CODE (x): f ----\n    float f = 1.0;  // TODO: 2.5 here\n    vec3 c = vec3(0.25, .5, 3.) * f + v2.x + float(k1);\n// ---- END OF YOUR CODE (x) ----\n';
    const out = blankFiles({ id: 'x', starter: { 'a.glsl': starter } })['a.glsl'];
    expect(out).toBe('float a = 1.5;\n// ---- YOUR CODE (x): f ----\n    float f = 0.0;  // TODO: 2.5 here\n    vec3 c = vec3(0.0, 0.0, 0.0) * f + v2.x + float(k1);\n// ---- END OF YOUR CODE (x) ----\n');
  });
});

describe('an earlier exercise\'s region whose markers the student removed', () => {
  // Exercise "b" of f.glsl comes after "a": graded, a's region is put back from the lab, unless
  // its markers are gone, and then the student's own code there is drawn. A failing verdict says so.
  const region = (id, body) => `// ---- YOUR CODE (${id}): x ----\n${body}\n// ---- END OF YOUR CODE (${id}) ----`;
  const solution = `${region('a', 'float a = 1.0;')}\n${region('b', 'float b = 1.0;')}\n`;
  const ex = {
    id: 'b', title: 'b', kind: 'glsl', files: ['f.glsl'], given: ['a'], points: 10, hints: [], mistakes: [],
    solution: { 'f.glsl': solution }, starter: { 'f.glsl': `${region('a', 'float a = 0.0;')}\n${region('b', 'float b = 0.0;')}\n` },
    scenes: [{ name: 'one' }],
  };
  const ref = disc(shade);
  const refs = { images: [ref], starter: [plain(disc(() => 0))], blank: null, mistakes: [], starterPasses: [false] };
  const wrong = { images: [plain(disc((x) => shade(x) / 2))] };

  it('names the region and the file in a failing verdict, and says nothing while its markers are there', () => {
    const kept = glslTests(ex, refs, wrong, { 'f.glsl': `${region('a', 'float a = 0.0;')}\n${region('b', 'float b = 0.5;')}\n` });
    expect(kept[0].verdict.message).not.toMatch(/markers/);
    const gone = glslTests(ex, refs, wrong, { 'f.glsl': `float a = 0.0;\n${region('b', 'float b = 0.5;')}\n` });
    expect(gone[0].pass).toBe(false);
    expect(gone[0].verdict.message).toMatch(/the markers of region "a" in f\.glsl are not all there, so your own code there is drawn with this exercise/);
    // A passing answer needs no such note.
    expect(glslTests(ex, refs, { images: [plain(ref)] }, { 'f.glsl': `float a = 1.0;\n${region('b', 'float b = 1.0;')}\n` })[0].verdict.message).not.toMatch(/markers/);
  });
});
