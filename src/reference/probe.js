// The pixel probe: at the surface point under a pixel, what the lecture's equation sees and
// gives, term by term, for the frame's shading mode. It reads the frame the GPU draws with
// (src/shading/frame.js: matrices, eye-space lights, the program's defines and pitfalls) and evaluates
// each stage as the reference rasterizer does (src/reference/shade.js over the JS twin,
// src/shading/lighting.js), so the probe, the reference and the GPU agree by construction. Everything is
// in eye space, where the shaders light (the camera at the origin, looking down -z).
import { pickTriangle } from '../camera/pick.js';
import { pixelRay } from '../camera/rays.js';
import { faceNormals as computeFaceNormals } from '../mesh/normals.js';
import { incidence, halfway, phongReflection, normalize, clamp01 } from '../shading/lighting.js';
import { FLOAT64 } from './precision.js';
import { frameInverses } from './space.js';
import { shaderStage, shade } from './shade.js';

const ZERO = Object.freeze([0, 0, 0]);
const scaled = (I, f) => [f * I[0], f * I[1], f * I[2]];
const mat3MulVec = (N, a) => [N[0] * a[0] + N[3] * a[1] + N[6] * a[2], N[1] * a[0] + N[4] * a[1] + N[7] * a[2], N[2] * a[0] + N[5] * a[1] + N[8] * a[2]];
const mat4MulPoint = (M, a) => [M[0] * a[0] + M[4] * a[1] + M[8] * a[2] + M[12], M[1] * a[0] + M[5] * a[1] + M[9] * a[2] + M[13], M[2] * a[0] + M[6] * a[1] + M[10] * a[2] + M[14]];
const blend = (w, a, b, c) => [0, 1, 2].map((k) => w[0] * a[k] + w[1] * b[k] + w[2] * c[k]);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/**
 * Each light's i, r and h and its ambient, diffuse and specular terms at eye-space point p with
 * the normal n and view vector v the shader uses there (`varyings`: the interpolated per-light
 * vectors, as shade() takes them), in the stage's arithmetic and pitfalls.
 */
export function lightTerms(stage, p, n, v, varyings = null) {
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

// phong.vert's unit vector from eye point p towards source j of the frame.
function toSource(frame, j, p) {
  const S = frame.lights.sources, o = 4 * j, w = S[o + 3];
  return normalize([0, 0, 0], [S[o] - w * p[0], S[o + 1] - w * p[1], S[o + 2] - w * p[2]]);
}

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
  const MV = frame.modelView, N = frame.normalMatrix;
  const vertexOf = (k) => mesh.positions.subarray(hit.vertices[k] * 3, hit.vertices[k] * 3 + 3);
  const normalOf = (k) => mesh.normals.subarray(hit.vertices[k] * 3, hit.vertices[k] * 3 + 3);
  const w = hit.barycentric;
  const out = { mode: frame.mode, point: hit.point, triangle: hit.triangle, barycentric: w };
  const color = [0, 0, 0];

  if (frame.mode === 'flat') {
    // flat.vert: lit once, at the face's (float32) centroid, with the face normal.
    const P = [0, 1, 2].map(vertexOf);
    const centroid = [0, 1, 2].map((c) => Math.fround((P[0][c] + P[1][c] + P[2][c]) / 3));
    const fn = mesh.faceNormals ?? computeFaceNormals(mesh.positions, mesh.cells);
    const p = mat4MulPoint(MV, centroid);
    shade(color, stage, p, mat3MulVec(N, fn.subarray(hit.triangle * 3, hit.triangle * 3 + 3)));
    const { n, v } = used(stage);
    Object.assign(out, { evaluatedAt: p, normal: n, view: v, color, lights: lightTerms(stage, p, n, v) });
    return out;
  }

  const P = [0, 1, 2].map((k) => mat4MulPoint(MV, vertexOf(k)));
  const Ns = [0, 1, 2].map((k) => mat3MulVec(N, normalOf(k)));
  if (frame.mode === 'gouraud') {
    // gouraud.vert at each corner (clamped there), then the rasterizer's perspective-correct
    // blend: the pick's barycentrics are the surface's own, hence perspective-correct.
    out.vertexColors = [];
    out.vertexTerms = [];
    for (let k = 0; k < 3; k++) {
      const c = shade([0, 0, 0], stage, P[k], Ns[k]);
      out.vertexColors.push(c);
      const { n, v } = used(stage);
      out.vertexTerms.push(lightTerms(stage, P[k], n, v));
    }
    out.color = blend(w, ...out.vertexColors);
    if (!stage.clamp) clamp01(out.color, out.color); // the framebuffer clamps unclamped corners' blend
    // What Phong would compute at this pixel, for comparison (the caller says so).
    const p = blend(w, ...P);
    const n = normalize([0, 0, 0], blend(w, ...Ns));
    const v = normalize([0, 0, 0], [-p[0], -p[1], -p[2]]);
    Object.assign(out, { evaluatedAt: p, normal: n, view: v, lights: lightTerms(stage, p, n, v) });
    return out;
  }

  // Phong: phong.vert's varyings at the corners, interpolated, then phong.frag.
  const d = frame.program.defines;
  const Ls = frame.lights;
  const srcLights = [...Ls.point, ...Ls.spot, ...Ls.directional];
  const p = blend(w, ...P);
  const n = blend(w, ...Ns);
  let varyings = null;
  if (d.HALFWAY_VARYINGS || d.PITFALL_NO_RENORMALIZE) {
    varyings = { halfways: null, lightDirs: null, view: null };
    const V = P.map((q) => normalize([0, 0, 0], [-q[0], -q[1], -q[2]]));
    if (d.HALFWAY_VARYINGS) {
      varyings.halfways = Ls.list.map(() => null);
      for (let j = 0; j < d.HALFWAY_VARYINGS; j++) {
        const hs = P.map((q, k) => halfway([0, 0, 0], toSource(frame, j, q), V[k]));
        varyings.halfways[srcLights[j].index] = blend(w, ...hs);
      }
    }
    if (d.PITFALL_NO_RENORMALIZE) {
      varyings.view = blend(w, ...V);
      if (d.LIGHT_DIR_VARYINGS) {
        varyings.lightDirs = Ls.list.map(() => null);
        for (let j = 0; j < d.LIGHT_DIR_VARYINGS; j++) varyings.lightDirs[srcLights[j].index] = blend(w, ...P.map((q) => toSource(frame, j, q)));
      }
    }
  }
  shade(color, stage, p, n, varyings);
  const u = used(stage);
  Object.assign(out, { evaluatedAt: p, normal: u.n, view: u.v, color, lights: lightTerms(stage, p, u.n, u.v, varyings) });
  return out;
}
