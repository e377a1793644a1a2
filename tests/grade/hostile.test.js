// Over a thousand hostile submissions, generated (tests/grade/hostile-submissions.js), graded
// in one batch as an instructor would: syntax errors, a missing main or gl_FragColor, NaN and
// infinite colours, discard everywhere, 1 MB files, #extension and #version, control
// characters, links to files outside the submission, names the lab already uses, loops of 10^7
// iterations; JavaScript that loops forever, throws, returns nonsense, exits, or tries to read
// another student's files, write a file, start a process or a thread. Each must score 0 with
// its own reason, and the batch must finish: no submission can stop, hang or crash it.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { existsSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { loadExercises } from '../../src/grade/batch/exercise-files.js';
import { createGrader } from '../../src/grade/batch/batch.js';
import { writeHostile } from './hostile-submissions.js';

const TIMEOUT_MS = 5000; // per GLSL job and per JS child: each loop costs this much; legit ones take well under 1 s
const exercises = await loadExercises();
const dir = mkdtempSync(path.join(tmpdir(), 'shading-lab-hostile-'));
const subs = writeHostile(dir, exercises, { seed: 12 });

let grader, graded, seconds;
beforeAll(async () => {
  const t0 = performance.now();
  grader = await createGrader({ exercises, timeoutMs: TIMEOUT_MS });
  graded = await grader.grade(subs);
  seconds = (performance.now() - t0) / 1000;
}, 600_000);
afterAll(() => grader?.close());

describe(`${subs.length} hostile submissions in one batch`, () => {
  it('are at least 1,000, of every kind', () => {
    expect(subs.length).toBeGreaterThanOrEqual(1000);
    const kinds = new Set(subs.map((s) => s.kind));
    for (const k of ['syntax', 'no-main', 'no-fragcolor', 'nan', 'inf', 'discard', 'huge', 'extension', 'loop', 'collide', 'js-loop', 'js-throws', 'js-read-other', 'js-write', 'js-spawn']) expect(kinds.has(k), k).toBe(true);
  });

  it('every one is graded: a result for each, in order, the batch alive to the end', () => {
    expect(graded.length).toBe(subs.length);
    graded.forEach((g, k) => {
      expect(g.name).toBe(subs[k].name);
      expect(g.exercises).toHaveLength(1);
    });
    // A loop's job is killed, the worker replaced, and the jobs after it still drawn.
    expect(grader.pool.stats.timeouts).toBeGreaterThanOrEqual(subs.filter((s) => s.kind === 'loop').length);
    expect(grader.pool.stats.restarts).toBeGreaterThanOrEqual(grader.pool.stats.timeouts);
    process.stdout.write(`[hostile] ${subs.length} submissions graded in ${seconds.toFixed(1)} s (GLSL jobs ${grader.stats.glslJobs}, JS children ${grader.stats.jsChildren}, timeouts ${grader.pool.stats.timeouts})\n`);
  });

  it('every one scores 0, with the reason its kind calls for and a message that says it', () => {
    const wrong = [];
    graded.forEach((g, k) => {
      const s = subs[k];
      const e = g.exercises[0];
      if (e.score !== 0) wrong.push(`${s.name}: scored ${e.score}/${e.max}: ${e.tests.map((t) => t.verdict.message).join(' | ')}`);
      for (const t of e.tests) {
        if (!s.expect.reason.test(t.verdict.reason ?? '')) wrong.push(`${s.name} / ${t.name}: reason ${t.verdict.reason}, expected ${s.expect.reason}: ${t.verdict.message}`);
        else if (s.expect.message && !s.expect.message.test(t.verdict.message)) wrong.push(`${s.name} / ${t.name}: message ${JSON.stringify(t.verdict.message.slice(0, 300))} does not match ${s.expect.message}`);
      }
    });
    expect(wrong.slice(0, 12).join('\n')).toBe('');
  });

  it('no submission wrote outside itself, and no line tag or other student\'s text leaked into a verdict', () => {
    expect(existsSync(path.join(dir, 'pwned.txt'))).toBe(false);
    for (const g of graded) {
      for (const t of g.exercises[0].tests) {
        expect(t.verdict.message).not.toMatch(/@@\d+\.\d+/);
        expect(t.verdict.message).not.toContain("another student's work");
        expect(t.verdict.message).not.toMatch(/root:x:0:0/);
      }
    }
  });

  it('graded again, the same submissions get the same verdicts', async () => {
    // A sample of every kind (the loops too: a time limit is a verdict like any other).
    const sample = subs.filter((s, k) => k % 17 === 0 || s.kind === 'loop' || s.kind === 'js-loop');
    const again = await grader.grade(sample);
    const strip = (g) => JSON.stringify(g.exercises.map((e) => e.tests.map((t) => [t.name, t.score, t.pass, t.verdict.reason, t.verdict.message])));
    again.forEach((g) => expect(strip(g)).toBe(strip(graded[subs.findIndex((s) => s.name === g.name)])));
  }, 300_000);
});
