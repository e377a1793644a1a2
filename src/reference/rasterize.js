// A rasterizer in JavaScript that draws a mesh the way the GPU pipeline of src/gpu/renderer.js
// does, so its images can be held against the GPU's pixel for pixel, and made exact (float64, h
// per fragment) to be the reference for a mesh with no analytic surface. Its stages:
// vertexStage (vertex-stage.js), then setup and depth-tested coverage into a visibility buffer
// (rasterStage, drawTriangle, coverRows), then fragmentStage once per visible pixel
// (gouraudColor or phongColor of fragment-stage.js).
import { faceNormals } from '../mesh/normals.js';
import { isClosed } from '../mesh/closed.js';
import { frameOf, createFrame } from '../shading/frame.js';
import { NO_PITFALLS, SHADING_MODES } from '../shading/program-features.js';
import { shaderStage } from './shade.js';
import { precisionStages } from './precision.js';
import { blankImage, putPixel } from './reference-image.js';
import { vertexContext, vertexStage } from './vertex-stage.js';
import { fragmentContext, gouraudColor, phongColor } from './fragment-stage.js';

// The hot loops are module functions of plain numbers and typed arrays, not closures made per
// render, so the engine optimizes them once (docs/accuracy.md, "The reference's speed").

// Whether pixel centre px is inside edge e(px) = r - dy (px - ex) or on it and the edge owns its
// ties: the edge test of coverRows, the same expression, so every bit is the same.
function edgeIn(r, dy, ex, own, px) {
  const e = r - dy * (px - ex);
  return e > 0 || (e === 0 && own);
}

// A row's columns that can pass one edge. e is monotone in px in floating point too (every
// rounding is monotone), so the columns passing an edge are a run: for dy > 0 all columns up
// to some last one, for dy < 0 all from some first one. Where e crosses 0 is the guess; tests
// of the columns past it move it on until the next column fails, so no passing column lies
// beyond the bound however the guess was rounded. Inside the bounds the per-pixel tests stay.

/** For dy > 0: a column c in [lo - 1, hi] such that no column in (c, hi] passes the edge. */
export function lastIn(r, dy, ex, own, lo, hi) {
  let g = Math.floor(ex + r / dy - 0.5);
  if (!(g < hi)) return hi; // NaN too
  if (g < lo) g = lo - 1; // so the steps are bounded when the guess is -Infinity
  while (g < hi && edgeIn(r, dy, ex, own, g + 1.5)) g++;
  return g;
}
/** For dy < 0: a column c in [lo, hi + 1] such that no column in [lo, c) passes the edge. */
export function firstIn(r, dy, ex, own, lo, hi) {
  let g = Math.ceil(ex + r / dy - 0.5);
  if (!(g > lo)) return lo;
  if (g > hi) g = hi + 1;
  while (g > lo && edgeIn(r, dy, ex, own, g - 0.5)) g--;
  return g;
}

// The slots of one raster triangle in the scratch `t` that coverRows reads: its snapped
// vertices (counter-clockwise) and edge differences, the unsnapped differences for the
// barycentrics, and window depths.
const T_EX = 0, T_EY = 3, T_DX = 6, T_DY = 9, T_BX0 = 12, T_BY0 = 13, T_BX1 = 14, T_BY1 = 15,
  T_UX1 = 16, T_UX2 = 17, T_UY1 = 18, T_UY2 = 19, T_UAREA = 20, T_Z = 21, T_OWN = 24, T_SIZE = 27;

/**
 * The depth-tested coverage of one raster triangle (t, as above) over rows y0..y1 and columns
 * x0..x1 of the visibility box (BX0, BY1, BW: box pixel (i, j), j up, is (BY1 - j) BW + i -
 * BX0): where it wins, depth and winner (= record) are written. Returns whether it won any.
 */
function coverRows(t, x0, x1, y0, y1, BX0, BY1, BW, depth, winner, record) {
  const ex0 = t[T_EX], ex1 = t[T_EX + 1], ex2 = t[T_EX + 2], ey0 = t[T_EY], ey1 = t[T_EY + 1], ey2 = t[T_EY + 2];
  const dx0 = t[T_DX], dx1 = t[T_DX + 1], dx2 = t[T_DX + 2], dy0 = t[T_DY], dy1 = t[T_DY + 1], dy2 = t[T_DY + 2];
  const own0 = t[T_OWN] === 1, own1 = t[T_OWN + 1] === 1, own2 = t[T_OWN + 2] === 1;
  const bx0 = t[T_BX0], by0 = t[T_BY0], bx1 = t[T_BX1], by1 = t[T_BY1];
  const ux1 = t[T_UX1], ux2 = t[T_UX2], uy1 = t[T_UY1], uy2 = t[T_UY2], uarea = t[T_UAREA];
  const z0 = t[T_Z], z1 = t[T_Z + 1], z2 = t[T_Z + 2];
  let used = false;
  for (let j = y0; j <= y1; j++) {
    const py = j + 0.5;
    // Edge k: (ex[k1] - ex[k]) (py - ey[k]) - (ey[k1] - ey[k]) (px - ex[k]), its row part first.
    const r0 = dx0 * (py - ey0), r1 = dx1 * (py - ey1), r2 = dx2 * (py - ey2);
    let lo = x0, hi = x1;
    if (dy0 > 0) hi = lastIn(r0, dy0, ex0, own0, lo, hi); else if (dy0 < 0) lo = firstIn(r0, dy0, ex0, own0, lo, hi); else if (!edgeIn(r0, dy0, ex0, own0, lo + 0.5)) continue;
    if (dy1 > 0) hi = lastIn(r1, dy1, ex1, own1, lo, hi); else if (dy1 < 0) lo = firstIn(r1, dy1, ex1, own1, lo, hi); else if (!edgeIn(r1, dy1, ex1, own1, lo + 0.5)) continue;
    if (dy2 > 0) hi = lastIn(r2, dy2, ex2, own2, lo, hi); else if (dy2 < 0) lo = firstIn(r2, dy2, ex2, own2, lo, hi); else if (!edgeIn(r2, dy2, ex2, own2, lo + 0.5)) continue;
    const c0 = bx0 * (py - uy1), c1 = bx1 * (py - uy2);
    const row = (BY1 - j) * BW - BX0; // the box's row 0 at its top
    for (let i = lo; i <= hi; i++) {
      const px = i + 0.5;
      const e0 = r0 - dy0 * (px - ex0);
      if (!(e0 > 0 || (e0 === 0 && own0))) continue;
      const e1 = r1 - dy1 * (px - ex1);
      if (!(e1 > 0 || (e1 === 0 && own1))) continue;
      const e2 = r2 - dy2 * (px - ex2);
      if (!(e2 > 0 || (e2 === 0 && own2))) continue;
      // Screen-space barycentrics from the unsnapped vertices: b_k is the weight of vertex k,
      // the area of the sub-triangle opposite it.
      const b0 = (c0 - by0 * (px - ux1)) / uarea;
      const b1 = (c1 - by1 * (px - ux2)) / uarea;
      const b2 = 1 - b0 - b1;
      const z = b0 * z0 + b1 * z1 + b2 * z2;
      const pix = row + i;
      if (!(z < depth[pix])) continue;
      depth[pix] = z;
      winner[pix] = record;
      used = true;
    }
  }
  return used;
}

// What the fragment stage needs of a winning raster triangle: TRI numbers per record.
const TRI = 12;

/**
 * The perspective-correct weights (l1, l2) of record r (of triData) at pixel (i, j) (j up),
 * into out: coverRows's expressions, in its order, so they are the weights it depth-tested with.
 */
function weightsAt(triData, r, i, j, out) {
  const o = r * TRI;
  const px = i + 0.5, py = j + 0.5;
  const b0 = (triData[o] * (py - triData[o + 6]) - triData[o + 1] * (px - triData[o + 4])) / triData[o + 8];
  const b1 = (triData[o + 2] * (py - triData[o + 7]) - triData[o + 3] * (px - triData[o + 5])) / triData[o + 8];
  const b2 = 1 - b0 - b1;
  const q0 = b0 * triData[o + 9], q1 = b1 * triData[o + 10], q2 = b2 * triData[o + 11];
  const sum = q0 + q1 + q2;
  out[0] = q1 / sum; out[1] = q2 / sum;
  return out;
}

// A growable store of clip-space vertices: 4 clip coordinates then K varyings each.
function vertexStore(count, K) {
  const S = 4 + K;
  const store = { S, K, count: 0, data: new Float64Array(Math.max(16, count + 64) * S) };
  store.add = () => {
    if ((store.count + 1) * S > store.data.length) {
      const bigger = new Float64Array(store.data.length * 2);
      bigger.set(store.data);
      store.data = bigger;
    }
    return store.count++;
  };
  return store;
}

// Clip the polygon (vertex indices in `store`) against the plane where dist(v) >= 0.
function clipPolygon(poly, store, dist) {
  const out = [];
  const D = store.data, S = store.S;
  for (let k = 0; k < poly.length; k++) {
    const a = poly[k], b = poly[(k + 1) % poly.length];
    const da = dist(D, a * S), db = dist(D, b * S);
    if (da >= 0) out.push(a);
    if ((da >= 0) !== (db >= 0)) {
      const t = da / (da - db);
      const c = store.add();
      const Dn = store.data; // add() may have grown the buffer
      for (let j = 0; j < S; j++) Dn[c * S + j] = Dn[a * S + j] + t * (Dn[b * S + j] - Dn[a * S + j]);
      out.push(c);
    }
  }
  return out;
}
const nearDist = (D, o) => D[o + 2] + D[o + 3]; // z >= -w
const farDist = (D, o) => D[o + 3] - D[o + 2];  // z <= w

// The window box the mesh can reach, { BX0, BY0, BX1, BY1 }: the window coordinates of its
// vertices, a pixel more on each side for the snapping, when every vertex lies between the near
// and far planes (else a clipped triangle may reach anywhere: the whole viewport).
function screenBox(store, W, H) {
  const Dv = store.data, S = store.S;
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity, inside = store.count > 0;
  for (let q = 0; q < store.count && inside; q++) {
    const o = q * S, w = Dv[o + 3];
    if (!(w > 0 && Dv[o + 2] >= -w && Dv[o + 2] <= w)) { inside = false; break; }
    const x = ((Dv[o] / w + 1) * W) / 2, y = ((Dv[o + 1] / w + 1) * H) / 2;
    if (x < minX) minX = x; if (x > maxX) maxX = x; if (y < minY) minY = y; if (y > maxY) maxY = y;
  }
  if (!inside) return { BX0: 0, BY0: 0, BX1: W - 1, BY1: H - 1 };
  return {
    BX0: Math.max(0, Math.floor(minX) - 1), BX1: Math.min(W - 1, Math.ceil(maxX) + 1),
    BY0: Math.max(0, Math.floor(minY) - 1), BY1: Math.min(H - 1, Math.ceil(maxY) + 1),
  };
}

// Setup and coverage follow WebGL's conventions:
//   clipping        against the near and far planes in clip space (varyings are linear there);
//                   x and y need none: pixels outside the viewport are never visited
//   coverage        a pixel is covered when its centre (x + 0.5, y + 0.5) is inside the
//                   triangle; a centre exactly on an edge belongs to the triangle on the edge's
//                   left or, for a horizontal edge, above it in window coordinates (y up), so a
//                   shared edge is drawn once (what headless-gl does: the "top-left" rule in y-up
//                   window coordinates, i.e. left and bottom edges of the picture), decided on
//                   vertices snapped to 1/2^subpixelBits of a pixel (8 bits, as Mesa's
//                   rasterizers do); interpolation uses them unsnapped
//   interpolation   perspective-correct: screen-space barycentrics b_i, weights b_i / w_i
//                   renormalized (what GLSL ES 1.00 varyings get); depth linear in screen space
//   culling, depth  back faces culled when the mesh is closed (front face CCW, or CW under a
//                   mirroring model transform), depth test LESS against a buffer cleared to 1

/**
 * The raster state of one render: the box (screenBox) and its visibility buffers (depth, and
 * per pixel the winning raster triangle's record or -1), the records (tris: [v0, v1, v2, face]
 * each; triData: TRI numbers each, for weightsAt) and the scratch of drawTriangle.
 */
function rasterState(store, W, H, subpixelBits, cull, frontCCW) {
  const box = screenBox(store, W, H);
  const BW = Math.max(0, box.BX1 - box.BX0 + 1), BH = Math.max(0, box.BY1 - box.BY0 + 1);
  return {
    ...box, BW, BH, W, H, store, cull, frontCCW,
    snap: Number.isFinite(subpixelBits) ? 2 ** subpixelBits : 0,
    depth: new Float64Array(BW * BH).fill(1),
    winner: new Int32Array(BW * BH).fill(-1),
    // Per record, what its perspective-correct weights come from: the fragment stage recomputes
    // them for the winner alone, with the visibility pass's expressions, instead of storing two
    // doubles for every pixel.
    triData: new Float64Array(TRI * 1024),
    tris: [],
    wx: [0, 0, 0], wy: [0, 0, 0], wz: [0, 0, 0], iw: [0, 0, 0], sx: [0, 0, 0], sy: [0, 0, 0],
    tri: new Float64Array(T_SIZE),
  };
}

/** Setup and depth-tested coverage of the triangle of store vertices i0, i1, i2 (of mesh face `face`) into rs. */
function drawTriangle(rs, i0, i1, i2, face) {
  const { store, W, H, snap, wx, wy, wz, iw, sx, sy, tri } = rs;
  const D = store.data, S = store.S;
  for (let k = 0; k < 3; k++) {
    const o = (k === 0 ? i0 : k === 1 ? i1 : i2) * S;
    const w = D[o + 3];
    wx[k] = ((D[o] / w + 1) * W) / 2;
    wy[k] = ((D[o + 1] / w + 1) * H) / 2;
    wz[k] = (D[o + 2] / w + 1) / 2;
    iw[k] = 1 / w;
    sx[k] = snap ? Math.round(wx[k] * snap) / snap : wx[k]; sy[k] = snap ? Math.round(wy[k] * snap) / snap : wy[k];
  }
  const area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sy[1] - sy[0]) * (sx[2] - sx[0]);
  if (area === 0) return;
  if (rs.cull && (area > 0) !== rs.frontCCW) return; // a back face of a closed mesh
  // Make the triangle counter-clockwise, so one inside test and one tie rule serve both sides.
  const B = area < 0 ? 2 : 1, C = area < 0 ? 1 : 2;
  const ex0 = sx[0], ex1 = sx[B], ex2 = sx[C], ey0 = sy[0], ey1 = sy[B], ey2 = sy[C];
  const ux0 = wx[0], ux1 = wx[B], ux2 = wx[C], uy0 = wy[0], uy1 = wy[B], uy2 = wy[C];
  const x0 = Math.max(rs.BX0, Math.floor(Math.min(ex0, ex1, ex2) - 0.5)), x1 = Math.min(rs.BX1, Math.ceil(Math.max(ex0, ex1, ex2) - 0.5));
  const y0 = Math.max(rs.BY0, Math.floor(Math.min(ey0, ey1, ey2) - 0.5)), y1 = Math.min(rs.BY1, Math.ceil(Math.max(ey0, ey1, ey2) - 0.5));
  if (x0 > x1 || y0 > y1) return;
  // Edge k runs from vertex k to vertex k + 1; it owns its tie pixels when the triangle lies
  // to its right in x (dy < 0), or above it (dy == 0, dx > 0): left and bottom edges.
  const dx0 = ex1 - ex0, dy0 = ey1 - ey0, dx1 = ex2 - ex1, dy1 = ey2 - ey1, dx2 = ex0 - ex2, dy2 = ey0 - ey2;
  tri[T_EX] = ex0; tri[T_EX + 1] = ex1; tri[T_EX + 2] = ex2; tri[T_EY] = ey0; tri[T_EY + 1] = ey1; tri[T_EY + 2] = ey2;
  tri[T_DX] = dx0; tri[T_DX + 1] = dx1; tri[T_DX + 2] = dx2; tri[T_DY] = dy0; tri[T_DY + 1] = dy1; tri[T_DY + 2] = dy2;
  tri[T_OWN] = dy0 < 0 || (dy0 === 0 && dx0 > 0) ? 1 : 0;
  tri[T_OWN + 1] = dy1 < 0 || (dy1 === 0 && dx1 > 0) ? 1 : 0;
  tri[T_OWN + 2] = dy2 < 0 || (dy2 === 0 && dx2 > 0) ? 1 : 0;
  const uarea = (ux1 - ux0) * (uy2 - uy0) - (uy1 - uy0) * (ux2 - ux0);
  const bx0 = ux2 - ux1, by0 = uy2 - uy1, bx1 = ux0 - ux2, by1 = uy0 - uy2;
  tri[T_BX0] = bx0; tri[T_BY0] = by0; tri[T_BX1] = bx1; tri[T_BY1] = by1;
  tri[T_UX1] = ux1; tri[T_UX2] = ux2; tri[T_UY1] = uy1; tri[T_UY2] = uy2; tri[T_UAREA] = uarea;
  tri[T_Z] = wz[0]; tri[T_Z + 1] = wz[B]; tri[T_Z + 2] = wz[C];
  const record = rs.tris.length / 4;
  if (!coverRows(tri, x0, x1, y0, y1, rs.BX0, rs.BY1, rs.BW, rs.depth, rs.winner, record)) return;
  rs.tris.push(i0, B === 1 ? i1 : i2, B === 1 ? i2 : i1, face);
  if ((record + 1) * TRI > rs.triData.length) { const bigger = new Float64Array(rs.triData.length * 2); bigger.set(rs.triData); rs.triData = bigger; }
  const t = rs.triData, o = record * TRI;
  t[o] = bx0; t[o + 1] = by0; t[o + 2] = bx1; t[o + 3] = by1;
  t[o + 4] = ux1; t[o + 5] = ux2; t[o + 6] = uy1; t[o + 7] = uy2;
  t[o + 8] = uarea; t[o + 9] = iw[0]; t[o + 10] = iw[B]; t[o + 11] = iw[C];
}

/** Setup and coverage of every face (clipped to the near and far planes first where it crosses them) into rs. */
function rasterStage(rs, cells, flat) {
  const store = rs.store, S = store.S;
  for (let f = 0, F = cells.length / 3; f < F; f++) {
    const i0 = flat ? f * 3 : cells[f * 3], i1 = flat ? f * 3 + 1 : cells[f * 3 + 1], i2 = flat ? f * 3 + 2 : cells[f * 3 + 2];
    const D = store.data;
    const o0 = i0 * S, o1 = i1 * S, o2 = i2 * S;
    const inside = D[o0 + 2] >= -D[o0 + 3] && D[o0 + 2] <= D[o0 + 3] && D[o1 + 2] >= -D[o1 + 3] && D[o1 + 2] <= D[o1 + 3] && D[o2 + 2] >= -D[o2 + 3] && D[o2 + 2] <= D[o2 + 3];
    if (inside) { drawTriangle(rs, i0, i1, i2, f); continue; }
    let poly = clipPolygon([i0, i1, i2], store, nearDist);
    if (poly.length >= 3) poly = clipPolygon(poly, store, farDist);
    for (let k = 1; k + 1 < poly.length; k++) drawTriangle(rs, poly[0], poly[k], poly[k + 1], f);
  }
}

/**
 * The fragment stage, once per pixel of the visibility box that a raster triangle won, into
 * image: flat's face colour, or gouraudColor / phongColor with the winner's weights there (apart,
 * so V8 inlines the one in use: see docs/accuracy.md, "The reference's speed"). One loop over
 * the box, not a call per pixel from outside, so the engine optimizes it as one hot loop.
 */
function fragmentStage(fc, rs, faceColor, image) {
  const { winner, BX0, BY1, BW, BH, W, H, tris, triData } = rs;
  const D = rs.store.data, S = rs.store.S, Rf = fc.Rf, flat = fc.mode === 'flat', gouraud = fc.mode === 'gouraud';
  const lw = [0, 0], c = [0, 0, 0];
  for (let local = 0, lr = 0; lr < BH; lr++) {
    for (let lc = 0; lc < BW; lc++, local++) {
      const r = winner[local];
      if (r < 0) continue;
      const pix = (H - 1 - BY1 + lr) * W + BX0 + lc; // in the image
      const t = r * 4;
      if (flat) {
        const f = tris[t + 3];
        c[0] = Rf(faceColor[f * 3]); c[1] = Rf(faceColor[f * 3 + 1]); c[2] = Rf(faceColor[f * 3 + 2]);
      } else {
        weightsAt(triData, r, BX0 + lc, BY1 - lr, lw);
        const l1 = lw[0], l2 = lw[1];
        const o0 = tris[t] * S, o1 = tris[t + 1] * S, o2 = tris[t + 2] * S;
        if (gouraud) gouraudColor(fc, c, D, o0, o1, o2, 1 - l1 - l2, l1, l2);
        else phongColor(fc, c, D, o0, o1, o2, 1 - l1 - l2, l1, l2);
      }
      putPixel(image, pix, c);
    }
  }
  return image;
}

// image.fragmentAt of a render (see rasterize): what the fragment stage received at a pixel.
function fragmentAtOf(rs, vc, fc, faceColor, lights) {
  const { BX0, BY1, BW, BH, H, winner, tris } = rs;
  const D = rs.store.data, S = rs.store.S, K = vc.K, mode = vc.mode;
  const srcIndex = fc.srcLights.map((L) => L.index);
  return (px, py) => {
    const bx = px - BX0, by = py - (H - 1 - BY1);
    if (bx < 0 || by < 0 || bx >= BW || by >= BH) return null;
    const r = winner[by * BW + bx];
    if (r < 0) return null;
    const t = r * 4;
    const face = tris[t + 3];
    if (mode === 'flat') return { face, color: Array.from(faceColor.subarray(face * 3, face * 3 + 3)) };
    const lw = weightsAt(rs.triData, r, px, H - 1 - py, [0, 0]);
    const l1 = lw[0], l2 = lw[1], l0 = 1 - l1 - l2;
    const o = [tris[t] * S + 4, tris[t + 1] * S + 4, tris[t + 2] * S + 4];
    const all = Array.from({ length: K }, (_, j) => l0 * D[o[0] + j] + l1 * D[o[1] + j] + l2 * D[o[2] + j]);
    if (mode === 'gouraud') return { face, weights: [l0, l1, l2], color: all };
    const Hv = vc.Hv;
    const halfways = Hv ? lights.map((L, k) => { const j = srcIndex.indexOf(k); return j >= 0 && j < Hv ? all.slice(6 + 3 * j, 9 + 3 * j) : null; }) : null;
    return { face, weights: [l0, l1, l2], p: all.slice(0, 3), n: all.slice(3, 6), halfways };
  };
}

/**
 * Rasterize `mesh` ({ positions, cells }, optional normals and closed) as `scene` describes, at
 * width x height, in `mode` ('flat', 'gouraud' or 'phong'), with `pitfalls` on: the frame is
 * src/shading/frame.js's, the very values the GPU draws with, and the program's defines decide what is
 * interpolated. Options:
 *   precision     'float64' (default), 'float32', 'mediump' or 'fp16' (precision.js)
 *   halfway       'varyings' (default): h interpolated where the GPU's program does it
 *                 (HALFWAY_VARYINGS); 'fragment': h from i and v per fragment (the exact evaluation)
 *   subpixelBits  the snapping of vertices for coverage (default 8; Infinity: none)
 * Returns an image (reference-image.js) with row 0 at the top, and image.fragmentAt(px, py): what the
 * fragment stage got there (null on the background): { face, color } in flat; { face, weights,
 * color } in Gouraud; { face, weights, p, n, halfways } in Phong (eye space, n not normalized,
 * as phong.frag receives them; halfways by scene light index, or null).
 */
export function rasterize(scene, mesh, { width, height, mode = scene.shading, precision = 'float64', halfway: halfwayMode = 'varyings', subpixelBits = 8, pitfalls = scene.pitfalls ?? NO_PITFALLS } = {}) {
  if (!SHADING_MODES.includes(mode)) throw new RangeError(`rasterize: unknown mode "${mode}"`);
  const closed = mesh.closed ?? isClosed(mesh);
  const stages = precisionStages(precision);
  const frame = frameOf(scene, { width, height, mode, pitfalls, closed }, createFrame(stages.uniforms));
  const vc = vertexContext(frame, mode, shaderStage(frame, stages.vertex), stages.vertex, { halfwayPerFragment: halfwayMode !== 'varyings' });
  const fc = fragmentContext(frame, vc, shaderStage(frame, stages.fragment));

  const F = mesh.cells.length / 3;
  const store = vertexStore(mode === 'flat' ? 3 * F : mesh.positions.length / 3, vc.K);
  const faceColor = vertexStage(vc, mesh, faceNormals(mesh.positions, mesh.cells), store);
  const rs = rasterState(store, width, height, subpixelBits, frame.cull, frame.frontFace === 'ccw');
  rasterStage(rs, mesh.cells, mode === 'flat');
  const image = fragmentStage(fc, rs, faceColor, blankImage(width, height, scene.background));
  image.fragmentAt = fragmentAtOf(rs, vc, fc, faceColor, scene.lights);
  return image;
}
