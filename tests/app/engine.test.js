// The app's calls into the engine: each wrapper passes its arguments in the engine's order,
// checked against matrices and angles worked out by hand.
import { describe, it, expect } from 'vitest';
import { modelOf, projectionOf, viewOf, orbitEye } from '../../src/app/engine.js';

const close = (a, b) => [...a].forEach((x, i) => expect(x, `[${i}]`).toBeCloseTo(b[i], 6));

describe('engine wrappers', () => {
  it('projectionOf: a 90° perspective at aspect 2 scales x by 1/2 and y by 1 (column-major)', () => {
    const P = projectionOf({ type: 'perspective', fovy: 90, near: 1, far: 3 }, 2);
    expect(P[0]).toBeCloseTo(0.5, 6);
    expect(P[5]).toBeCloseTo(1, 6);
    expect(P[11]).toBe(-1); // w = -z
    // near and far map to depths -1 and 1: z' = (A z + B) / -z with A = -(f+n)/(f-n), B = -2fn/(f-n).
    expect(P[10]).toBeCloseTo(-2, 6);
    expect(P[14]).toBeCloseTo(-3, 6);
  });

  it('viewOf puts the eye at the origin looking down −z', () => {
    const V = viewOf({ eye: [0, 0, 5], at: [0, 0, 0], up: [0, 1, 0] });
    close(V, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1]);
  });

  it('modelOf applies the scale before the translation', () => {
    const M = modelOf({ translate: [1, 2, 3], rotate: [0, 0, 0], scale: [2, 3, 4] });
    close(M, [2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1]);
  });

  it('orbitEye turns the eye about the point looked at, keeping its distance', () => {
    const eye = orbitEye({ eye: [0, 0, 5], at: [0, 0, 0], up: [0, 1, 0] }, Math.PI / 2, 0);
    expect(Math.hypot(...eye)).toBeCloseTo(5, 9);
    expect(eye[1]).toBeCloseTo(0, 9);
    expect(Math.abs(eye[0])).toBeCloseTo(5, 9); // a quarter turn about up: from +z onto the x axis
  });
});
