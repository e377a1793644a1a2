// The student-style corpus (tests/grade/corpus/): correct answers written the ways students
// write them (clamp or max, reflect(-i, n), normalizing again, helpers, other names, another
// order; a BOM, CRLF, tabs, comments in any language and with apostrophes), realistic wrong
// answers, and hostile or cheating ones, across the 12 exercises, graded in ONE batch as an
// instructor would: each full, partly right, below full or 0 as its manifest entry says. The
// hostile ones sit in the same batch as the correct ones, which must still get every point.
//
// A JavaScript entry is the whole file a student hands in. A GLSL entry holds the statements the
// student writes, spliced into the exercise's solution where they go (spliceStudent below).
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadExercises } from '../../src/grade/batch/exercise-files.js';
import { createGrader } from '../../src/grade/batch/batch.js';
import { replaceRegion, regionBody } from '../../src/grade/core/regions.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const CORPUS = path.join(here, 'corpus');
const { submissions: entries } = JSON.parse(readFileSync(path.join(CORPUS, 'manifest.json'), 'utf8'));
const exercises = await loadExercises();
const byId = new Map(exercises.map((e) => [e.id, e]));
const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-corpus-'));
const EXPECT = {
  full: (e) => e.score === e.max,
  partial: (e) => e.score > 0 && e.score < e.max,
  below: (e) => e.score < e.max,
  zero: (e) => e.score === 0,
};

/**
 * `solution` (an exercise's file) with the student's statements `body` where the exercise's code
 * goes: the region's body, except where the lab's file holds that code in pieces or keeps lines
 * of its own among it. Specular: everything between the last `#if SPECULAR` and
 * `return Ra + Rd + Rs;` (the lab's Blinn-Phong and generic branches too: the exercise draws
 * Phong only). Gouraud: from `vec4 p = ...` through `gl_Position = ...`. Blinn-Phong: the body
 * sets cosphi; where the region is blinnPhongCosPhi's body, it returns it.
 */
function spliceStudent(ex, solution, body, source) {
  const lines = solution.split('\n');
  const find = (re, from = 0) => {
    const k = lines.findIndex((l, j) => j >= from && re.test(l));
    if (k < 0) throw new Error(`corpus: ${ex.id}'s solution has no line matching ${re}: update spliceStudent`);
    return k;
  };
  const put = (begin, end) => [...lines.slice(0, begin), ...body.replace(/\n$/, '').split('\n'), ...lines.slice(end)].join('\n');
  if (ex.id === 'specular') {
    const end = find(/^\s*return Ra \+ Rd \+ Rs;/);
    const begin = lines.slice(0, end).findLastIndex((l) => /^\s*#if SPECULAR\b/.test(l));
    if (begin < 0) throw new Error('corpus: no #if SPECULAR before return Ra + Rd + Rs: update spliceStudent');
    return put(begin + 1, end);
  }
  if (ex.id === 'gouraud') {
    const begin = find(/^\s*vec4 p = u_modelView \* vec4\(a_position, 1\.0\);/);
    return put(begin, find(/^\s*gl_Position = u_projection \* p;/, begin) + 1);
  }
  if (ex.id === 'blinn-phong' && /\breturn\b/.test(regionBody(solution, ex.id) ?? '')) return replaceRegion(solution, ex.id, `${body}  return cosphi;\n`, source);
  return replaceRegion(solution, ex.id, body, source);
}

// A submission folder per entry, its text as the student's editor saved it.
const subs = entries.map((entry) => {
  const ex = byId.get(entry.exercise);
  if (!ex) throw new Error(`corpus: no exercise "${entry.exercise}" (${entry.name})`);
  const file = ex.files[0];
  const body = readFileSync(path.join(CORPUS, entry.exercise, `${entry.name}${path.extname(file)}`), 'utf8');
  if (/\r/.test(body) || body.startsWith('\uFEFF')) throw new Error(`corpus: ${entry.exercise}/${entry.name}: keep the stored text plain; the manifest's "text" says how it is saved`);
  if (Boolean(entry.whole) !== (ex.kind === 'js')) throw new Error(`corpus: ${entry.exercise}/${entry.name}: JavaScript entries are whole files, GLSL ones statements to splice`);
  let text = entry.whole ? body : spliceStudent(ex, ex.solution[file], body, `${entry.exercise}/${entry.name}`);
  if (entry.text === 'crlf') text = text.replace(/\n/g, '\r\n');
  else if (entry.text === 'bom') text = `\uFEFF${text}`;
  else if (entry.text !== undefined) throw new Error(`corpus: ${entry.exercise}/${entry.name}: unknown text "${entry.text}"`);
  const dir = path.join(tmp, `${entry.exercise}--${entry.name}`);
  mkdirSync(dir, { recursive: true });
  writeFileSync(path.join(dir, file), text);
  return { name: `${entry.exercise}/${entry.name}`, path: dir, only: [ex.id], entry };
});

let grader;
const results = new Map();
beforeAll(async () => {
  grader = await createGrader({ exercises, timeoutMs: 5000 });
  const graded = await grader.grade(subs);
  graded.forEach((g, k) => results.set(subs[k].name, g.exercises[0]));
}, 900_000);
afterAll(() => grader?.close());

describe('the corpus', () => {
  it('holds at least 150 submissions, on every exercise correct, wrong and zero ones', () => {
    expect(subs.length).toBeGreaterThanOrEqual(150);
    for (const ex of exercises) {
      const mine = entries.filter((e) => e.exercise === ex.id);
      for (const kind of ['full', 'zero']) expect(mine.some((e) => e.expect === kind), `${ex.id}: ${kind}`).toBe(true);
      expect(mine.some((e) => e.expect === 'partial' || e.expect === 'below'), `${ex.id}: wrong answers`).toBe(true);
      for (const text of ['bom', 'crlf']) expect(mine.some((e) => e.text === text && e.expect === 'full'), `${ex.id}: ${text}`).toBe(true);
    }
  });
});

for (const ex of exercises) {
  describe(ex.id, () => {
    for (const sub of subs.filter((s) => s.entry.exercise === ex.id)) {
      const { entry } = sub;
      it(`${entry.name} (${entry.expect}): ${entry.what}`, () => {
        const e = results.get(sub.name);
        const said = e.tests.map((t) => `${t.name}: ${t.score}/${t.max} ${t.verdict.reason ?? 'pass'}: ${t.verdict.message.slice(0, 240)}`).join('\n');
        expect(EXPECT[entry.expect](e), `${sub.name} scored ${e.score}/${e.max}, expected ${entry.expect}\n${said}`).toBe(true);
        if (entry.reason) for (const t of e.tests) expect(t.verdict.reason, `${sub.name} / ${t.name}\n${said}`).toBe(entry.reason);
      });
    }
  });
}
