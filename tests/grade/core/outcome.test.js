// What a JS exercise's function returned, as the grader holds it (src/grade/core/outcome.js):
// a flat list of numbers becomes { values }, anything else { type } saying what it is instead.
import { describe, it, expect } from 'vitest';
import { outcomeOf, decodeNumbers, OUTCOME_LENGTH_LIMIT } from '../../../src/grade/core/outcome.js';

describe('outcomeOf', () => {
  it('keeps a flat list of numbers, plain or typed, as plain numbers', () => {
    expect(outcomeOf([1, -2.5, 0])).toEqual({ values: [1, -2.5, 0] });
    expect(outcomeOf(new Float32Array([0.5, 0.25]))).toEqual({ values: [0.5, 0.25] });
    expect(outcomeOf([])).toEqual({ values: [] });
    expect(outcomeOf([NaN]).values[0]).toBeNaN();
  });

  it('says what a result that is not a list is', () => {
    expect(outcomeOf(null)).toEqual({ type: 'null' });
    expect(outcomeOf(undefined)).toEqual({ type: 'undefined (nothing)' });
    expect(outcomeOf(3)).toEqual({ type: 'a number' });
    expect(outcomeOf('1,2')).toEqual({ type: 'a string' });
    expect(outcomeOf({ x: 1 })).toEqual({ type: 'an object that is not an array' });
    expect(outcomeOf(Promise.resolve([1]))).toEqual({ type: 'a Promise (return the array itself, not a promise)' });
  });

  it('names the first element that is not a number', () => {
    expect(outcomeOf([1, '2', 3])).toEqual({ type: 'an array whose element 1 is string (expected a flat list of numbers)' });
    expect(outcomeOf([[1, 2, 3]])).toEqual({ type: 'an array whose element 0 is an array (expected a flat list of numbers)' });
    expect(outcomeOf([0, new Float32Array(3)])).toEqual({ type: 'an array whose element 1 is an array (expected a flat list of numbers)' });
  });

  it('refuses a length that is too long, negative or not whole', () => {
    expect(outcomeOf({ length: OUTCOME_LENGTH_LIMIT + 1 })).toEqual({ type: `an array of ${OUTCOME_LENGTH_LIMIT + 1} elements (too many)` });
    expect(outcomeOf({ length: -1 })).toEqual({ type: 'an array of -1 elements' });
    expect(outcomeOf({ length: 1.5 })).toEqual({ type: 'an array of 1.5 elements' });
  });
});

describe('decodeNumbers', () => {
  it('turns the strings JSON carried back into NaN and the infinities', () => {
    const out = decodeNumbers([1, 'NaN', 'Infinity', '-Infinity', -0.5]);
    expect(out[0]).toBe(1);
    expect(out[1]).toBeNaN();
    expect(out.slice(2)).toEqual([Infinity, -Infinity, -0.5]);
  });
});
