import { describe, it, expect } from 'vitest';
import { cube, sphere, faceNormals, vertexNormals, flatAttributes, bunny } from '../../src/index.js';

const angleDeg = (a, b) => {
  const d = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (Math.hypot(...a) * Math.hypot(...b));
  return (Math.acos(Math.min(1, Math.max(-1, d))) * 180) / Math.PI;
};
const vec = (arr, i) => [arr[i * 3], arr[i * 3 + 1], arr[i * 3 + 2]];

// The lecture's O(V*F) recipe, written out literally: for every vertex, every face.
function lectureVertexNormals(positions, cells) {
  const fn = [];
  for (let c = 0; c < cells.length; c += 3) {
    const p0 = vec(positions, cells[c]), p1 = vec(positions, cells[c + 1]), p2 = vec(positions, cells[c + 2]);
    const v1 = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
    const v2 = [p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]];
    const n = [v1[1] * v2[2] - v1[2] * v2[1], -v1[0] * v2[2] + v1[2] * v2[0], v1[0] * v2[1] - v1[1] * v2[0]];
    const l = Math.hypot(...n);
    fn.push(n.map((x) => x / l));
  }
  const out = [];
  for (let v = 0; v < positions.length / 3; v++) {
    const sum = [0, 0, 0];
    for (let f = 0; f < fn.length; f++) {
      if (cells[f * 3] === v || cells[f * 3 + 1] === v || cells[f * 3 + 2] === v) {
        sum[0] += fn[f][0]; sum[1] += fn[f][1]; sum[2] += fn[f][2];
      }
    }
    const l = Math.hypot(...sum);
    out.push(sum.map((x) => x / l));
  }
  return out;
}

describe('faceNormals', () => {
  it('gives the cube its six outward axis normals, two triangles each', () => {
    const { positions, cells } = cube();
    const fn = faceNormals(positions, cells);
    expect(fn).toBeInstanceOf(Float32Array);
    expect(fn.length).toBe(cells.length);
    const seen = new Map();
    for (let f = 0; f < cells.length / 3; f++) {
      const n = vec(fn, f);
      // The centroid of a face of [-1,1]^3 lies on the face's plane: its largest coordinate names the axis.
      const c = [0, 1, 2].map((k) => (positions[cells[f * 3] * 3 + k] + positions[cells[f * 3 + 1] * 3 + k] + positions[cells[f * 3 + 2] * 3 + k]) / 3);
      const axis = [0, 1, 2].reduce((best, k) => (Math.abs(c[k]) > Math.abs(c[best]) ? k : best), 0);
      const expected = [0, 0, 0];
      expected[axis] = Math.sign(c[axis]);
      expect(n[0]).toBeCloseTo(expected[0], 6);
      expect(n[1]).toBeCloseTo(expected[1], 6);
      expect(n[2]).toBeCloseTo(expected[2], 6);
      const key = expected.join(',');
      seen.set(key, (seen.get(key) ?? 0) + 1);
    }
    expect([...seen.values()]).toEqual([2, 2, 2, 2, 2, 2]);
  });

  it('follows the right-hand rule: (p1 - p0) x (p2 - p0)', () => {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect([...faceNormals(positions, new Uint32Array([0, 1, 2]))]).toEqual([0, 0, 1]);
    expect([...faceNormals(positions, new Uint32Array([0, 2, 1]))]).toEqual([0, 0, -1]);
  });

  it('reports (0, 0, 0) for zero-area triangles instead of NaN', () => {
    const positions = new Float32Array([0, 0, 0, 1, 1, 1, 2, 2, 2]); // collinear
    const fn = faceNormals(positions, new Uint32Array([0, 1, 2, 0, 0, 1]));
    expect([...fn]).toEqual([0, 0, 0, 0, 0, 0]);
  });
});

describe('vertexNormals (the lecture\'s average, computed in O(F))', () => {
  it('matches the lecture\'s O(V*F) loop on the bunny', async () => {
    const m = await bunny();
    const fast = vertexNormals(m.positions, m.cells);
    const slow = lectureVertexNormals(m.positions, m.cells);
    let worst = 0;
    for (let v = 0; v < slow.length; v++) worst = Math.max(worst, angleDeg(vec(fast, v), slow[v]));
    expect(worst).toBeLessThan(1e-3);
  });

  it('gives the welded cube\'s corners the analytic average of their faces', () => {
    const { positions, cells } = cube();
    const n = vertexNormals(positions, cells);
    const fn = faceNormals(positions, cells);
    const seenAngles = new Set();
    for (let v = 0; v < 8; v++) {
      const p = vec(positions, v);
      const nv = vec(n, v);
      expect(Math.hypot(...nv)).toBeCloseTo(1, 6);
      for (let k = 0; k < 3; k++) expect(Math.sign(nv[k])).toBe(Math.sign(p[k]));
      // Count the triangles of each of the corner's three faces (x, y, z). The unweighted sum
      // is x a + y b + z c for the orthonormal face normals a, b, c, so its angle to the
      // diagonal a + b + c is acos((x + y + z) / (sqrt(x^2 + y^2 + z^2) sqrt(3))):
      // 19.47 deg for 2, 1, 1 and 15.79 deg for 2, 2, 1; 0 only when the counts are equal.
      const counts = new Map();
      for (let f = 0; f < 12; f++) {
        if ([0, 1, 2].some((k) => cells[f * 3 + k] === v)) {
          const key = vec(fn, f).map((x) => Math.round(x)).join(',');
          counts.set(key, (counts.get(key) ?? 0) + 1);
        }
      }
      const [x, y, z] = [...counts.values()];
      expect(counts.size).toBe(3);
      const expected = (Math.acos((x + y + z) / (Math.hypot(x, y, z) * Math.sqrt(3))) * 180) / Math.PI;
      expect(angleDeg(nv, p)).toBeCloseTo(expected, 3);
      seenAngles.add(expected.toFixed(2));
    }
    expect([...seenAngles].sort()).toEqual(['15.79', '19.47']);
  });

  // Stated bound: on a UV sphere the averaged normal is within a quarter of the latitude step
  // (180 / rings degrees) of the true normal p/|p|; the worst vertices are next to the poles,
  // where the triangles are thinnest. The mean error falls as 1/rings^2.
  it.each([[8, 4], [16, 8], [32, 16], [64, 32], [128, 64]])('is within 45/rings degrees of p/|p| on a %ix%i sphere', (segments, rings) => {
    const { positions, cells } = sphere({ segments, rings });
    const n = vertexNormals(positions, cells);
    let worst = 0;
    for (let v = 0; v < positions.length / 3; v++) worst = Math.max(worst, angleDeg(vec(n, v), vec(positions, v)));
    expect(worst).toBeLessThan(45 / rings);
  });

  it('never returns NaN: degenerate faces add nothing, an isolated vertex gets (0, 0, 0)', () => {
    // Triangle 0 is fine; triangle 1 is degenerate and is the only one using vertex 3; vertex 4 is unused.
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 5, 5, 5]);
    const cells = new Uint32Array([0, 1, 2, 0, 3, 3]);
    const n = vertexNormals(positions, cells);
    expect(n.every(Number.isFinite)).toBe(true);
    expect([...vec(n, 0)]).toEqual([0, 0, 1]);
    expect([...vec(n, 3)]).toEqual([0, 0, 0]);
    expect([...vec(n, 4)]).toEqual([0, 0, 0]);
  });

  it('falls back to an adjacent face normal where the face normals cancel', () => {
    // A two-sided sheet: the same triangle twice, once each way round. Every sum is zero.
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    const n = vertexNormals(positions, new Uint32Array([0, 1, 2, 0, 2, 1]));
    for (let v = 0; v < 3; v++) expect([...vec(n, v)]).toEqual([0, 0, 1]);
  });

  it('rejects weightings it does not implement, by name', () => {
    const { positions, cells } = cube();
    expect(() => vertexNormals(positions, cells, { weighting: 'cotan' })).toThrow(/weighting "cotan" is not one of unweighted, area, angle, max/);
  });
});

describe('flatAttributes', () => {
  it('gives every triangle three unshared vertices with its face normal and centroid', () => {
    const { positions, cells } = cube();
    const flat = flatAttributes(positions, cells);
    expect(flat.count).toBe(36);
    const fn = faceNormals(positions, cells);
    for (let f = 0; f < 12; f++) {
      for (let k = 0; k < 3; k++) {
        const v = f * 3 + k;
        expect(vec(flat.positions, v)).toEqual(vec(positions, cells[v]));
        expect(vec(flat.normals, v)).toEqual(vec(fn, f));
        expect(vec(flat.centroids, v)).toEqual(vec(flat.centroids, f * 3));
      }
    }
  });
});
