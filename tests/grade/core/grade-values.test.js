// The grading rule for a JS exercise's numbers (src/grade/core/grade-values.js): an item is right
// when each number is within abs + rel·|x| of the reference's, NaN never right unless expected;
// a case whose answer is an Error passes a throw.
import { describe, it, expect } from 'vitest';
import { gradeValues, sameValues } from '../../../src/grade/core/grade-values.js';

const ref = { values: [0, 0, 1, 1, 0, 0] }; // two normals

describe('sameValues', () => {
  it('holds each number within abs + rel·|x| (1e-5 each by default)', () => {
    expect(sameValues({ values: [0, 0, 1 + 1.9e-5, 1, 0, 0] }, ref)).toBe(true); // 1e-5 + 1e-5 · 1
    expect(sameValues({ values: [0, 0, 1 + 2.1e-5, 1, 0, 0] }, ref)).toBe(false);
    expect(sameValues({ values: [0, 0, 1.05, 1, 0, 0] }, ref, { abs: 0.1 })).toBe(true);
    expect(sameValues({ values: [0, 0, 1] }, ref)).toBe(false);
    expect(sameValues({ values: [NaN] }, { values: [NaN] })).toBe(true);
    expect(sameValues({ values: [NaN] }, { values: [0] })).toBe(false);
    expect(sameValues({ error: 'boom' }, ref)).toBe(false);
  });
});

describe('gradeValues', () => {
  it('passes the reference numbers and fails a wrong item, naming it', () => {
    expect(gradeValues({ values: [...ref.values] }, ref, [], { item: 3 })).toMatchObject({ pass: true, score: 1 });
    const v = gradeValues({ values: [0, 0, 1, -1, 0, 0] }, ref, [], { item: 3, label: (k) => `face ${k}` });
    expect(v.pass).toBe(false);
    expect(v.message).toContain('face 1');
    expect(v.message).not.toContain('face 0');
  });

  it('NaN in the answer is wrong', () => {
    expect(gradeValues({ values: [0, 0, NaN, 1, 0, 0] }, ref, [], { item: 3 }).pass).toBe(false);
  });

  it('a case whose answer is an Error: a throw passes, numbers or a throw everywhere do not', () => {
    const throws = { throws: true };
    expect(gradeValues({ error: 'Error: no answer' }, throws)).toMatchObject({ pass: true, score: 1 });
    expect(gradeValues({ values: [1, 2, 3] }, throws).pass).toBe(false);
    expect(gradeValues({ error: 'Error: x', throwsEverywhere: true }, throws)).toMatchObject({ pass: false, reason: 'threw' });
    expect(gradeValues({ type: 'null' }, throws)).toMatchObject({ pass: false, reason: 'type' });
  });

  it('a refused or unloadable function scores 0 and says why', () => {
    expect(gradeValues({ error: 'read of /etc', code: 'ERR_ACCESS_DENIED' }, ref)).toMatchObject({ pass: false, score: 0, reason: 'refused' });
    expect(gradeValues({ error: 'faceNormals is not exported', structural: true }, ref)).toMatchObject({ pass: false, score: 0, reason: 'threw', message: 'faceNormals is not exported' });
    expect(gradeValues({ error: 'time limit', code: 'timeout', harness: true }, ref)).toMatchObject({ pass: false, score: 0, reason: 'timeout' });
  });
});
