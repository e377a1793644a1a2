// The four vertex-normal weightings: the cube's corners (where the triangulation matters),
// against independent implementations and the peers (three.js, angle-normals), and what they
// do with degenerate input.
import { describe, it, expect } from 'vitest';
import { BufferGeometry, BufferAttribute } from 'three';
import angleNormals from 'angle-normals';
import { cube, bunny, sphere, faceNormals, vertexNormals, WEIGHTINGS } from '../../src/index.js';

const vec = (arr, i) => [arr[i * 3], arr[i * 3 + 1], arr[i * 3 + 2]];
const angleDeg = (a, b) => {
  const c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  return (Math.atan2(Math.hypot(...c), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) * 180) / Math.PI;
};
const worstAngle = (a, b) => {
  let worst = 0;
  for (let v = 0; v < a.length / 3; v++) worst = Math.max(worst, angleDeg(vec(a, v), vec(b, v)));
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
        const off = angleDeg(vec(n, v), vec(positions, v));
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
      expect(angleDeg(vec(n, v), vec(fn, firstFace[v]))).toBeLessThan(1e-5);
    }
  });

  it('uses precomputed face normals when given, with the same result', () => {
    const m = sphere({ segments: 24, rings: 12 });
    const fn = faceNormals(m.positions, m.cells);
    expect(worstAngle(vertexNormals(m.positions, m.cells, { faceNormals: fn }), vertexNormals(m.positions, m.cells))).toBeLessThan(1e-5);
  });

  it('fills `out` when given and returns it', () => {
    const m = cube();
    const out = new Float32Array(24);
    for (const weighting of WEIGHTINGS) expect(vertexNormals(m.positions, m.cells, { weighting, out })).toBe(out);
  });
});
