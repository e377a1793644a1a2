// The JS rasterizer (src/reference/rasterize.js) against expectations worked out apart from it:
// which pixel centres a shape covers (and the tie rule headless-gl showed: see the first test),
// the true surface point of each pixel from a float64 ray through its centre, the equation at
// that point, clipping by the planes the camera defines, and the program's halfway switch.
import { describe, it, expect } from 'vitest';
import { mat4, vec3, vec4 } from 'gl-matrix';
import { readScene } from '../../src/scene/scene.js';
import { cube } from '../../src/mesh/cube.js';
import { sphere } from '../../src/mesh/sphere.js';
import { lighting, clamp01 } from '../../src/shading/lighting.js';
import { rasterize } from '../../src/reference/rasterize.js';
import { lastIn, firstIn } from '../../src/reference/rasterize.js';
import { sceneDefines } from '../../src/shading/program-features.js';
import { pixelRay } from '../helpers/rays.js';
import { rng } from '../helpers/rng.js';

const M = () => new Float64Array(16);

// An orthographic camera that maps world (x, y) to window (x, y) of a W x H viewport, y up:
// WebGL's window coordinates, where pixel (i, j) has its centre at (i + 0.5, j + 0.5).
function windowScene(W, H) {
  return readScene({
    mesh: { shape: 'cube' },
    camera: { eye: [0, 0, 1], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'orthographic', left: 0, right: W, bottom: 0, top: H, near: 0.1, far: 10 } },
    material: { ka: [1, 1, 1], kd: [0, 0, 0], ks: [0, 0, 0], alpha: 1 },
    lights: [{ type: 'ambient', Ia: [1, 1, 1] }],
  });
}
const meshOf = (tris) => ({ positions: new Float32Array(tris.flat().flatMap(([x, y]) => [x, y, 0])), cells: Uint32Array.from(tris.flatMap((_, k) => [3 * k, 3 * k + 1, 3 * k + 2])) });
// Coverage with GL's row order (j = 0 at the bottom), from an image with row 0 at the top.
const covered = (img, i, j) => img.coverage[(img.height - 1 - j) * img.width + i] === 1;

describe('rasterization rules', () => {
  const W = 8, H = 8;
  const scene = windowScene(W, H);

  it('covers the pixel centres of [2.5, 5.5)^2 for the square with corners on pixel centres', () => {
    // What headless-gl (ANGLE on Mesa) draws for this square, edges through pixel centres:
    // columns 2, 3, 4 and GL rows 2, 3, 4: a centre on the left or the bottom edge is inside,
    // on the right or the top edge outside.
    const img = rasterize(scene, meshOf([[[2.5, 2.5], [5.5, 2.5], [5.5, 5.5]], [[2.5, 2.5], [5.5, 5.5], [2.5, 5.5]]]), { width: W, height: H, mode: 'flat' });
    for (let j = 0; j < H; j++) for (let i = 0; i < W; i++) expect(covered(img, i, j), `pixel ${i}, ${j}`).toBe(i >= 2 && i <= 4 && j >= 2 && j <= 4);
  });

  it('draws every pixel centre on an edge shared by two triangles exactly once, in every direction', () => {
    // A fan of 8 triangles about the pixel centre (4.5, 4.5), with spokes through pixel centres
    // horizontally, vertically and diagonally, and both windings.
    const c = [4.5, 4.5];
    const rim = [[7.5, 4.5], [7.5, 7.5], [4.5, 7.5], [1.5, 7.5], [1.5, 4.5], [1.5, 1.5], [4.5, 1.5], [7.5, 1.5]];
    const tris = rim.map((p, k) => (k % 2 ? [c, p, rim[(k + 1) % 8]] : [c, rim[(k + 1) % 8], p]));
    const count = new Uint8Array(W * H);
    for (const t of tris) {
      const img = rasterize(scene, meshOf([t]), { width: W, height: H, mode: 'flat' });
      for (let k = 0; k < W * H; k++) count[k] += img.coverage[k];
    }
    const all = rasterize(scene, meshOf(tris), { width: W, height: H, mode: 'flat' });
    for (let j = 0; j < H; j++) {
      for (let i = 0; i < W; i++) {
        const k = (H - 1 - j) * W + i;
        // Inside the square [1.5, 7.5)^2, half-open as above: once each; outside: never.
        const want = i >= 1 && i <= 6 && j >= 1 && j <= 6 ? 1 : 0;
        expect(count[k], `pixel ${i}, ${j}`).toBe(want);
        expect(all.coverage[k]).toBe(want);
      }
    }
  });

  it('covers exactly the centres inside a triangle, ties by the rule, for 600 random triangles (exact integer arithmetic)', () => {
    // Vertices on the 1/256 grid of the snapping (half of them on pixel centres, so centres
    // fall on edges of every slope), some beyond the viewport. Scaled by 512, every vertex and
    // centre is an integer and the edge functions are exact: the coverage worked out here has
    // no rounding at all, and the rasterizer's floats are exact for these sizes too, so the two
    // must agree on every pixel, whatever shortcut the rasterizer takes to find a row's run.
    const S = 64;
    const ortho = windowScene(S, S);
    const rand = rng(31);
    const coord = (onCentre) => (onCentre ? Math.floor(rand() * 80) - 8 + 0.5 : Math.round((rand() * 80 - 8) * 256) / 256);
    let covered = 0, ties = 0;
    const wrong = [];
    for (let t = 0; t < 600; t++) {
      const onCentre = t % 2 === 0;
      const tri = [0, 1, 2].map(() => [coord(onCentre), coord(onCentre)]);
      const img = rasterize(ortho, meshOf([tri]), { width: S, height: S, mode: 'flat' });
      let [a, b, c] = tri.map(([x, y]) => [x * 512, y * 512]);
      const area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      if (area < 0) [b, c] = [c, b];
      const edges = [[a, b], [b, c], [c, a]].map(([p, q]) => ({ p, dx: q[0] - p[0], dy: q[1] - p[1] }));
      for (let j = 0; j < S; j++) {
        for (let i = 0; i < S; i++) {
          const X = i * 512 + 256, Y = j * 512 + 256;
          const inside = area !== 0 && edges.every(({ p, dx, dy }) => {
            const e = dx * (Y - p[1]) - dy * (X - p[0]);
            if (e === 0) ties++;
            // On the edge: the pixel belongs to the triangle when the edge is a left one
            // (going down) or a bottom one (going right), in y-up window coordinates.
            return e > 0 || (e === 0 && (dy < 0 || (dy === 0 && dx > 0)));
          });
          if (inside) covered++;
          if (img.coverage[(S - 1 - j) * S + i] !== (inside ? 1 : 0)) wrong.push(`triangle ${t} ${JSON.stringify(tri)}, pixel ${i}, ${j}: ${inside ? 'inside' : 'outside'}`);
        }
      }
    }
    expect(wrong.slice(0, 5)).toEqual([]);
    expect(covered).toBeGreaterThan(50000);
    expect(ties).toBeGreaterThan(1000);
  });

  it('keeps the nearer of two overlapping triangles, whichever is drawn first', () => {
    const near = [[1, 1, 0.5], [7, 1, 0.5], [4, 7, 0.5]], far = [[1, 7, -0.5], [4, 1, -0.5], [7, 7, -0.5]]; // both counter-clockwise: normal +z
    const mesh = (a, b) => ({ positions: new Float32Array([...a.flat(), ...b.flat()]), cells: new Uint32Array([0, 1, 2, 3, 4, 5]) });
    // A point light over the centre with 1/d^2 falloff tells the two apart: at pixel (4, 4),
    // centre (4.5, 4.5), the near triangle is 0.2 below it (25, clamped to 1), the far one 1.2
    // (1 / 1.44 = 0.694).
    const lit = readScene({ ...scene, material: { ka: [0, 0, 0], kd: [1, 1, 1], ks: [0, 0, 0], alpha: 1 }, lights: [{ type: 'point', position: [4.5, 4.5, 0.7], Id: [1, 1, 1], attenuation: [0, 0, 1] }] });
    const a = rasterize(lit, mesh(near, far), { width: W, height: H, mode: 'phong' });
    const b = rasterize(lit, mesh(far, near), { width: W, height: H, mode: 'phong' });
    expect(a.data).toEqual(b.data);
    expect(a.color[((H - 1 - 4) * W + 4) * 3]).toBe(1);
    const farAlone = rasterize(lit, mesh(far, far), { width: W, height: H, mode: 'phong' });
    expect(farAlone.color[((H - 1 - 4) * W + 4) * 3]).toBeCloseTo(1 / 1.44, 12);
  });

  it('keeps the first of two triangles at the same depth (GL\'s LESS: a tie does not overwrite)', () => {
    // The same triangle twice, and two coplanar ones overlapping: every tied pixel keeps the
    // face drawn first, as the GPU's depth test LESS does.
    const t = [[1, 1, 0.25], [7, 1, 0.25], [4, 7, 0.25]], u = [[1, 7, 0.25], [4, 1, 0.25], [7, 7, 0.25]];
    const mesh = (a, b) => ({ positions: new Float32Array([...a.flat(), ...b.flat()]), cells: new Uint32Array([0, 1, 2, 3, 4, 5]) });
    const flat = (m) => rasterize(scene, m, { width: W, height: H, mode: 'flat' });
    for (const [a, b] of [[t, t], [t, u], [u, t]]) {
      const img = flat(mesh(a, b)), onlyA = flat(mesh(a, a)), onlyB = flat(mesh(b, b));
      let tied = 0;
      for (let j = 0; j < H; j++) {
        for (let i = 0; i < W; i++) {
          const f = img.fragmentAt(i, H - 1 - j);
          if (covered(onlyA, i, j)) {
            expect(f.face, `pixel (${i}, ${j})`).toBe(0);
            if (covered(onlyB, i, j)) tied++;
          } else if (covered(onlyB, i, j)) {
            expect(f.face, `pixel (${i}, ${j})`).toBe(1);
          } else {
            expect(f).toBeNull();
          }
        }
      }
      expect(tied).toBeGreaterThan(5);
    }
  });
});

describe("a row's run of columns for one edge (lastIn, firstIn)", () => {
  // The edge test as the rasterizer states it: e = r - dy (px - ex) at the centre px = i + 0.5,
  // inside when e > 0, and on the edge when the edge owns its ties.
  const passes = (r, dy, ex, own, i) => { const e = r - dy * (i + 0.5 - ex); return e > 0 || (e === 0 && own); };
  // Edges whose zero crossing lies among the columns, at magnitudes where ex + r / dy rounds
  // (vertices up to 2^52 pixels away, as a clipped triangle's may be): the crossing guessed
  // from the division can be a column off, and only the tests past it find the true end.
  const rand = rng(5);
  const edges = Array.from({ length: 4000 }, (_, k) => {
    const ex = (rand() < 0.5 ? -1 : 1) * 2 ** (10 + rand() * 42) + Math.floor(rand() * 8) / 8;
    const dy = (k % 2 ? -1 : 1) * 2 ** (-8 + rand() * 20);
    const cross = Math.floor(rand() * 64) + Math.floor(rand() * 4) / 4; // where e is 0, roughly
    return { ex, dy, r: dy * (cross - ex), own: rand() < 0.5 };
  });
  const lo = 0, hi = 63;

  it('no column beyond the bound passes, and the bound is the true end (dy > 0: the last column; dy < 0: the first)', () => {
    let guessWrong = 0;
    for (const { ex, dy, r, own } of edges) {
      const pass = Array.from({ length: hi + 1 }, (_, i) => passes(r, dy, ex, own, i));
      if (dy > 0) {
        const last = pass.lastIndexOf(true); // -1: none passes
        const c = lastIn(r, dy, ex, own, lo, hi);
        expect(pass.slice(c + 1).includes(true), `edge ${JSON.stringify({ ex, dy, r, own })}`).toBe(false);
        expect(c).toBeLessThanOrEqual(hi);
        expect(c - Math.max(last, lo - 1)).toBeLessThanOrEqual(1);
        const guess = Math.floor(ex + r / dy - 0.5);
        if (guess >= lo && guess < hi && pass[guess + 1]) guessWrong++;
      } else {
        const first = pass.indexOf(true); // -1: none passes
        const c = firstIn(r, dy, ex, own, lo, hi);
        expect(pass.slice(0, c).includes(true), `edge ${JSON.stringify({ ex, dy, r, own })}`).toBe(false);
        expect((first < 0 ? hi + 1 : first) - c).toBeLessThanOrEqual(1);
        expect(c).toBeGreaterThanOrEqual(lo);
        expect(c).toBeLessThanOrEqual(hi + 1);
        const guess = Math.ceil(ex + r / dy - 0.5);
        if (guess > lo && guess <= hi && pass[guess - 1]) guessWrong++;
      }
    }
    // The rounding really does mislead the guess here (else the test would prove nothing).
    expect(guessWrong).toBeGreaterThan(20);
  });

  it('ends when the guess is infinite or NaN, with a bound still true', () => {
    for (const [r, dy] of [[-1e308, 1e-300], [1e308, 1e-300], [NaN, 1], [Infinity, 1], [-Infinity, 1]]) {
      const c = lastIn(r, dy, 0, false, lo, hi);
      const pass = Array.from({ length: hi + 1 }, (_, i) => passes(r, dy, 0, false, i));
      expect(pass.slice(c + 1).includes(true)).toBe(false);
      const d = firstIn(r, -dy, 0, true, lo, hi);
      const passNeg = Array.from({ length: hi + 1 }, (_, i) => passes(r, -dy, 0, true, i));
      expect(passNeg.slice(0, d).includes(true)).toBe(false);
    }
  });
});

// The float64 world ray through a pixel's centre (src/camera/rays.js, gl-matrix alone).
const worldRay = pixelRay;

describe('perspective-correct interpolation, on one triangle seen at a slant', () => {
  // The triangle of tests/fixtures/triangle.obj (z = 0, normal +z), in perspective from the
  // side and above, so depth varies a lot across it: screen-linear weights would be wrong.
  const SIZE = 48;
  const verts = [[-1, -0.875, 0], [1, -0.875, 0], [0, 1, 0]]; // exact in float32, as uploaded
  const mesh = { positions: new Float32Array(verts.flat()), cells: new Uint32Array([0, 1, 2]) };
  const scene = readScene({
    mesh: { shape: 'cube' },
    camera: { eye: [0.4, -2.2, 1.2], at: [0, 0.1, 0], up: [0, 0, 1], projection: { type: 'perspective', fovy: 60, near: 0.1, far: 10 } },
    material: { ka: [0.2, 0.2, 0.2], kd: [0.6, 0.6, 0.6], ks: [0.8, 0.8, 0.8], alpha: 12 },
    lights: [{ type: 'point', position: [0.3, -0.3, 0.8], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0, 0.5] }],
  });
  const colorAt = (p) => {
    const v = vec3.normalize([], vec3.sub([], scene.camera.eye, p));
    return clamp01([], lighting([], scene.lights, scene.material, p, [0, 0, 1], v));
  };
  // The pixel's point on the plane z = 0, and its barycentric coordinates in the triangle.
  const hits = [];
  for (let py = 0; py < SIZE; py++) {
    for (let px = 0; px < SIZE; px++) {
      const r = worldRay(scene, SIZE, SIZE, px, py);
      const t = -r.origin[2] / r.dir[2];
      const p = vec3.scaleAndAdd([], r.origin, r.dir, t);
      const [a, b, c] = verts;
      const d = (b[1] - c[1]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[1] - c[1]);
      const l0 = ((b[1] - c[1]) * (p[0] - c[0]) + (c[0] - b[0]) * (p[1] - c[1])) / d;
      const l1 = ((c[1] - a[1]) * (p[0] - c[0]) + (a[0] - c[0]) * (p[1] - c[1])) / d;
      const l = [l0, l1, 1 - l0 - l1];
      if (Math.min(...l) > 1e-6) hits.push({ k: py * SIZE + px, p, l });
    }
  }

  it('Phong: each pixel is the equation at the true point of the plane (float64, to 1e-12)', () => {
    const img = rasterize(scene, mesh, { width: SIZE, height: SIZE, mode: 'phong' });
    expect(hits.length).toBeGreaterThan(300);
    const view = mat4.lookAt(M(), scene.camera.eye, scene.camera.at, scene.camera.up);
    for (const h of hits) {
      expect(img.coverage[h.k]).toBe(1);
      const want = colorAt(h.p);
      for (let c = 0; c < 3; c++) expect(Math.abs(img.color[h.k * 3 + c] - want[c])).toBeLessThan(1e-12);
      // The probe: the interpolated eye-space position is the true point, seen from the eye.
      const f = img.fragmentAt(h.k % SIZE, Math.floor(h.k / SIZE));
      const eye = vec4.transformMat4([], [...h.p, 1], view);
      expect(f.face).toBe(0);
      expect(vec3.distance(f.p, eye)).toBeLessThan(1e-12);
    }
    expect(img.fragmentAt(0, 0)).toBeNull(); // a corner: background
  });

  it('Gouraud: each pixel blends the vertex colours by the true point\'s barycentrics', () => {
    const img = rasterize(scene, mesh, { width: SIZE, height: SIZE, mode: 'gouraud' });
    const C = verts.map(colorAt);
    let worst = 0;
    for (const h of hits) {
      const want = [0, 1, 2].map((c) => h.l[0] * C[0][c] + h.l[1] * C[1][c] + h.l[2] * C[2][c]);
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(img.color[h.k * 3 + c] - want[c]));
    }
    expect(worst).toBeLessThan(1e-12);
  });
});

describe('culling and clipping', () => {
  it('culls the back faces of a mirrored closed mesh, not its front faces (front face CW)', () => {
    // Diffuse light from a direction only: each face's colour depends on its normal alone, and
    // x -> -x maps the cube onto itself, so the mirrored cube must look exactly the same.
    const base = { mesh: { shape: 'cube' }, camera: { eye: [2, 3, 5] }, material: { ka: [0.1, 0.1, 0.1], kd: [0.8, 0.8, 0.8], ks: [0, 0, 0], alpha: 1 }, lights: [{ type: 'directional', direction: [-1, -2, -3], Id: [1, 1, 1], Is: [0, 0, 0] }] };
    const plain = rasterize(readScene(base), cube(), { width: 64, height: 64, mode: 'flat' });
    const mirrored = rasterize(readScene({ ...base, transform: { scale: [-1, 1, 1] } }), cube(), { width: 64, height: 64, mode: 'flat' });
    expect(new Set(Array.from({ length: 64 * 64 }, (_, k) => plain.data[k * 4])).size).toBeGreaterThan(3); // three lit faces and the background
    expect(mirrored.data).toEqual(plain.data);
  });

  it('clips at the near and far planes: a floor running behind the eye and out of range', () => {
    // The plane y = -0.5 from z = +5 (behind the eye at the origin) to z = -20, far = 10: its
    // triangles cross both planes. A pixel is covered where its ray meets the floor at a depth
    // (distance along -z) in [near, far].
    const SIZE = 40;
    const scene = readScene({
      mesh: { shape: 'cube' },
      camera: { eye: [0, 0, 0], at: [0, 0, -1], up: [0, 1, 0], projection: { type: 'perspective', fovy: 70, near: 0.1, far: 10 } },
      material: { ka: [1, 1, 1], kd: [0, 0, 0], ks: [0, 0, 0], alpha: 1 },
      lights: [{ type: 'ambient', Ia: [0.5, 0.5, 0.5] }],
    });
    const mesh = { positions: new Float32Array([-8, -0.5, 5, 8, -0.5, 5, 8, -0.5, -20, -8, -0.5, -20]), cells: new Uint32Array([0, 1, 2, 0, 2, 3]) };
    const img = rasterize(scene, mesh, { width: SIZE, height: SIZE, mode: 'gouraud' });
    let checked = 0;
    for (let py = 0; py < SIZE; py++) {
      for (let px = 0; px < SIZE; px++) {
        const r = worldRay(scene, SIZE, SIZE, px, py);
        const t = r.dir[1] < 0 ? (-0.5 - r.origin[1]) / r.dir[1] : -1;
        const p = vec3.scaleAndAdd([], r.origin, r.dir, t);
        const depth = -p[2];
        if (t > 0 && Math.abs(depth - 10) < 1e-3) continue; // on the far plane's edge: either way
        const want = t > 0 && depth >= 0.1 && depth <= 10 && Math.abs(p[0]) < 8;
        expect(img.coverage[py * SIZE + px] === 1, `pixel ${px}, ${py}`).toBe(want);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(1500);
    expect(img.coverage.reduce((a, b) => a + b, 0)).toBeGreaterThan(400);
  });
});

describe('the halfway switch', () => {
  it('interpolates h exactly where the generated Phong program has HALFWAY_VARYINGS', () => {
    // The rule lives in one place (program-features.js); what is checked here is that the
    // rasterizer acts on it: its 'varyings' image (h interpolated where the program does) differs
    // from its 'fragment' image (h per fragment) exactly when the program interpolates h.
    const point = { type: 'point', position: [1, 1, 1] };
    const coarse = sphere({ segments: 8, rings: 4 });
    const cases = [
      [{ specular: 'blinn-phong' }, [point]],
      [{ specular: 'phong' }, [point]],
      [{ specular: 'blinn-phong', ks: [0, 0, 0] }, [point]],
      [{ specular: 'blinn-phong' }, [{ type: 'ambient' }]],
      [{ specular: 'blinn-phong' }, Array(6).fill(point)],
      [{ specular: 'blinn-phong' }, Array(7).fill(point)],
      [{ specular: 'blinn-phong' }, [point, { type: 'directional', direction: [0, 0, -1] }, { type: 'ambient' }]],
    ];
    let interpolating = 0;
    for (const [material, lights] of cases) {
      const scene = readScene({ material: { alpha: 40, ...material }, lights });
      for (const mode of ['flat', 'gouraud', 'phong']) {
        const size = { width: 40, height: 40, mode };
        const a = rasterize(scene, coarse, { ...size, halfway: 'varyings' }).color;
        const b = rasterize(scene, coarse, { ...size, halfway: 'fragment' }).color;
        const differs = a.some((x, k) => Math.abs(x - b[k]) > 1e-9);
        const interpolates = sceneDefines(scene, mode).HALFWAY_VARYINGS > 0;
        expect(differs, `${mode} ${JSON.stringify(material)} ${lights.length} lights`).toBe(interpolates);
        if (interpolates) interpolating++;
      }
    }
    expect(interpolating).toBe(3); // one light, six lights, point + directional (+ ambient)
  });
});
