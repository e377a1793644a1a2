import { describe, it, expect } from 'vitest';
import { normalError, sphereNormal } from '../../src/index.js';

describe('normalError', () => {
  it('reports the worst vertex and skips zero normals as missing', () => {
    const positions = new Float32Array([0, 0, 1, 1, 0, 0, 0, 2, 0]);
    const normals = new Float32Array([0, 0, 1, 0, 1, 0, 0, 0, 0]); // exact, 90 deg off, missing
    const e = normalError(normals, positions, sphereNormal);
    expect(e).toMatchObject({ max: 90, worst: 1, count: 2, missing: 1 });
    expect(e.mean).toBeCloseTo(45, 12);
  });
});
