// The pixel probe: at the surface point under a pixel, what the lecture's equation sees and
// gives, term by term, for the frame's shading mode. It runs the reference rasterizer's own
// vertex stage (vertex-stage.js) on the three corners of the picked triangle and its fragment
// stage (fragment-stage.js) at the pick's barycentrics, in float64, so the probe and the
// reference agree by construction. Everything is in eye space, where the shaders light.
import { pickTriangle } from '../camera/pick.js';
import { pixelRay } from '../camera/rays.js';
import { faceNormals as computeFaceNormals } from '../mesh/normals.js';
import { incidence, halfway, phongReflection, normalize } from '../shading/lighting.js';
import { FLOAT64 } from './precision.js';
import { frameInverses } from './space.js';
import { shaderStage } from './shade.js';
import { vertexContext, vertexOut, flatColor } from './vertex-stage.js';
import { fragmentContext, fragmentColor } from './fragment-stage.js';

const ZERO = Object.freeze([0, 0, 0]);
const scaled = (I, f) => [f * I[0], f * I[1], f * I[2]];
const blend = (w, a, b, c) => [0, 1, 2].map((k) => w[0] * a[k] + w[1] * b[k] + w[2] * c[k]);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/**
 * Each light's i, r and h and its ambient, diffuse and specular terms at eye-space point p with
 * the normal n and view vector v the shader uses there (`varyings`: the interpolated per-light
 * vectors, as shade() takes them), in the stage's arithmetic and pitfalls.
 */
function lightTerms(stage, p, n, v, varyings = null) {
  const m = stage.material, ar = stage.ar;
  return stage.lights.map((L, k) => {
    if (L.type === 'ambient') return { type: 'ambient', ambient: m.ka.map((x, c) => x * L.Ia[c]), diffuse: ZERO, specular: ZERO };
    const { i, f } = incidence(L, p, ar, n, undefined, varyings?.lightDirs?.[k] ?? null);
    const h = varyings?.halfways?.[k] ? normalize([0, 0, 0], varyings.halfways[k], ar) : halfway([0, 0, 0], i, v, ar);
    const costheta = dot(i, n);
    const r = [2 * costheta * n[0] - i[0], 2 * costheta * n[1] - i[1], 2 * costheta * n[2] - i[2]];
    const Ia = L.type === 'directional' ? ZERO : scaled(L.Ia, f);
    return {
      type: L.type, i, r, h, costheta, attenuation: f,
      ambient: phongReflection([0, 0, 0], n, i, v, h, Ia, ZERO, ZERO, m, ar),
      diffuse: phongReflection([0, 0, 0], n, i, v, h, ZERO, scaled(L.Id, f), ZERO, m, ar),
      specular: phongReflection([0, 0, 0], n, i, v, h, ZERO, ZERO, scaled(L.Is, f), m, ar),
    };
  });
}

// The n and v a stage's shade() used (stage.n, stage.v hold them after the call).
const used = (stage) => ({ n: [...stage.n], v: [...stage.v] });

/**
 * Probe pixel (px, py) (row 0 at the top) of `frame`'s viewport: null where no triangle of
 * `mesh` is under its centre, else { mode, triangle, barycentric, point, evaluatedAt, normal,
 * view, lights: lightTerms, color, vertexColors and vertexTerms (Gouraud: the three colours
 * being interpolated, and each split into its terms) }, all in eye space. mesh = { positions,
 * cells, normals (vertex normals, as drawn), faceNormals (optional) }.
 */
export function probe(frame, mesh, px, py) {
  const { inverseProjection } = frameInverses(frame);
  const ray = pixelRay(inverseProjection, frame.width, frame.height, px, py);
  // Picking in eye space: the modelview takes the mesh there, as the GPU does.
  const hit = pickTriangle(mesh, frame.modelView, ray);
  if (!hit) return null;
  const stage = shaderStage(frame, FLOAT64);
  const vc = vertexContext(frame, frame.mode, stage, FLOAT64);
  const w = hit.barycentric;
  const out = { mode: frame.mode, point: hit.point, triangle: hit.triangle, barycentric: w };
  const color = [0, 0, 0];

  if (frame.mode === 'flat') {
    // flat.vert: lit once, at the face's (float32) centroid, with the face normal.
    const fn = mesh.faceNormals ?? computeFaceNormals(mesh.positions, mesh.cells);
    flatColor(vc, color, mesh.positions, mesh.cells, fn, hit.triangle);
    const p = [...vc.p];
    const { n, v } = used(stage);
    Object.assign(out, { evaluatedAt: p, normal: n, view: v, color, lights: lightTerms(stage, p, n, v) });
    return out;
  }

  // The vertex stage at the three corners, into a store of their own.
  const D = new Float64Array(3 * vc.S);
  const P = [], Ns = [];
  const gouraud = frame.mode === 'gouraud';
  if (gouraud) { out.vertexColors = []; out.vertexTerms = []; }
  for (let k = 0; k < 3; k++) {
    vertexOut(vc, D, k * vc.S, mesh.positions, mesh.normals, hit.vertices[k]);
    P.push([...vc.p]); Ns.push([...vc.n]);
    if (gouraud) {
      // gouraud.vert's colour at this corner, and its terms.
      out.vertexColors.push([...vc.c]);
      const { n, v } = used(stage);
      out.vertexTerms.push(lightTerms(stage, P[k], n, v));
    }
  }
  // The fragment stage with the pick's barycentrics: the surface's own, hence perspective-correct.
  const fc = fragmentContext(frame, vc, stage);
  fragmentColor(fc, color, D, 0, vc.S, 2 * vc.S, w[0], w[1], w[2]);
  if (gouraud) {
    out.color = color;
    // What Phong would compute at this pixel, for comparison (the caller says so).
    const p = blend(w, ...P);
    const n = normalize([0, 0, 0], blend(w, ...Ns));
    const v = normalize([0, 0, 0], [-p[0], -p[1], -p[2]]);
    Object.assign(out, { evaluatedAt: p, normal: n, view: v, lights: lightTerms(stage, p, n, v) });
    return out;
  }
  const p = [...fc.p];
  const u = used(stage);
  Object.assign(out, { evaluatedAt: p, normal: u.n, view: u.v, color, lights: lightTerms(stage, p, u.n, u.v, fc.varyings) });
  return out;
}
