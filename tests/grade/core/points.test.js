// Points to hundredths (src/grade/core/points.js): what Gradescope, the report and the page show.
import { describe, it, expect } from 'vitest';
import { roundPoints } from '../../../src/grade/core/points.js';

describe('roundPoints', () => {
  it('keeps two decimals, rounding the third', () => {
    expect(roundPoints(10 / 3)).toBe(3.33);
    expect(roundPoints(20 / 3)).toBe(6.67);
    expect(roundPoints(0.125 * 10)).toBe(1.25);
    expect(roundPoints(0.004)).toBe(0);
  });

  it('leaves whole and two-decimal points as they are', () => {
    expect(roundPoints(10)).toBe(10);
    expect(roundPoints(0)).toBe(0);
    expect(roundPoints(2.5)).toBe(2.5);
  });
});
