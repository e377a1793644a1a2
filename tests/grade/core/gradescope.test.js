// Graded submissions as Gradescope's results.json and as grades.csv
// (src/grade/core/gradescope.js), held against hand-written expectations.
import { describe, it, expect } from 'vitest';
import { gradescopeResults, gradesCsv, submissionResults } from '../../../src/grade/core/gradescope.js';

const test = (name, score, max, pass, message) => ({ name, score, max, pass, verdict: { pass, message } });
// A third of 10 points: the exact sum must round once, to 3.33, not be a sum of rounded shares.
const alice = { name: 'alice', exercises: [{ id: 'diffuse', score: 3.33, max: 10, exact: 10 / 3, exactMax: 10, tests: [test('scene 1', 3.33, 5, false, 'too dark'), test('scene 2', 0, 5, false, 'black')] }] };
const bob = { name: 'bob', exercises: [{ id: 'diffuse', score: 10, max: 10, tests: [test('scene 1', 5, 5, true, 'matches'), test('scene 2', 5, 5, true, 'matches')] }] };

describe('gradescopeResults', () => {
  it('one submission: a test per scene named "<exercise> / <scene>", the total of exact points', () => {
    const r = gradescopeResults([alice], [], { executionTime: 1234.6 });
    expect(r.score).toBe(3.33);
    expect(r.execution_time).toBe(1235);
    expect(r.extra_data).toBeUndefined();
    expect(r.output.startsWith('3.33 of 10 points.')).toBe(true);
    expect(r.tests[0]).toEqual({ name: 'diffuse / scene 1', number: '1', score: 3.33, max_score: 5, status: 'failed', output: 'too dark', visibility: 'visible' });
    expect(r.tests.map((t) => t.number)).toEqual(['1', '2']);
  });

  it('many: each test led by its submission, every total in extra_data', () => {
    const r = gradescopeResults([alice, bob]);
    expect(r.tests.map((t) => t.name)).toEqual(['alice: diffuse / scene 1', 'alice: diffuse / scene 2', 'bob: diffuse / scene 1', 'bob: diffuse / scene 2']);
    expect(r.tests[2]).toMatchObject({ status: 'passed', output: 'passed: matches' });
    expect(r.score).toBe(13.33);
    expect(r.output).toBe('2 submissions graded; alice 3.33/10, bob 10/10');
    expect(r.extra_data.submissions).toEqual([{ name: 'alice', score: 3.33, max_score: 10 }, { name: 'bob', score: 10, max_score: 10 }]);
  });

  it('submissionResults is one submission\'s results', () => {
    expect(submissionResults(bob, [])).toEqual(gradescopeResults([bob]));
  });
});

describe('gradesCsv', () => {
  it('a row per submission, a column per exercise, and names kept as text', () => {
    const exercises = [{ id: 'diffuse' }, { id: 'phong' }];
    const csv = gradesCsv([alice, { ...bob, name: '=HYPERLINK("x")' }, { ...bob, name: 'a, b' }], exercises);
    expect(csv).toBe([
      'submission,diffuse,phong,total,max',
      'alice,3.33,,3.33,10',
      `"'=HYPERLINK(""x"")",10,,10,10`,
      '"a, b",10,,10,10',
      '',
    ].join('\n'));
  });
});
