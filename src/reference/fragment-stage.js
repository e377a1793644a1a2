// The reference's fragment stage for one fragment: the varyings of a raster triangle's three
// vertices (as vertex-stage.js stored them) blended with perspective-correct weights, rounded to
// the fragment arithmetic, then interpolated-color.frag or phong.frag through shade.js. The
// rasterizer calls it once per visible pixel; the pixel probe once, at the pixel it probes.
import { clamp01 } from '../shading/lighting.js';
import { shade } from './shade.js';

/**
 * What fragmentColor needs for the program of `frame` and the varyings' layout `vctx`
 * (vertex-stage.js vertexContext): fs (shade.js's stage in the fragment arithmetic), its
 * rounding Rf, and the per-light varyings by scene light index (lighting.js's lightingVaryings
 * reads them so) as views into one scratch buffer that each fragment fills.
 */
export function fragmentContext(frame, vctx, fs) {
  const { Hv, noRenormalize, Ld } = vctx;
  // The lit lights in the program's order (point, spot, directional): source j is srcLights[j].
  const Ls = frame.lights;
  const srcLights = [...Ls.point, ...Ls.spot, ...Ls.directional];
  const varyings = Hv || noRenormalize ? { halfways: null, lightDirs: null, view: null } : null;
  const slots = new Float64Array(3 * (2 * srcLights.length + 1));
  const vec = (k) => slots.subarray(3 * k, 3 * k + 3);
  if (Hv) { varyings.halfways = Ls.list.map(() => null); for (let j = 0; j < Hv; j++) varyings.halfways[srcLights[j].index] = vec(j); }
  if (noRenormalize) {
    varyings.view = vec(2 * srcLights.length);
    if (Ld) { varyings.lightDirs = Ls.list.map(() => null); for (let j = 0; j < Ld; j++) varyings.lightDirs[srcLights[j].index] = vec(srcLights.length + j); }
  }
  return {
    mode: vctx.mode, K: vctx.K, Hv, srcLights, nSrc: srcLights.length, vs: vctx.vs, fs, Rf: fs.ar.round, varyings, slots,
    // p and n hold the last fragment's interpolated eye position and normal (Phong).
    p: [0, 0, 0], n: [0, 0, 0],
  };
}

/**
 * The colour of the fragment with weights (l0, l1, l2) of the vertices whose varyings start at
 * D[o0 + 4], D[o1 + 4], D[o2 + 4] (Gouraud or Phong), into out.
 */
export function fragmentColor(ctx, out, D, o0, o1, o2, l0, l1, l2) {
  return ctx.mode === 'gouraud' ? gouraudColor(ctx, out, D, o0, o1, o2, l0, l1, l2) : phongColor(ctx, out, D, o0, o1, o2, l0, l1, l2);
}

/** fragmentColor in Gouraud: interpolated-color.frag. Apart from Phong's, so each is small enough to inline. */
export function gouraudColor(ctx, out, D, o0, o1, o2, l0, l1, l2) {
  const Rf = ctx.Rf;
  const a = o0 + 4, b = o1 + 4, d = o2 + 4;
  out[0] = Rf(l0 * D[a] + l1 * D[b] + l2 * D[d]);
  out[1] = Rf(l0 * D[a + 1] + l1 * D[b + 1] + l2 * D[d + 1]);
  out[2] = Rf(l0 * D[a + 2] + l1 * D[b + 2] + l2 * D[d + 2]);
  // Unclamped corners (CLAMP_VERTEX_COLOR 0): the framebuffer clamps the blend.
  return ctx.vs.clamp ? out : clamp01(out, out);
}

/** fragmentColor in Phong: phong.frag. */
export function phongColor(ctx, out, D, o0, o1, o2, l0, l1, l2) {
  const { Rf, p, n } = ctx;
  const a = o0 + 4, b = o1 + 4, d = o2 + 4;
  for (let j = 0; j < 3; j++) {
    p[j] = Rf(l0 * D[a + j] + l1 * D[b + j] + l2 * D[d + j]);
    n[j] = Rf(l0 * D[a + 3 + j] + l1 * D[b + 3 + j] + l2 * D[d + 3 + j]);
  }
  // Apart, so that phongColor stays small enough to inline with the loop's other calls.
  if (ctx.K > 6) perLightVaryings(ctx, D, a, b, d, l0, l1, l2);
  return shade(out, ctx.fs, p, n, ctx.varyings);
}

// The per-light varyings into ctx.slots: h per light, then v and i per light, read in the
// order vertexOut stored them.
function perLightVaryings(ctx, D, a, b, d, l0, l1, l2) {
  const { Rf, slots, Hv, nSrc } = ctx;
  for (let e = 0, K = ctx.K; e < K - 6; e++) {
    const val = Rf(l0 * D[a + 6 + e] + l1 * D[b + 6 + e] + l2 * D[d + 6 + e]);
    const j = Math.floor(e / 3), comp = e % 3;
    if (j < Hv) slots[3 * j + comp] = val;
    else if (j === Hv) slots[3 * 2 * nSrc + comp] = val;
    else slots[3 * (nSrc + j - Hv - 1) + comp] = val;
  }
}
