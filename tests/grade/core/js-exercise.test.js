// A JS exercise's cases against the lab's own functions (src/grade/core/js-exercise.js): a
// case's outcomes as one, the lab's answer on a case worked out by hand, a stopped run charged
// to its call, and which mistakes a case cannot show.
import { describe, it, expect } from 'vitest';
import { concatOutcomes, labCase, invisibleCases, stoppedOutcome, notRun, stoppedIn } from '../../../src/grade/core/js-exercise.js';

const faceNormals = { fn: { name: 'faceNormals', args: 'mesh', item: 3, per: 'triangle' }, tolerance: {} };

describe('concatOutcomes', () => {
  it('joins the numbers in order, or is the first outcome that has none', () => {
    expect(concatOutcomes([{ values: [1, 2] }, { values: [3] }])).toEqual({ values: [1, 2, 3] });
    const bad = { error: 'boom' };
    expect(concatOutcomes([{ values: [1] }, bad, { type: 'null' }])).toBe(bad);
  });
});

describe('labCase', () => {
  it('the lab\'s face normal of one counter-clockwise triangle in the z = 0 plane is +z', () => {
    const c = labCase(faceNormals, { name: 'one', call: [new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), new Uint32Array([0, 1, 2])] });
    expect(c.expect).toBe('values');
    expect(c.reference.values).toEqual([0, 0, 1]);
    expect(c.label(0)).toBe('triangle 0');
  });

  it('a camera case labels each item with its eye, at and up', () => {
    const lookAtInverse = { fn: { name: 'lookAtInverse', args: 'camera', item: 16, per: 'camera' }, tolerance: {} };
    const c = labCase(lookAtInverse, { name: 'one', call: [[0, 0, 5], [0, 0, 0], [0, 1, 0]] });
    expect(c.label(0)).toBe('camera 0 (eye (0, 0, 5), at (0, 0, 0), up (0, 1, 0))');
    // The inverse of a look-at from (0, 0, 5) towards the origin: the camera's frame, placed at the eye.
    expect(c.reference.values).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1]);
  });

  it('refuses a function the lab does not have, and a case that says the lab throws where it does not', () => {
    expect(() => labCase({ ...faceNormals, fn: { ...faceNormals.fn, name: 'nope' } }, { name: 'c', call: [] })).toThrow(/the lab has no function nope/);
    expect(() => labCase(faceNormals, { name: 'c', call: [new Float32Array(9), new Uint32Array([0, 1, 2])], expect: 'throws' })).toThrow('case "c": the lab\'s faceNormals does not throw on it');
  });
});

describe('a stopped run', () => {
  it('is charged to the call it stopped in, and "not run" to those after', () => {
    const stopped = stoppedOutcome({ kind: 'timeout', message: 'did not finish within 2 s' }, stoppedIn(faceNormals, 'sphere'));
    expect(stopped).toEqual({ error: 'faceNormals on the case "sphere" did not finish within 2 s', code: 'timeout', harness: true });
    expect(notRun(stopped)).toEqual({ ...stopped, error: 'not run: faceNormals on the case "sphere" did not finish within 2 s' });
  });
});

describe('invisibleCases', () => {
  it('lists per case the mistakes whose answer passes there', () => {
    const cases = [{ expect: 'values', reference: { values: [0, 0, 1] } }, { expect: 'throws' }];
    const mistakes = [
      { id: 'same', outcomes: [{ values: [0, 0, 1] }, { values: [1] }] },
      { id: 'off', outcomes: [{ values: [0, 0, -1] }, { error: 'Error: x' }] },
    ];
    expect(invisibleCases(faceNormals, cases, mistakes)).toEqual([['same'], ['off']]);
  });
});
