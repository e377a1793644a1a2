// The student-style corpus (tests/grade/corpus/): correct answers written the ways students
// write them (clamp or max, reflect(-i, n), normalizing again, helpers, other names, another
// order; a BOM, CRLF, tabs, comments in any language and with apostrophes), realistic wrong
// answers, and hostile or cheating ones, across the 12 exercises, graded in ONE batch as an
// instructor would: each full, partly right, below full or 0 as its manifest entry says. The
// hostile ones sit in the same batch as the correct ones, which must still get every point.
//
// Each file holds only the body of its exercise's region, spliced into the solution as the
// mistakes are (src/grade/regions.js replaceRegion); manifest.json says what it is and expects.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadExercises } from '../../src/node/grade-exercises.js';
import { createGrader } from '../../src/node/grade.js';
import { replaceRegion } from '../../src/grade/regions.js';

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

// A submission folder per entry: the solution with the region's body replaced, then the text
// as the student's editor saved it.
const subs = entries.map((entry) => {
  const ex = byId.get(entry.exercise);
  if (!ex) throw new Error(`corpus: no exercise "${entry.exercise}" (${entry.name})`);
  const file = ex.files[0];
  const body = readFileSync(path.join(CORPUS, entry.exercise, `${entry.name}${path.extname(file)}`), 'utf8');
  if (/\r/.test(body) || body.startsWith('\uFEFF')) throw new Error(`corpus: ${entry.exercise}/${entry.name}: keep the stored body plain; the manifest's "text" says how it is saved`);
  let text = replaceRegion(ex.solution[file], ex.id, body, `${entry.exercise}/${entry.name}`);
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
