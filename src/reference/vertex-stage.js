// The reference's vertex stage: what gouraud.vert, flat.vert and phong.vert compute per vertex,
// in the vertex stage's arithmetic, written as clip coordinates then varyings into a flat store
// of numbers. The rasterizer runs it over the whole mesh; the pixel probe over the three
// corners of the triangle it hit, so both see the same bits.
import { vertexNormals } from '../mesh/normals.js';
import { halfway, normalize } from '../shading/lighting.js';
import { shade } from './shade.js';

/** phong.vert's unit vector from eye point p towards source j of `sources` (4 numbers each): normalize(xyz - w p). */
export function toSource(out, sources, j, p, ar) {
  const R = ar.round, o = 4 * j, w = sources[o + 3];
  out[0] = R(sources[o] - R(w * p[0])); out[1] = R(sources[o + 1] - R(w * p[1])); out[2] = R(sources[o + 2] - R(w * p[2]));
  return normalize(out, out, ar);
}

/**
 * What the vertex stage of `frame` in `mode` needs, and its scratch: vs (shade.js's stage for
 * the vertex arithmetic ar), and the varyings' layout. Per vertex the store holds S = 4 + K
 * numbers: clip coordinates, then Gouraud's colour, or Phong's eye position, eye normal, h per
 * light (Hv of them: HALFWAY_VARYINGS, or none when h is formed per fragment), then under the
 * no-renormalization pitfall the unit v (at viewAt) and unit i per light (Ld, at dirsAt).
 */
export function vertexContext(frame, mode, vs, ar, { halfwayPerFragment = false } = {}) {
  const defines = frame.program.defines;
  const Hv = mode === 'phong' && !halfwayPerFragment ? defines.HALFWAY_VARYINGS : 0;
  const noRenormalize = defines.PITFALL_NO_RENORMALIZE === 1;
  const Ld = defines.LIGHT_DIR_VARYINGS;
  const viewAt = 6 + 3 * Hv;
  const K = mode === 'gouraud' ? 3 : mode === 'phong' ? 6 + 3 * Hv + (noRenormalize ? 3 + 3 * Ld : 0) : 0;
  return {
    mode, vs, ar, Hv, noRenormalize, Ld, K, S: 4 + K, viewAt, dirsAt: viewAt + 3,
    MV: frame.modelView, PR: frame.projection, N: frame.normalMatrix, sources: frame.lights.sources,
    // p and n hold the last vertex's eye position and eye normal, c its colour.
    p: [0, 0, 0], n: [0, 0, 0], c: [0, 0, 0], iv: [0, 0, 0], v: [0, 0, 0], h: [0, 0, 0], mp: [0, 0, 0],
  };
}

// Eye position of object point (x, y, z) into ctx.p, rounded to the vertex stage.
function toEye(ctx, x, y, z) {
  const { MV, p } = ctx, R = ctx.ar.round;
  p[0] = R(MV[0] * x + MV[4] * y + MV[8] * z + MV[12]);
  p[1] = R(MV[1] * x + MV[5] * y + MV[9] * z + MV[13]);
  p[2] = R(MV[2] * x + MV[6] * y + MV[10] * z + MV[14]);
  return p;
}

// Eye position of (x, y, z) into ctx.p, and its clip coordinates into D at o.
function toClip(ctx, D, o, x, y, z) {
  const PR = ctx.PR, p = toEye(ctx, x, y, z);
  for (let r = 0; r < 4; r++) D[o + r] = PR[r] * p[0] + PR[4 + r] * p[1] + PR[8 + r] * p[2] + PR[12 + r];
}

// The normal matrix times the vector at A[a], rounded to the vertex stage.
function eyeNormal(ctx, out, A, a) {
  const N = ctx.N, R = ctx.ar.round;
  out[0] = R(N[0] * A[a] + N[3] * A[a + 1] + N[6] * A[a + 2]);
  out[1] = R(N[1] * A[a] + N[4] * A[a + 1] + N[7] * A[a + 2]);
  out[2] = R(N[2] * A[a] + N[5] * A[a + 1] + N[8] * A[a + 2]);
  return out;
}

/**
 * gouraud.vert or phong.vert for vertex q of `positions` with its normal in `normals`: clip
 * coordinates and varyings into D at o; ctx.p and ctx.n are left holding its eye position and
 * eye normal (and, in Gouraud, vs.n and vs.v what shade() used).
 */
export function vertexOut(ctx, D, o, positions, normals, q) {
  const { p, n, c, v, h, iv, mp, sources, ar } = ctx;
  toClip(ctx, D, o, positions[q * 3], positions[q * 3 + 1], positions[q * 3 + 2]);
  eyeNormal(ctx, n, normals, q * 3);
  if (ctx.mode === 'gouraud') {
    shade(c, ctx.vs, p, n);
    D[o + 4] = c[0]; D[o + 5] = c[1]; D[o + 6] = c[2];
    return;
  }
  // phong.vert: v_position, v_normal (not normalized here), h per light, the pitfall's v and i.
  D[o + 4] = p[0]; D[o + 5] = p[1]; D[o + 6] = p[2];
  D[o + 7] = n[0]; D[o + 8] = n[1]; D[o + 9] = n[2];
  const { Hv, noRenormalize } = ctx;
  if (Hv || noRenormalize) {
    mp[0] = -p[0]; mp[1] = -p[1]; mp[2] = -p[2];
    normalize(v, mp, ar);
  }
  for (let j = 0; j < Hv; j++) {
    halfway(h, toSource(iv, sources, j, p, ar), v, ar);
    D[o + 10 + 3 * j] = h[0]; D[o + 11 + 3 * j] = h[1]; D[o + 12 + 3 * j] = h[2];
  }
  if (noRenormalize) {
    const viewAt = ctx.viewAt, dirsAt = ctx.dirsAt;
    D[o + 4 + viewAt] = v[0]; D[o + 5 + viewAt] = v[1]; D[o + 6 + viewAt] = v[2];
    for (let j = 0; j < ctx.Ld; j++) {
      toSource(iv, sources, j, p, ar);
      D[o + 4 + dirsAt + 3 * j] = iv[0]; D[o + 5 + dirsAt + 3 * j] = iv[1]; D[o + 6 + dirsAt + 3 * j] = iv[2];
    }
  }
}

/**
 * flat.vert's colour of face f (lit once at its float32 centroid, with face normal fn[f]) into
 * out; ctx.p and ctx.n are left holding the eye centroid and eye face normal.
 */
export function flatColor(ctx, out, positions, cells, fn, f) {
  const P = positions;
  const a = cells[f * 3] * 3, b = cells[f * 3 + 1] * 3, d = cells[f * 3 + 2] * 3;
  const cx = Math.fround((P[a] + P[b] + P[d]) / 3), cy = Math.fround((P[a + 1] + P[b + 1] + P[d + 1]) / 3), cz = Math.fround((P[a + 2] + P[b + 2] + P[d + 2]) / 3);
  return shade(out, ctx.vs, toEye(ctx, cx, cy, cz), eyeNormal(ctx, ctx.n, fn, f * 3));
}

/**
 * The vertex stage over `mesh` (positions, cells, optional normals) into `store` (add() gives
 * the next vertex's index; data, S numbers per vertex). Flat shading gives every triangle its
 * own three vertices (3f, 3f + 1, 3f + 2) and returns the faces' colours; otherwise vertex q is
 * the mesh's vertex q and it returns null. fn: the mesh's face normals.
 */
export function vertexStage(ctx, mesh, fn, store) {
  const P = mesh.positions, cells = mesh.cells;
  const F = cells.length / 3, S = ctx.S;
  if (ctx.mode === 'flat') {
    const faceColor = new Float64Array(F * 3), c = ctx.c;
    for (let f = 0; f < F; f++) {
      flatColor(ctx, c, P, cells, fn, f);
      faceColor[f * 3] = c[0]; faceColor[f * 3 + 1] = c[1]; faceColor[f * 3 + 2] = c[2];
      for (let k = 0; k < 3; k++) {
        const q = cells[f * 3 + k] * 3;
        const o = store.add() * S;
        toClip(ctx, store.data, o, P[q], P[q + 1], P[q + 2]);
      }
    }
    return faceColor;
  }
  const normals = mesh.normals ?? vertexNormals(P, cells, { faceNormals: fn });
  for (let q = 0, V = P.length / 3; q < V; q++) {
    const o = store.add() * S;
    vertexOut(ctx, store.data, o, P, normals, q);
  }
  return null;
}
