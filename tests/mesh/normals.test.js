// Unit tests of src/mesh/normals.js: face normals, the lecture's vertex-normal average, the four
// weightings (against independent implementations, the peers and the analytic normals), and
// flatAttributes.
import { describe, it, expect } from 'vitest';
import { BufferGeometry, BufferAttribute } from 'three';
import angleNormals from 'angle-normals';
import { cube, sphere, torus, ellipsoid, bunny, faceNormals, vertexNormals, flatAttributes, normalError, analyticNormal, WEIGHTINGS } from '../../src/index.js';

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

// ---- The four vertex-normal weightings: the cube's corners (where the triangulation matters),
// against independent implementations and the peers (three.js, angle-normals), and what they
// do with degenerate input.
const angleAtan2 = (a, b) => {
  const c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  return (Math.atan2(Math.hypot(...c), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) * 180) / Math.PI;
};
const worstAngle = (a, b) => {
  let worst = 0;
  for (let v = 0; v < a.length / 3; v++) worst = Math.max(worst, angleAtan2(vec(a, v), vec(b, v)));
  return worst;
};

// Each weighting written out per corner, plainly, with Math.atan2 for every angle: the
// reference the fast scatter loops are checked against.
function referenceNormals(positions, cells, weighting) {
  const sums = Array.from({ length: positions.length / 3 }, () => [0, 0, 0]);
  const sub = (p, q) => [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
  const dot = (p, q) => p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
  const cross = (p, q) => [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]];
  for (let c = 0; c < cells.length; c += 3) {
    const ids = [cells[c], cells[c + 1], cells[c + 2]];
    const p = ids.map((i) => vec(positions, i));
    const N = cross(sub(p[1], p[0]), sub(p[2], p[0]));
    const len = Math.hypot(...N);
    if (len === 0) continue;
    for (let k = 0; k < 3; k++) {
      const e1 = sub(p[(k + 1) % 3], p[k]), e2 = sub(p[(k + 2) % 3], p[k]);
      let w;
      if (weighting === 'unweighted') w = 1 / len;
      else if (weighting === 'area') w = 1;
      else if (weighting === 'angle') w = Math.atan2(Math.hypot(...cross(e1, e2)), dot(e1, e2)) / len;
      else w = 1 / (dot(e1, e1) * dot(e2, e2));
      for (let j = 0; j < 3; j++) sums[ids[k]][j] += w * N[j];
    }
  }
  return new Float64Array(sums.flatMap((n) => { const l = Math.hypot(...n); return n.map((x) => x / l); }));
}

describe('vertex-normal weightings', () => {
  // The welded cube: every corner touches its three faces through 2, 1, 1 or 2, 2, 1 of their
  // triangles (cube.js cuts each face along one diagonal; the diagonal's two ends get both
  // triangles of the face). Unweighted, the sum is x a + y b + z c for the axis normals a, b, c
  // and the triangle counts x, y, z, at acos((x + y + z) / (sqrt(x^2 + y^2 + z^2) sqrt 3)) from
  // the corner's diagonal: 19.47 deg for 2, 1, 1 and 15.79 deg for 2, 2, 1. Both triangles of a
  // face have the same area, so area weights count the same. A face's angles at the corner sum
  // to 90 deg however it is cut (45 + 45 or 90), and Max's weights to 1/4 (two 2 x 2sqrt2
  // corners at 1/8 each, or one 2 x 2 corner at 1/4), so angle and Max are exact everywhere.
  it('gives the cube corners 19.47 / 15.79 deg (unweighted, area) and the exact diagonal (angle, max)', () => {
    const { positions, cells } = cube();
    const fn = faceNormals(positions, cells);
    const seen = new Set();
    for (const weighting of WEIGHTINGS) {
      const n = vertexNormals(positions, cells, { weighting });
      for (let v = 0; v < 8; v++) {
        const counts = new Map();
        for (let f = 0; f < 12; f++) {
          if ([0, 1, 2].some((k) => cells[f * 3 + k] === v)) {
            const key = vec(fn, f).map(Math.round).join(',');
            counts.set(key, (counts.get(key) ?? 0) + 1);
          }
        }
        const c = [...counts.values()].sort();
        expect(c.length).toBe(3);
        const off = angleAtan2(vec(n, v), vec(positions, v));
        if (weighting === 'angle' || weighting === 'max') {
          expect(off).toBeLessThan(1e-5); // float32 rounding of the result
        } else {
          const expected = c.join(',') === '1,1,2' ? 19.47 : 15.79;
          expect(c.join(',') === '1,1,2' || c.join(',') === '1,2,2').toBe(true);
          expect(off).toBeCloseTo(expected, 2);
          seen.add(c.join(','));
        }
      }
    }
    expect([...seen].sort()).toEqual(['1,1,2', '1,2,2']); // cube.js has corners of both kinds
  });

  it.each(WEIGHTINGS)('%s matches the per-corner reference on the bunny (within 1e-4 deg)', async (weighting) => {
    // The reference sums in the same float64 but in another order, and with Math.atan2 for every
    // angle (the fast loop uses a series, good to 1e-11 rad, and pi minus two angles for the
    // third); the outputs are float32, which alone is 1e-5 deg: 1e-4 leaves room for both.
    const m = await bunny();
    const fast = vertexNormals(m.positions, m.cells, { weighting });
    expect(worstAngle(fast, referenceNormals(m.positions, m.cells, weighting))).toBeLessThan(1e-4);
  });

  it('weights by the corner angle to within 1e-9 rad, from needles to nearly flat corners', () => {
    // Two faces at vertex 0: face 1 in the plane z = 0 with angle t there (normal +z), face 2
    // in the plane x = 0 with a right angle there (normal +x). Angle-weighted, n_0 is
    // t (0, 0, 1) + (pi/2) (1, 0, 0), normalized: its direction in the xz plane is
    // atan2(t, pi/2). Float64 positions and output, so only the angle computation (a series,
    // and pi minus the other two for the largest corner) is measured.
    for (const t of [1e-6, 1e-3, 0.1, 0.5, 1, Math.PI / 4, Math.PI / 3, 1.5, Math.PI / 2, 2, 2.5, 3, Math.PI - 1e-3, Math.PI - 1e-6]) {
      const positions = new Float64Array([0, 0, 0, 1, 0, 0, Math.cos(t), Math.sin(t), 0, 0, 0, 1, 0, 1, 0]);
      const cells = new Uint32Array([0, 1, 2, 0, 4, 3]);
      const n = vertexNormals(positions, cells, { weighting: 'angle', out: new Float64Array(15) });
      expect(Math.abs(Math.atan2(n[2], n[0]) - Math.atan2(t, Math.PI / 2))).toBeLessThan(1e-9);
    }
  });

  it('area weights agree with three.js computeVertexNormals', async () => {
    // three sums the same unnormalized cross products, in float32; 1e-3 deg covers its rounding
    // on the bunny (valence about 6).
    const m = await bunny();
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(m.positions, 3));
    g.setIndex(new BufferAttribute(m.cells, 1));
    g.computeVertexNormals();
    expect(worstAngle(vertexNormals(m.positions, m.cells, { weighting: 'area' }), g.getAttribute('normal').array)).toBeLessThan(1e-3);
  });

  it('angle weights agree with the angle-normals package', async () => {
    // angle-normals weights by half the angle, from Heron's formula (atan2(r, s - a)); the
    // halving cancels in the normalization, Heron's rounding on the bunny's triangles stays
    // below 1e-3 deg.
    const m = await bunny();
    const nested = angleNormals(
      Array.from({ length: m.cells.length / 3 }, (_, f) => [...m.cells.subarray(f * 3, f * 3 + 3)]),
      Array.from({ length: m.positions.length / 3 }, (_, v) => [...m.positions.subarray(v * 3, v * 3 + 3)]),
    );
    expect(worstAngle(vertexNormals(m.positions, m.cells, { weighting: 'angle' }), nested.flat())).toBeLessThan(1e-3);
  });

  it.each(WEIGHTINGS)('%s: degenerate faces add nothing, an isolated vertex gets (0, 0, 0), never NaN', (weighting) => {
    // Triangle 0 is fine; triangle 1 repeats a vertex and is the only one using vertex 3;
    // triangle 2 is collinear; vertex 4 is unused; triangle 3 has a NaN corner (vertex 6).
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 5, 5, 5, 2, 2, 0, NaN, 0, 0]);
    const cells = new Uint32Array([0, 1, 2, 0, 3, 3, 0, 5, 5, 1, 2, 6]);
    const n = vertexNormals(positions, cells, { weighting });
    expect(n.every(Number.isFinite)).toBe(true);
    expect([...vec(n, 0)]).toEqual([0, 0, 1]);
    expect([...vec(n, 3)]).toEqual([0, 0, 0]);
    expect([...vec(n, 4)]).toEqual([0, 0, 0]);
    expect([...vec(n, 5)]).toEqual([0, 0, 0]);
    expect([...vec(n, 6)]).toEqual([0, 0, 0]);
  });

  it.each(WEIGHTINGS)('%s: the two sides of a sheet cancel, and each vertex falls back to its first face', (weighting) => {
    // A bent strip of 4 triangles with coordinates that float32 cannot hold exactly, listed
    // once each way round: every vertex's sum cancels to rounding, and the fallback is the unit
    // normal of the first (front) face that uses the vertex.
    const positions = new Float32Array([0.1, 0.2, 0.3, 1.7, 0.1, 0.3, 0.3, 1.9, 0.7, 1.9, 2.1, 1.3, 0.4, 3.3, 1.1, 2.2, 3.7, 2.9]);
    const front = [0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4];
    const back = [0, 2, 1, 1, 2, 3, 2, 4, 3, 3, 4, 5];
    const cells = new Uint32Array([...front, ...back]);
    const n = vertexNormals(positions, cells, { weighting });
    const fn = faceNormals(positions, cells);
    const firstFace = [0, 0, 0, 1, 2, 3];
    for (let v = 0; v < 6; v++) {
      expect(angleAtan2(vec(n, v), vec(fn, firstFace[v]))).toBeLessThan(1e-5);
    }
  });

  it('uses precomputed face normals when given, with the same result', () => {
    const m = sphere({ segments: 24, rings: 12 });
    const fn = faceNormals(m.positions, m.cells);
    expect(worstAngle(vertexNormals(m.positions, m.cells, { faceNormals: fn }), vertexNormals(m.positions, m.cells))).toBeLessThan(1e-5);
  });

  it('fills `out` when given and returns it: every vertex, the per-corner reference\'s normal', () => {
    for (const m of [cube(), sphere({ segments: 12, rings: 6 })]) {
      for (const weighting of WEIGHTINGS) {
        const out = new Float32Array(m.positions.length).fill(NaN); // a vertex left unwritten stays NaN
        expect(vertexNormals(m.positions, m.cells, { weighting, out })).toBe(out);
        expect(out.every(Number.isFinite)).toBe(true);
        expect(worstAngle(out, referenceNormals(m.positions, m.cells, weighting))).toBeLessThan(1e-4);
      }
    }
  });
});

// ---- Vertex normals against the true normals of the shapes that have them in closed form: the
// UV sphere (p / |p|), the torus (away from the centre circle) and the ellipsoid (the gradient
// (x/a^2, y/b^2, z/c^2)), for each weighting, at two resolutions.
// k sets the resolution: the sphere and ellipsoid have k rings and 2k segments (latitude and
// longitude steps of 180/k deg), the torus 2k segments around y and k sides around the tube
// (steps of 180/k and 360/k deg).
const SHAPES = {
  sphere: (k) => ({ mesh: sphere({ segments: 2 * k, rings: k }), spec: { shape: 'sphere' } }),
  torus: (k) => ({ mesh: torus({ radius: 1, tube: 0.25, segments: 2 * k, sides: k }), spec: { shape: 'torus', radius: 1 } }),
  ellipsoid: (k) => ({ mesh: ellipsoid({ radii: [1, 0.75, 0.5], segments: 2 * k, rings: k }), spec: { shape: 'ellipsoid', radii: [1, 0.75, 0.5] } }),
};
const errorOf = (shape, k, weighting) => {
  const { mesh, spec } = SHAPES[shape](k);
  return normalError(vertexNormals(mesh.positions, mesh.cells, { weighting }), mesh.positions, analyticNormal(spec));
};


describe('vertexNormals against the analytic normals', () => {

  // Max's weights are exact for a vertex whose neighbours lie on a sphere through it (Max 1999),
  // which every UV-sphere vertex's do; on these regular torus grids they measure exact too
  // (to 1e-13 deg with float64 positions). What is left is the float32 rounding of positions
  // and normals: 1e-3 deg is ten times the worst seen (1.1e-4 deg at k = 64).
  it.each([['sphere'], ['torus']])('max is exact on the %s at every resolution', (shape) => {
    for (const k of [8, 16, 32, 64]) {
      const e = errorOf(shape, k, 'max');
      expect(e.missing).toBe(0);
      expect(e.max).toBeLessThan(1e-3);
    }
  });

  // The other weightings are first order at their worst vertex (the sphere's and ellipsoid's
  // near the poles, where the triangles are thinnest and the fan is most uneven) and second
  // order on average. Bounds: the worst vertex within a quarter of the latitude step, 45/k deg
  // (the bound the lecture's average is held to in normals.test.js), and twice that on the
  // ellipsoid, whose triangles are stretched by up to the ratio of its radii, 2; and the mean
  // falling at least 3x when the step halves (second order would be 4x; area weights on the
  // sphere, the slowest, measure 3.3x from k = 16 to 32).
  const cases = [];
  for (const shape of Object.keys(SHAPES)) for (const weighting of WEIGHTINGS) if (!(weighting === 'max' && shape !== 'ellipsoid')) cases.push([shape, weighting]);
  it.each(cases)('%s, %s weights: worst vertex within 45/k deg (90/k on the ellipsoid), mean second order', (shape, weighting) => {
    const coarse = errorOf(shape, 16, weighting), fine = errorOf(shape, 32, weighting);
    const bound = shape === 'ellipsoid' ? 90 : 45;
    for (const [k, e] of [[16, coarse], [32, fine]]) {
      expect(e.missing).toBe(0);
      expect(e.count).toBeGreaterThan(0);
      expect(e.max).toBeLessThan(bound / k);
    }
    expect(fine.mean).toBeLessThan(coarse.mean / 3);
  });

});
