// A rasterizer in JavaScript that draws a mesh the way the GPU pipeline of src/renderer.js does,
// so its images can be held against the GPU's pixel for pixel, and then made exact (float64,
// h per fragment) to be the reference for a mesh that has no analytic surface.
//
//   vertex stage    the same inputs as renderer.upload(): mesh.normals or the lecture's vertex
//                   normals, flat shading's face normals and float32 centroids; the shaders'
//                   work per vertex (gouraud.vert, flat.vert, phong.vert) through shade.js
//   clipping        against the near and far planes in clip space (varyings are linear there);
//                   x and y need none: pixels outside the viewport are never visited
//   rasterization   WebGL's conventions: a pixel is covered when its centre (x + 0.5, y + 0.5)
//                   is inside the triangle; a centre exactly on an edge belongs to the triangle
//                   on the edge's left or, for a horizontal edge, above it in window coordinates
//                   (y up), so a shared edge is drawn once (what headless-gl does: the "top-left"
//                   rule applied to y-up window coordinates, i.e. left and bottom edges of the
//                   picture). Coverage is decided on vertices snapped to 1/2^subpixelBits of a
//                   pixel (8 bits, as Mesa's rasterizers do); interpolation uses them unsnapped.
//   interpolation   perspective-correct: screen-space barycentrics b_i, weights b_i / w_i
//                   renormalized (what GLSL ES 1.00 varyings get); depth linear in screen space
//   culling, depth  back faces culled when the mesh is closed (front face CCW, or CW under a
//                   mirroring model transform), depth test LESS against a buffer cleared to 1
//   fragment stage  interpolated-color.frag or phong.frag through shade.js, once per pixel
//                   (a visibility pass first, so hidden fragments are never shaded)
import { faceNormals, vertexNormals } from '../normals.js';
import { isClosed } from '../mesh/closed.js';
import { halfway, normalize } from '../lighting.js';
import { sceneTransforms, eyeLights } from './space.js';
import { shaderStage, shade } from './shade.js';
import { precisionStages } from './precision.js';
import { blankImage, putPixel } from './image.js';

// shaders.js: MAX_HALFWAY_VARYINGS (not imported: that module reads the shader files).
const MAX_HALFWAY_VARYINGS = 6;

/** Does the GPU's Phong program interpolate Blinn-Phong's h for this scene (shaders.js)? */
export function usesHalfwayVaryings(scene, mode) {
  const ks = scene.material.ks;
  const specular = ks[0] > 0 || ks[1] > 0 || ks[2] > 0;
  const lit = scene.lights.filter((L) => L.type !== 'ambient').length;
  return mode === 'phong' && specular && scene.material.specular === 'blinn-phong' && lit > 0 && lit <= MAX_HALFWAY_VARYINGS;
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

/**
 * Rasterize `mesh` ({ positions, cells }, optional normals and closed) as `scene` describes, at
 * width x height, in `mode` ('flat', 'gouraud' or 'phong'). Options:
 *   precision     'float64' (default), 'float32', 'mediump' or 'fp16' (precision.js)
 *   halfway       'varyings' (default): Blinn-Phong in Phong mode interpolates h as phong.vert
 *                 does; 'fragment': h from i and v per fragment (the exact evaluation)
 *   subpixelBits  the snapping of vertices for coverage (default 8; Infinity: none)
 * Returns an image (image.js) with row 0 at the top, and image.fragmentAt(px, py): what the
 * fragment stage got there (null on the background): { face, color } in flat; { face, weights,
 * color } in Gouraud; { face, weights, p, n, halfways } in Phong (eye space, n not normalized,
 * as phong.frag receives them; halfways per lit light, or null).
 */
export function rasterize(scene, mesh, { width, height, mode = scene.shading, precision = 'float64', halfway: halfwayMode = 'varyings', subpixelBits = 8 } = {}) {
  if (!['flat', 'gouraud', 'phong'].includes(mode)) throw new RangeError(`rasterize: unknown mode "${mode}"`);
  const T = sceneTransforms(scene, width, height);
  const stages = precisionStages(precision);
  const lightsEye = eyeLights(scene, T);
  const vs = shaderStage(lightsEye, scene.material, stages.vertex);
  const fs = shaderStage(lightsEye, scene.material, stages.fragment);
  const Rv = stages.vertex.round, Rf = stages.fragment.round;

  const P = mesh.positions, cells = mesh.cells;
  const V = P.length / 3, F = cells.length / 3;
  const fn = faceNormals(P, cells);
  const closed = mesh.closed ?? isClosed(mesh);
  const MV = T.modelView, PR = T.projection, N = T.normal;
  const halfways = halfwayMode === 'varyings' && usesHalfwayVaryings(scene, mode);
  const litIndex = scene.lights.map((L, k) => (L.type === 'ambient' ? -1 : k)).filter((k) => k >= 0);

  // Varyings per vertex: Gouraud's colour; Phong's eye position, eye normal (and h per light).
  const K = mode === 'gouraud' ? 3 : mode === 'phong' ? 6 + (halfways ? 3 * litIndex.length : 0) : 0;
  const store = vertexStore(mode === 'flat' ? 3 * F : V, K);
  const S = store.S;
  const p = [0, 0, 0], n = [0, 0, 0], c = [0, 0, 0], iv = [0, 0, 0], v = [0, 0, 0], h = [0, 0, 0], mp = [0, 0, 0];

  // Eye position (rounded to the vertex stage) and clip coordinates of object point (x, y, z).
  function toClip(o, x, y, z) {
    const D = store.data;
    p[0] = Rv(MV[0] * x + MV[4] * y + MV[8] * z + MV[12]);
    p[1] = Rv(MV[1] * x + MV[5] * y + MV[9] * z + MV[13]);
    p[2] = Rv(MV[2] * x + MV[6] * y + MV[10] * z + MV[14]);
    for (let r = 0; r < 4; r++) D[o + r] = PR[r] * p[0] + PR[4 + r] * p[1] + PR[8 + r] * p[2] + PR[12 + r];
  }
  function eyeNormal(out, A, a) {
    out[0] = Rv(N[0] * A[a] + N[3] * A[a + 1] + N[6] * A[a + 2]);
    out[1] = Rv(N[1] * A[a] + N[4] * A[a + 1] + N[7] * A[a + 2]);
    out[2] = Rv(N[2] * A[a] + N[5] * A[a + 1] + N[8] * A[a + 2]);
    return out;
  }

  // The vertex stage.
  const faceColor = mode === 'flat' ? new Float64Array(F * 3) : null;
  if (mode === 'flat') {
    // flat.vert: every triangle has its own three vertices, lit once at its float32 centroid.
    for (let f = 0; f < F; f++) {
      const a = cells[f * 3] * 3, b = cells[f * 3 + 1] * 3, d = cells[f * 3 + 2] * 3;
      const cx = Math.fround((P[a] + P[b] + P[d]) / 3), cy = Math.fround((P[a + 1] + P[b + 1] + P[d + 1]) / 3), cz = Math.fround((P[a + 2] + P[b + 2] + P[d + 2]) / 3);
      const cp = [0, 0, 0];
      cp[0] = Rv(MV[0] * cx + MV[4] * cy + MV[8] * cz + MV[12]);
      cp[1] = Rv(MV[1] * cx + MV[5] * cy + MV[9] * cz + MV[13]);
      cp[2] = Rv(MV[2] * cx + MV[6] * cy + MV[10] * cz + MV[14]);
      shade(c, vs, cp, eyeNormal(n, fn, f * 3));
      faceColor.set(c, f * 3);
      for (let k = 0; k < 3; k++) {
        const q = cells[f * 3 + k] * 3;
        toClip(store.add() * S, P[q], P[q + 1], P[q + 2]);
      }
    }
  } else {
    const normals = mesh.normals ?? vertexNormals(P, cells, { faceNormals: fn });
    for (let q = 0; q < V; q++) {
      const o = store.add() * S;
      toClip(o, P[q * 3], P[q * 3 + 1], P[q * 3 + 2]);
      eyeNormal(n, normals, q * 3);
      const D = store.data;
      if (mode === 'gouraud') {
        shade(c, vs, p, n);
        D[o + 4] = c[0]; D[o + 5] = c[1]; D[o + 6] = c[2];
      } else {
        // phong.vert: v_position, v_normal (not normalized here), and h per light.
        D[o + 4] = p[0]; D[o + 5] = p[1]; D[o + 6] = p[2];
        D[o + 7] = n[0]; D[o + 8] = n[1]; D[o + 9] = n[2];
        if (halfways) {
          mp[0] = -p[0]; mp[1] = -p[1]; mp[2] = -p[2];
          normalize(v, mp, stages.vertex);
          litIndex.forEach((k, j) => {
            const L = vs.lights[k];
            if (L.type === 'directional') { iv[0] = -L.direction[0]; iv[1] = -L.direction[1]; iv[2] = -L.direction[2]; } else { iv[0] = Rv(L.position[0] - p[0]); iv[1] = Rv(L.position[1] - p[1]); iv[2] = Rv(L.position[2] - p[2]); }
            normalize(iv, iv, stages.vertex);
            halfway(h, iv, v, stages.vertex);
            D[o + 10 + 3 * j] = h[0]; D[o + 11 + 3 * j] = h[1]; D[o + 12 + 3 * j] = h[2];
          });
        }
      }
    }
  }

  // Rasterization into a visibility buffer: per pixel, the raster triangle that won the depth
  // test and its perspective-correct weights.
  const W = width, H = height;
  const depth = new Float64Array(W * H).fill(1);
  const winner = new Int32Array(W * H).fill(-1);
  const weights = new Float64Array(W * H * 2);
  const rasterTris = []; // [v0, v1, v2, face] per raster triangle
  const snap = Number.isFinite(subpixelBits) ? 2 ** subpixelBits : 0;
  const snapped = (x) => (snap ? Math.round(x * snap) / snap : x);
  const sx = [0, 0, 0], sy = [0, 0, 0], wx = [0, 0, 0], wy = [0, 0, 0], wz = [0, 0, 0], iw = [0, 0, 0];
  const frontCCW = !T.frontCW;

  function drawTriangle(i0, i1, i2, face) {
    const D = store.data;
    const idx = [i0, i1, i2];
    for (let k = 0; k < 3; k++) {
      const o = idx[k] * S;
      const w = D[o + 3];
      wx[k] = ((D[o] / w + 1) * W) / 2;
      wy[k] = ((D[o + 1] / w + 1) * H) / 2;
      wz[k] = (D[o + 2] / w + 1) / 2;
      iw[k] = 1 / w;
      sx[k] = snapped(wx[k]); sy[k] = snapped(wy[k]);
    }
    const area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sy[1] - sy[0]) * (sx[2] - sx[0]);
    if (area === 0) return;
    if (closed && (area > 0) !== frontCCW) return; // a back face of a closed mesh
    // Make the triangle counter-clockwise, so one inside test and one tie rule serve both sides.
    let A = 0, B = 1, C = 2;
    if (area < 0) { B = 2; C = 1; }
    const ex = [sx[A], sx[B], sx[C]], ey = [sy[A], sy[B], sy[C]];
    const ux = [wx[A], wx[B], wx[C]], uy = [wy[A], wy[B], wy[C]];
    const order = [idx[A], idx[B], idx[C]];
    const zs = [wz[A], wz[B], wz[C]], ws = [iw[A], iw[B], iw[C]];
    // Edge k runs from vertex k to vertex k + 1; it owns its tie pixels when the triangle lies
    // to its right in x (dy < 0), or above it (dy == 0, dx > 0): left and bottom edges.
    const owns = [0, 1, 2].map((k) => {
      const dx = ex[(k + 1) % 3] - ex[k], dy = ey[(k + 1) % 3] - ey[k];
      return dy < 0 || (dy === 0 && dx > 0);
    });
    const uarea = (ux[1] - ux[0]) * (uy[2] - uy[0]) - (uy[1] - uy[0]) * (ux[2] - ux[0]);
    const x0 = Math.max(0, Math.floor(Math.min(...ex) - 0.5)), x1 = Math.min(W - 1, Math.ceil(Math.max(...ex) - 0.5));
    const y0 = Math.max(0, Math.floor(Math.min(...ey) - 0.5)), y1 = Math.min(H - 1, Math.ceil(Math.max(...ey) - 0.5));
    if (x0 > x1 || y0 > y1) return;
    const record = rasterTris.length / 4;
    let used = false;
    for (let j = y0; j <= y1; j++) {
      const py = j + 0.5;
      for (let i = x0; i <= x1; i++) {
        const px = i + 0.5;
        let inside = true;
        for (let k = 0; k < 3 && inside; k++) {
          const k1 = (k + 1) % 3;
          const e = (ex[k1] - ex[k]) * (py - ey[k]) - (ey[k1] - ey[k]) * (px - ex[k]);
          inside = e > 0 || (e === 0 && owns[k]);
        }
        if (!inside) continue;
        // Screen-space barycentrics from the unsnapped vertices: b_k is the weight of vertex k,
        // the area of the sub-triangle opposite it.
        const b0 = ((ux[2] - ux[1]) * (py - uy[1]) - (uy[2] - uy[1]) * (px - ux[1])) / uarea;
        const b1 = ((ux[0] - ux[2]) * (py - uy[2]) - (uy[0] - uy[2]) * (px - ux[2])) / uarea;
        const b2 = 1 - b0 - b1;
        const z = b0 * zs[0] + b1 * zs[1] + b2 * zs[2];
        const pix = (H - 1 - j) * W + i; // row 0 at the top
        if (!(z < depth[pix])) continue;
        depth[pix] = z;
        winner[pix] = record;
        const q0 = b0 * ws[0], q1 = b1 * ws[1], q2 = b2 * ws[2];
        const s = q0 + q1 + q2;
        weights[pix * 2] = q1 / s;
        weights[pix * 2 + 1] = q2 / s;
        used = true;
      }
    }
    if (used) rasterTris.push(order[0], order[1], order[2], face);
  }

  for (let f = 0; f < F; f++) {
    const i0 = mode === 'flat' ? f * 3 : cells[f * 3], i1 = mode === 'flat' ? f * 3 + 1 : cells[f * 3 + 1], i2 = mode === 'flat' ? f * 3 + 2 : cells[f * 3 + 2];
    const D = store.data;
    let inside = true;
    for (const q of [i0, i1, i2]) { const o = q * S; if (!(D[o + 2] >= -D[o + 3] && D[o + 2] <= D[o + 3])) inside = false; }
    if (inside) { drawTriangle(i0, i1, i2, f); continue; }
    let poly = clipPolygon([i0, i1, i2], store, nearDist);
    if (poly.length >= 3) poly = clipPolygon(poly, store, farDist);
    for (let k = 1; k + 1 < poly.length; k++) drawTriangle(poly[0], poly[k], poly[k + 1], f);
  }

  // The fragment stage, once per visible pixel.
  const image = blankImage(W, H, scene.background);
  const hv = halfways ? scene.lights.map(() => null) : null;
  if (hv) litIndex.forEach((k) => { hv[k] = [0, 0, 0]; });
  const D = store.data;
  for (let pix = 0; pix < W * H; pix++) {
    const r = winner[pix];
    if (r < 0) continue;
    const t = r * 4;
    if (mode === 'flat') {
      const f = rasterTris[t + 3];
      c[0] = Rf(faceColor[f * 3]); c[1] = Rf(faceColor[f * 3 + 1]); c[2] = Rf(faceColor[f * 3 + 2]);
      putPixel(image, pix, c);
      continue;
    }
    const l1 = weights[pix * 2], l2 = weights[pix * 2 + 1], l0 = 1 - l1 - l2;
    const o0 = rasterTris[t] * S + 4, o1 = rasterTris[t + 1] * S + 4, o2 = rasterTris[t + 2] * S + 4;
    const at = (j) => Rf(l0 * D[o0 + j] + l1 * D[o1 + j] + l2 * D[o2 + j]);
    if (mode === 'gouraud') {
      c[0] = at(0); c[1] = at(1); c[2] = at(2);
    } else {
      p[0] = at(0); p[1] = at(1); p[2] = at(2);
      n[0] = at(3); n[1] = at(4); n[2] = at(5);
      if (hv) litIndex.forEach((k, j) => { hv[k][0] = at(6 + 3 * j); hv[k][1] = at(7 + 3 * j); hv[k][2] = at(8 + 3 * j); });
      shade(c, fs, p, n, hv);
    }
    putPixel(image, pix, c);
  }
  // For a pixel probe: what the fragment stage received at pixel (px, py), row 0 at the top.
  image.fragmentAt = (px, py) => {
    const pix = py * W + px;
    const r = winner[pix];
    if (r < 0 || px < 0 || py < 0 || px >= W || py >= H) return null;
    const t = r * 4;
    const face = rasterTris[t + 3];
    if (mode === 'flat') return { face, color: Array.from(faceColor.subarray(face * 3, face * 3 + 3)) };
    const l1 = weights[pix * 2], l2 = weights[pix * 2 + 1], l0 = 1 - l1 - l2;
    const o = [rasterTris[t] * S + 4, rasterTris[t + 1] * S + 4, rasterTris[t + 2] * S + 4];
    const varyings = Array.from({ length: K }, (_, j) => l0 * D[o[0] + j] + l1 * D[o[1] + j] + l2 * D[o[2] + j]);
    return mode === 'gouraud'
      ? { face, weights: [l0, l1, l2], color: varyings }
      : { face, weights: [l0, l1, l2], p: varyings.slice(0, 3), n: varyings.slice(3, 6), halfways: halfways ? litIndex.map((k, j) => varyings.slice(6 + 3 * j, 9 + 3 * j)) : null };
  };
  return image;
}
