import { describe, it, expect } from 'vitest';
import { cube } from '../../src/index.js';
import { edgeReport } from '../helpers/mesh.js';

describe('cube', () => {
  it('is [-1, 1]^3, welded, closed and outward', () => {
    const { positions, cells } = cube();
    expect(positions.length / 3).toBe(8);
    expect(cells.length / 3).toBe(12);
    expect([...positions].every((x) => Math.abs(x) === 1)).toBe(true);
    expect(edgeReport(cells)).toEqual({ unmatched: 0, repeated: 0 });
  });
});
