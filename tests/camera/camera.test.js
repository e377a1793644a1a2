import { describe, it, expect } from 'vitest';
import { mat4, mat3, vec3 } from 'gl-matrix';
import { lookAt, lookAtInverse, lookAtInverseTranspose, normalMatrix, modelMatrix } from '../../src/index.js';
import { rng } from '../helpers/rng.js';

const rand3 = (r, s = 10) => [(r() * 2 - 1) * s, (r() * 2 - 1) * s, (r() * 2 - 1) * s];

function expectClose(actual, expected, tol = 1e-6) {
  expect(actual.length).toBe(expected.length);
  for (let k = 0; k < actual.length; k++) {
    if (Math.abs(actual[k] - expected[k]) > tol) {
      throw new Error(`element ${k}: ${actual[k]} vs ${expected[k]} (tolerance ${tol})\nactual:   ${[...actual]}\nexpected: ${[...expected]}`);
    }
  }
}

const cameras = (() => {
  const r = rng(452);
  const out = [[[0, 0, 3], [0, 0, 0], [0, 1, 0]], [[1, 2, 3], [-1, 0.5, 2], [0, 0, 1]]];
  while (out.length < 50) {
    const eye = rand3(r), at = rand3(r), up = rand3(r, 1);
    const d = vec3.sub([], eye, at);
    if (vec3.length(d) < 0.5 || vec3.length(vec3.cross([], up, d)) < 0.2 * vec3.length(up) * vec3.length(d)) continue;
    out.push([eye, at, up]);
  }
  return out;
})();

describe('lookAt (the lecture\'s u, v, n and -e.u terms)', () => {
  it.each(cameras)('matches gl-matrix mat4.lookAt for eye %j at %j up %j', (eye, at, up) => {
    expectClose(lookAt(eye, at, up), mat4.lookAt(mat4.create(), eye, at, up), 1e-5);
  });

  it('is column-major like gl-matrix: the translation sits in elements 12..14', () => {
    const M = lookAt([0, 0, 3], [0, 0, 0], [0, 1, 0]);
    expect(M).toBeInstanceOf(Float32Array);
    expect([...M].map((x) => x + 0)).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -3, 1]); // + 0 turns -0 into 0
  });

  it('moves the eye to the origin and looks down -z', () => {
    const eye = [4, -2, 7], at = [1, 1, 1];
    const M = lookAt(eye, at, [0, 1, 0]);
    const e = vec3.transformMat4([], eye, M);
    expectClose(e, [0, 0, 0], 1e-5);
    const a = vec3.transformMat4([], at, M);
    expectClose(a, [0, 0, -vec3.distance(eye, at)], 1e-5);
  });

  it('writes into `out` when given one, allocating nothing: every element, gl-matrix\'s values', () => {
    for (const [eye, at, up] of cameras.slice(0, 10)) {
      const out = new Float32Array(16).fill(NaN); // any element left unwritten stays NaN
      expect(lookAt(eye, at, up, out)).toBe(out);
      expectClose(out, mat4.lookAt(mat4.create(), eye, at, up), 1e-5);
      // A float64 out keeps float64: the same matrix, written into the caller's own array.
      const out64 = new Float64Array(16).fill(NaN);
      expect(lookAt(eye, at, up, out64)).toBe(out64);
      expectClose(out64, mat4.lookAt(new Float64Array(16), eye, at, up), 1e-12);
    }
  });

  it.each([
    [[1, 1, 1], [1, 1, 1], [0, 1, 0], /eye and at must be distinct/],
    [[0, 0, 3], [0, 0, 0], [0, 0, 0], /up must be non-zero/],
    [[0, 3, 0], [0, 0, 0], [0, 1, 0], /not parallel/],
    [[0, 3, 1e-9], [0, 0, 0], [0, 1, 0], /not parallel/],
  ])('refuses a camera with no defined basis: eye %j at %j up %j', (eye, at, up, message) => {
    // gl-matrix returns the identity for eye = at and a garbage basis for a parallel up.
    expect(() => lookAt(eye, at, up)).toThrow(message);
    expect(() => lookAtInverse(eye, at, up)).toThrow(message);
  });
});

describe('lookAtInverse and lookAtInverseTranspose (the closed forms on the slides)', () => {
  it.each(cameras)('M^-1 matches mat4.invert for eye %j at %j up %j', (eye, at, up) => {
    const M = mat4.lookAt(mat4.create(), eye, at, up);
    expectClose(lookAtInverse(eye, at, up), mat4.invert(mat4.create(), M), 1e-5);
  });

  it.each(cameras)('M^-T matches transpose(invert(M)) for eye %j at %j up %j', (eye, at, up) => {
    const M = mat4.lookAt(mat4.create(), eye, at, up);
    const inv = mat4.invert(mat4.create(), M);
    expectClose(lookAtInverseTranspose(eye, at, up), mat4.transpose(mat4.create(), inv), 1e-5);
  });

  it('M^-1 M is the identity', () => {
    for (const [eye, at, up] of cameras) {
      const P = mat4.multiply(mat4.create(), lookAtInverse(eye, at, up), lookAt(eye, at, up));
      expectClose(P, mat4.create(), 1e-5);
    }
  });
});

describe('normalMatrix: (M^-1)^T of the modelview\'s 3x3', () => {
  const r = rng(552);
  const modelviews = [];
  for (let k = 0; k < 40; k++) {
    const [eye, at, up] = cameras[k % cameras.length];
    const model = modelMatrix({
      scale: rand3(r, 3).map((s) => (Math.abs(s) < 0.2 ? 0.2 : s)), // non-uniform, some negative (mirrors)
      rotate: rand3(r, 180),
      translate: rand3(r, 5),
    });
    modelviews.push(mat4.multiply(mat4.create(), mat4.lookAt(mat4.create(), eye, at, up), model));
  }

  it.each(modelviews.map((m, i) => [i, m]))('matches gl-matrix mat3.normalFromMat4 (modelview %i)', (_, M) => {
    const expected = mat3.normalFromMat4(mat3.create(), M);
    const actual = normalMatrix(M);
    expect(actual).toBeInstanceOf(Float32Array);
    expect(actual.length).toBe(9);
    // Relative to the matrix's size: a scale of 0.2 makes entries of 5.
    const scale = Math.max(...expected.map(Math.abs));
    expectClose(actual, expected, 1e-6 * Math.max(1, scale));
  });

  it('keeps a transformed normal perpendicular to the transformed surface, where M itself does not', () => {
    // The lecture's derivation: n . (p1 - p0) = 0 implies (M^-T n) . (M p1 - M p0) = 0.
    const M = modelMatrix({ scale: [4, 1, 0.5], rotate: [30, 40, 0], translate: [1, 2, 3] });
    const N = normalMatrix(M);
    const n = vec3.normalize([], [1, 1, 1]);
    const t = vec3.normalize([], [1, -1, 0]); // a tangent: t . n = 0
    const nt = vec3.transformMat3([], n, N);
    const tt = vec3.sub([], vec3.transformMat4([], t, M), vec3.transformMat4([], [0, 0, 0], M));
    expect(Math.abs(vec3.dot(nt, tt))).toBeLessThan(1e-5);
    const wrong = vec3.sub([], vec3.transformMat4([], n, M), vec3.transformMat4([], [0, 0, 0], M));
    expect(Math.abs(vec3.dot(vec3.normalize([], wrong), vec3.normalize([], tt)))).toBeGreaterThan(0.3);
  });

  it('equals the look-at matrix\'s own rotation when there is no model transform (M^-T = M for a rotation)', () => {
    const [eye, at, up] = cameras[1];
    const M = lookAt(eye, at, up);
    expectClose(normalMatrix(M), mat3.fromMat4(mat3.create(), M), 1e-6);
  });

  it('refuses a singular modelview (a zero scale) instead of returning NaN or null', () => {
    const M = modelMatrix({ scale: [1, 0, 1], rotate: [0, 0, 0], translate: [0, 0, 0] });
    expect(() => normalMatrix(M)).toThrow(/singular/);
  });
});
