// Naming a known mistake (src/grade/core/diagnosis.js): partial credit from right/wrong counts,
// a verdict's message with the mistake named, and which mistake a set of scenes supports.
import { describe, it, expect } from 'vitest';
import { progressScore, withDiagnosis, nameMistakes } from '../../../src/grade/core/diagnosis.js';

describe('progressScore', () => {
  it('is (gained - broken) / starterWrong floored to hundredths', () => {
    expect(progressScore(3, 1, 4)).toBe(0.5);
    expect(progressScore(1, 0, 3)).toBe(0.33); // 0.333... floored, not rounded
    expect(progressScore(2, 0, 3)).toBe(0.66); // 0.666... floored, not rounded up to 0.67
  });

  it('is held in [0, 0.99], and 0 when the starter had nothing wrong', () => {
    expect(progressScore(4, 0, 4)).toBe(0.99);
    expect(progressScore(1, 3, 4)).toBe(0);
    expect(progressScore(5, 0, 0)).toBe(0);
  });
});

describe('withDiagnosis', () => {
  const verdict = { pass: false, reason: 'differs', what: 'The highlight is in the wrong place.', matches: [{ id: 'a', name: 'Alpha' }, { id: 'b', name: 'Beta' }] };

  it('names the mistake, its slide and explanation, and the others it also looks like', () => {
    const v = withDiagnosis(verdict, { id: 'a', name: 'Alpha', slide: 'Lecture 3, slide 12', explain: 'Reflect about n.', other: 'dropped' });
    expect(v.reason).toBe('mistake');
    expect(v.diagnosis).toEqual({ id: 'a', name: 'Alpha', slide: 'Lecture 3, slide 12', explain: 'Reflect about n.' });
    expect(v.message).toBe('Looks like a known mistake: Alpha. Lecture: Lecture 3, slide 12. Reflect about n. (On this scene it also looks like: Beta.) The highlight is in the wrong place.');
  });

  it('without a diagnosis keeps the description and takes back a reason of "mistake"', () => {
    expect(withDiagnosis(verdict, null)).toMatchObject({ reason: 'differs', diagnosis: null, message: verdict.what });
    expect(withDiagnosis({ ...verdict, reason: 'mistake' }, null).reason).toBe('differs');
  });
});

describe('nameMistakes', () => {
  const failing = { pass: false, reason: 'differs', what: 'w', matches: [{ id: 'a', name: 'A' }, { id: 'b', name: 'B' }] };

  it('names a mistake consistent with every scene: matched where failing, passing where passed', () => {
    // Scene 1 passes; only a's picture passes there too, so b is ruled out.
    const [v0, v1] = nameMistakes([failing, { pass: true }], [[], ['a']]);
    expect(v0.diagnosis.id).toBe('a');
    expect(v1).toEqual({ pass: true });
  });

  it('names none when every consistent mistake draws what the starter draws', () => {
    const [v0] = nameMistakes([failing, { pass: true }], [[], ['a', 'b']], [['a', 'b']]);
    expect(v0.diagnosis).toBeNull();
    expect(v0.message).toBe('w');
  });

  it('leaves a verdict drawn as the starter alone', () => {
    const asStarter = { ...failing, asStarter: true };
    expect(nameMistakes([asStarter])[0]).toBe(asStarter);
  });
});
