// Graded submissions as the files an instructor keeps: results.json in Gradescope's autograder
// format and grades.csv. Pure (no fs): the batch grader writes what these return.
//
// Gradescope reads /autograder/results/results.json: { score, output, tests: [{ name, score,
// max_score, status, output, visibility }], ... } (tests/grade/gradescope-results.schema.json
// holds the shape this produces). One submission: its tests, named "<exercise> / <scene>". Many
// (an instructor's batch): every submission's tests, each name led by the submission's, the
// total in `score`, and each submission's own total in extra_data.submissions.

const round2 = (x) => Math.round(x * 100) / 100;

function testOutput(t, exercise) {
  const v = t.verdict;
  const lines = [v.pass ? `passed: ${v.message}` : v.message];
  if (!v.pass && !v.diagnosis && exercise?.hints?.length && ['differs', 'mistake'].includes(v.reason)) lines.push(`Hint: ${exercise.hints[0]}`);
  return lines.join('\n');
}

/** results.json's object for `graded` (the batch grader's output), `exercises` for the hints. */
export function gradescopeResults(graded, exercises = [], { executionTime } = {}) {
  const byId = new Map(exercises.map((e) => [e.id, e]));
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
          output: testOutput(t, byId.get(ex.id)),
          visibility: 'visible',
        });
      }
    }
  }
  const total = round2(tests.reduce((a, t) => a + t.score, 0));
  const max = round2(tests.reduce((a, t) => a + t.max_score, 0));
  const out = {
    score: total,
    output: many
      ? `${graded.length} submissions graded; ${graded.map((s) => `${s.name} ${round2(sum(s))}/${round2(sumMax(s))}`).join(', ')}`
      : `${total} of ${max} points. Each scene passes when its picture matches the lab's within the exercise's tolerance; a failing scene says where it is wrong, and names the mistake when it matches a known one.`,
    visibility: 'visible',
    stdout_visibility: 'hidden',
    tests,
  };
  if (executionTime !== undefined) out.execution_time = Math.round(executionTime);
  if (many) out.extra_data = { submissions: graded.map((s) => ({ name: s.name, score: round2(sum(s)), max_score: round2(sumMax(s)) })) };
  return out;
}

const sum = (s) => s.exercises.reduce((a, e) => a + e.score, 0);
const sumMax = (s) => s.exercises.reduce((a, e) => a + e.max, 0);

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
    rows.push([s.name, ...ids.map((id) => by.get(id)?.score ?? ''), round2(sum(s)), round2(sumMax(s))]);
  }
  return `${rows.map((r) => r.map(csvField).join(',')).join('\n')}\n`;
}

/** One submission's results.json (for a batch's per-submission files). */
export const submissionResults = (sub, exercises, opts) => gradescopeResults([sub], exercises, opts);
