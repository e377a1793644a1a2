// Graded submissions as the files an instructor keeps: results.json in Gradescope's autograder
// format and grades.csv. Pure (no fs): the batch grader writes what these return.
//
// Gradescope reads /autograder/results/results.json: { score, output, tests: [{ name, score,
// max_score, status, output, visibility }], ... } (tests/grade/gradescope-results.schema.json
// holds the shape this produces). One submission: its tests, named "<exercise> / <scene>". Many
// (an instructor's batch): every submission's tests, each name led by the submission's, the
// total in `score`, and each submission's own total in extra_data.submissions.

import { roundPoints } from './points.js';

// The verdict's message holds the hint the core chose by what is wrong (src/grade/core/grade.js).
const testOutput = (t) => (t.verdict.pass ? `passed: ${t.verdict.message}` : t.verdict.message);

/** results.json's object for `graded` (the batch grader's output; the exercises' list is not needed). */
export function gradescopeResults(graded, _exercises = [], { executionTime } = {}) {
  const many = graded.length > 1;
  const tests = [];
  let number = 0;
  for (const sub of graded) {
    for (const ex of sub.exercises) {
      for (const t of ex.tests) {
        number++;
        tests.push({
          name: `${many ? `${sub.name}: ` : ''}${ex.id} / ${t.name}`,
          number: String(number),
          score: t.score,
          max_score: t.max,
          status: t.pass ? 'passed' : 'failed',
          output: testOutput(t),
          visibility: 'visible',
        });
      }
    }
  }
  // Totals round the sum of exact points (an exercise's `exact`), not a sum of rounded ones.
  const total = roundPoints(graded.reduce((a, s) => a + sum(s), 0));
  const max = roundPoints(graded.reduce((a, s) => a + sumMax(s), 0));
  const out = {
    score: total,
    output: many
      ? `${graded.length} submissions graded; ${graded.map((s) => `${s.name} ${roundPoints(sum(s))}/${roundPoints(sumMax(s))}`).join(', ')}`
      : `${total} of ${max} points. Each scene passes when its picture matches the lab's within the exercise's tolerance; a failing scene says where it is wrong, and names the mistake when it matches a known one.`,
    visibility: 'visible',
    stdout_visibility: 'hidden',
    tests,
  };
  if (executionTime !== undefined) out.execution_time = Math.round(executionTime);
  if (many) out.extra_data = { submissions: graded.map((s) => ({ name: s.name, score: roundPoints(sum(s)), max_score: roundPoints(sumMax(s)) })) };
  return out;
}

const sum = (s) => s.exercises.reduce((a, e) => a + (e.exact ?? e.score), 0);
const sumMax = (s) => s.exercises.reduce((a, e) => a + (e.exactMax ?? e.max), 0);

const csvField = (v) => {
  const s = String(v);
  // A leading = + - @ would be a formula to a spreadsheet: a submission's name must stay text.
  const safe = /^[=+\-@\t\r]/.test(s) ? `'${s}` : s;
  return /[",\n\r]/.test(safe) ? `"${safe.replace(/"/g, '""')}"` : safe;
};

/** grades.csv: one row per submission, one column per exercise, then the total. */
export function gradesCsv(graded, exercises) {
  const ids = exercises.map((e) => e.id);
  const rows = [['submission', ...ids, 'total', 'max']];
  for (const s of graded) {
    const by = new Map(s.exercises.map((e) => [e.id, e]));
    rows.push([s.name, ...ids.map((id) => by.get(id)?.score ?? ''), roundPoints(sum(s)), roundPoints(sumMax(s))]);
  }
  return `${rows.map((r) => r.map(csvField).join(',')).join('\n')}\n`;
}

/** One submission's results.json (for a batch's per-submission files). */
export const submissionResults = (sub, exercises, opts) => gradescopeResults([sub], exercises, opts);
