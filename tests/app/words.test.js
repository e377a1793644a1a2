import { describe, it, expect } from 'vitest';
import { count } from '../../src/app/words.js';

describe('count', () => {
  it('agrees with its number, with a plural of its own where English has one', () => {
    expect(count(1, 'light')).toBe('1 light');
    expect(count(0, 'light')).toBe('0 lights');
    expect(count(2, 'vertex', 'vertices')).toBe('2 vertices');
    expect(count(1, 'vertex', 'vertices')).toBe('1 vertex');
  });
});
