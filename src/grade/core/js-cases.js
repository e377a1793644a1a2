// The cases a JavaScript exercise is graded on, made from their descriptions in exercise.json
// with a seeded generator, so every run (and the page) calls the functions with the same input.
//
//   { "name": ..., "mesh": { "shape": "sphere", "segments": 12, "rings": 6 } }   a lab mesh
//   { "name": ..., "generate": "triangles", "seed": 7, "count": 40 }             a soup of random triangles
//   { "name": ..., "generate": "bumpy", "seed": 3, "segments": 10, "rings": 6 }  a sphere with its vertices pushed in and out: faces of many sizes
//   { "name": ..., "generate": "degenerate", "seed": 5 }                        zero-area triangles (repeated and collinear corners), an unused vertex
//   { "name": ..., "generate": "cameras", "seed": 11, "count": 12 }             random look-at cameras (eye, at, up)
//   { "name": ..., "call": [[1, 2, 3], [1, 2, 3], [0, 1, 0]], "expect": "throws" }  one call whose right answer is an Error
//
// A case becomes a list of calls (the arguments of each) that travel as JSON to the sandbox;
// encodeArgs/decodeArgs turn typed arrays into plain data and back.
import { sphere } from '../../mesh/sphere.js';
import { cube } from '../../mesh/cube.js';
import { torus } from '../../mesh/torus.js';
import { ellipsoid } from '../../mesh/ellipsoid.js';

/** mulberry32: the same seed, the same numbers. */
export function seeded(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const SHAPES = {
  sphere: (m) => sphere({ segments: m.segments ?? 16, rings: m.rings ?? 8, radius: m.radius ?? 1 }),
  cube: () => cube(),
  torus: (m) => torus({ radius: m.radius, tube: m.tube, segments: m.segments, sides: m.sides }),
  ellipsoid: (m) => ellipsoid({ radii: m.radii, segments: m.segments, rings: m.rings }),
};

function triangles(random, count) {
  const positions = new Float32Array(count * 9);
  for (let k = 0; k < positions.length; k++) positions[k] = random() * 4 - 2;
  const cells = new Uint32Array(count * 3);
  for (let k = 0; k < cells.length; k++) cells[k] = k;
  return { positions, cells };
}

function bumpy(random, segments, rings) {
  const m = sphere({ segments, rings });
  const P = m.positions;
  for (let v = 0; v < P.length; v += 3) {
    const r = 0.6 + 0.8 * random();
    P[v] *= r; P[v + 1] *= r; P[v + 2] *= r;
    P[v] += (random() - 0.5) * 0.2; P[v + 1] += (random() - 0.5) * 0.2; P[v + 2] += (random() - 0.5) * 0.2;
  }
  return m;
}

// A fan of good triangles around vertex 0, plus: a triangle with a repeated corner, one with
// three collinear corners, one with all three corners equal, and a vertex no face uses.
function degenerate(random) {
  const ring = 6;
  const pos = [0, 0, 0.2 * random()];
  for (let k = 0; k < ring; k++) {
    const a = (2 * Math.PI * k) / ring + 0.3 * random();
    pos.push(Math.cos(a), Math.sin(a), 0.3 * (random() - 0.5));
  }
  const cells = [];
  for (let k = 0; k < ring; k++) cells.push(0, 1 + k, 1 + ((k + 1) % ring));
  const base = pos.length / 3;
  const x = random();
  pos.push(x, 2, 0, x + 1, 2, 0, x + 2, 2, 0); // collinear: base, base+1, base+2
  pos.push(5, 5, 5); // base + 3: unused by any face
  cells.push(1, 2, 2); // a repeated corner
  cells.push(base, base + 1, base + 2); // collinear corners
  cells.push(3, 3, 3); // one point
  return { positions: new Float32Array(pos), cells: new Uint32Array(cells) };
}

function cameras(random, count) {
  const calls = [];
  const r = (s) => (random() * 2 - 1) * s;
  while (calls.length < count) {
    const eye = [r(6), r(6), r(6)], at = [r(2), r(2), r(2)], up = [r(1), 1 + r(0.5), r(1)];
    const d = [eye[0] - at[0], eye[1] - at[1], eye[2] - at[2]];
    const c = [up[1] * d[2] - up[2] * d[1], up[2] * d[0] - up[0] * d[2], up[0] * d[1] - up[1] * d[0]];
    if (Math.hypot(...d) < 0.5 || Math.hypot(...c) < 0.3 * Math.hypot(...d) * Math.hypot(...up)) continue; // keep clear of the degenerate ones
    calls.push([eye, at, up]);
  }
  return calls;
}

/**
 * The calls of one case: { calls: [args...], expect: 'values' | 'throws', about }. `about(k)`
 * describes call k's input for a message ("camera 3: eye (...)"). Throws on a bad case entry.
 */
export function caseCalls(spec, { args = 'mesh' } = {}) {
  if (spec.call) return { calls: [spec.call], expect: spec.expect === 'throws' ? 'throws' : 'values' };
  const random = seeded(spec.seed ?? 1);
  if (args === 'camera') {
    if (spec.generate !== 'cameras') throw new Error(`case "${spec.name}": a camera function's case needs "generate": "cameras" or a "call"`);
    return { calls: cameras(random, spec.count ?? 10), expect: 'values' };
  }
  let mesh;
  if (spec.mesh) {
    const make = SHAPES[spec.mesh.shape];
    if (!make) throw new Error(`case "${spec.name}": mesh.shape must be one of ${Object.keys(SHAPES).join(', ')}`);
    mesh = make(spec.mesh);
  } else if (spec.generate === 'triangles') mesh = triangles(random, spec.count ?? 32);
  else if (spec.generate === 'bumpy') mesh = bumpy(random, spec.segments ?? 10, spec.rings ?? 6);
  else if (spec.generate === 'degenerate') mesh = degenerate(random);
  else throw new Error(`case "${spec.name}": needs "mesh", "generate" (triangles, bumpy, degenerate, cameras) or "call"`);
  return { calls: [[mesh.positions, mesh.cells]], expect: 'values', mesh };
}

/** Arguments as JSON-ready data: typed arrays become { typed, data }. */
export function encodeArgs(args) {
  return args.map((a) => (ArrayBuffer.isView(a) ? { typed: a.constructor.name, data: Array.from(a) } : a));
}
