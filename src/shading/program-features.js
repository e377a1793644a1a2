// What program a draw needs, decided in pure code (no `gl`, no shader text): the features of a
// scene's lights and material, the #defines the shaders are specialized with, and the integer
// signature that names the compiled program in the renderer's cache. src/gpu/shaders.js holds the
// shader texts and pastes them together; everything that decides *which* program lives here,
// so the frame (src/shading/frame.js), the JS reference and the grader read the same rule.

/** The shading modes, in the order of the keys 1, 2, 3. */
export const SHADING_MODES = Object.freeze(['flat', 'gouraud', 'phong']);
const MODE_INDEX = Object.freeze({ flat: 0, gouraud: 1, phong: 2 });

/** The most lights a scene may have: the generic program's u_lights[8] (lights-generic.glsl). */
export const MAX_LIGHTS = 8;

/** Which shader files make each shading mode's program (names under shaders/). */
export const MODE_SHADERS = Object.freeze({
  flat: Object.freeze({ vertex: 'flat.vert', fragment: 'interpolated-color.frag' }),
  gouraud: Object.freeze({ vertex: 'gouraud.vert', fragment: 'interpolated-color.frag' }),
  phong: Object.freeze({ vertex: 'phong.vert', fragment: 'phong.frag' }),
});

// Blinn-Phong's interpolated halfway vectors take one varying each; with v_position and
// v_normal that stays within the 8 varying vectors every GLSL ES 1.00 device has. Scenes with
// more lights form h per fragment instead.
export const MAX_HALFWAY_VARYINGS = 6;
// The no-renormalization pitfall's interpolated unit i per light needs a varying each:
// v_position, v_normal and v_view take three of the eight, so up to five lights; beyond that i
// stays exact.
export const MAX_LIGHT_DIR_VARYINGS = 5;

// The lecture's warnings, made visible on purpose (draw options; the app's pitfall toggles):
//   noRenormalize       Phong uses the interpolated n, v (and i) without renormalizing
//   modelMatrixNormals  normals transformed by M instead of M^-T (set on the CPU: no define)
//   noMax               diffuse without max(cos theta, 0)
//   noSpecularGuard     specular without the cos theta > 0 guard
// debugNaN rides along: a per-draw switch that marks NaN and overflow (shaders/debug.glsl).
export const PITFALL_NAMES = Object.freeze(['noRenormalize', 'modelMatrixNormals', 'noMax', 'noSpecularGuard']);
export const NO_PITFALLS = Object.freeze({ noRenormalize: false, modelMatrixNormals: false, noMax: false, noSpecularGuard: false, debugNaN: false });

const isNoFalloff = (a) => a[0] === 1 && a[1] === 0 && a[2] === 0;

/** Counts and flags the scene's program depends on (fills `out`; allocates nothing then). */
export function sceneFeatures(scene, out = {}) {
  out.point = 0; out.spot = 0; out.directional = 0; out.ambient = 0; out.attenuation = 0;
  for (let k = 0; k < scene.lights.length; k++) {
    const L = scene.lights[k];
    if (L.type === 'ambient') out.ambient = 1;
    else if (L.type === 'directional') out.directional++;
    else {
      if (L.type === 'point') out.point++; else out.spot++;
      if (!isNoFalloff(L.attenuation)) out.attenuation = 1;
    }
  }
  const ks = scene.material.ks;
  out.specular = ks[0] > 0 || ks[1] > 0 || ks[2] > 0 ? 1 : 0;
  out.blinnPhong = out.specular && scene.material.specular === 'blinn-phong' ? 1 : 0;
  out.twoSided = scene.material.twoSided ? 1 : 0;
  // The lab clamps each Gouraud vertex colour before interpolating; the textbook's demos do not.
  out.clampVertexColor = scene.gouraud?.clampVertexColor === false ? 0 : 1;
  return out;
}

/**
 * One integer that names the program a (features, mode, generic, pitfalls) needs: equal
 * integers, same program. Computed every frame without allocating.
 */
export function programSignature(f, mode, generic = false, pit = NO_PITFALLS) {
  const pitfalls = (pit.noRenormalize && mode === 'phong' ? 1 << 21 : 0) | (pit.noMax ? 1 << 22 : 0) | (pit.noSpecularGuard ? 1 << 23 : 0) | (pit.debugNaN ? 1 << 24 : 0) |
    (f.twoSided ? 1 << 18 : 0) | (mode === 'gouraud' && f.clampVertexColor === 0 ? 1 << 19 : 0);
  if (generic) return (1 << 20) | MODE_INDEX[mode] | pitfalls;
  return MODE_INDEX[mode] | (f.point << 2) | (f.spot << 6) | (f.directional << 10) |
    (f.ambient << 14) | (f.specular << 15) | (f.blinnPhong << 16) | (f.attenuation << 17) | pitfalls;
}

/** The #defines for a mode and a scene's features (see shaders/lights.glsl). A new object. */
function programDefines(f, mode, generic = false, pit = NO_PITFALLS) {
  const pitfalls = {
    PITFALL_NO_MAX: pit.noMax ? 1 : 0, PITFALL_NO_GUARD: pit.noSpecularGuard ? 1 : 0, DEBUG_NAN: pit.debugNaN ? 1 : 0,
    TWO_SIDED: f.twoSided ? 1 : 0,
    // Only Gouraud interpolates colours that could exceed [0, 1] (flat's three corners agree).
    CLAMP_VERTEX_COLOR: mode === 'gouraud' && f.clampVertexColor === 0 ? 0 : 1,
  };
  const noRenormalize = Boolean(pit.noRenormalize) && mode === 'phong';
  if (generic) return { GENERIC_LIGHTS: 1, MAX_LIGHTS, SPECULAR: 1, BLINN_PHONG: 0, HALFWAY_VARYINGS: 0, ATTENUATION: 1, LIGHT_DIR_VARYINGS: 0, PITFALL_NO_RENORMALIZE: 0, ...pitfalls };
  const lit = f.point + f.spot + f.directional;
  const halfway = !noRenormalize && mode === 'phong' && f.blinnPhong && lit > 0 && lit <= MAX_HALFWAY_VARYINGS ? lit : 0;
  const lightDirs = noRenormalize && lit > 0 && lit <= MAX_LIGHT_DIR_VARYINGS ? lit : 0;
  return {
    ...pitfalls,
    PITFALL_NO_RENORMALIZE: noRenormalize ? 1 : 0,
    LIGHT_DIR_VARYINGS: lightDirs,
    GENERIC_LIGHTS: 0,
    NUM_POINT_LIGHTS: f.point,
    NUM_SPOT_LIGHTS: f.spot,
    NUM_DIRECTIONAL_LIGHTS: f.directional,
    HAS_AMBIENT_LIGHT: f.ambient,
    ATTENUATION: f.attenuation,
    SPECULAR: f.specular,
    BLINN_PHONG: f.blinnPhong,
    HALFWAY_VARYINGS: halfway,
  };
}

// Defines by signature: the same signature always gives the same (frozen) object, so a frame
// computed every draw allocates no defines once its program has been seen.
const definesBySignature = new Map();

/**
 * The program a draw needs, into `out`: { mode, generic, signature, defines, vertexFile,
 * fragmentFile }. `features` is sceneFeatures' output.
 */
export function programOf(features, mode, generic = false, pitfalls = NO_PITFALLS, out = {}) {
  const shaders = MODE_SHADERS[mode];
  if (!shaders) throw new RangeError(`no shaders for shading mode "${mode}"; one of ${SHADING_MODES.join(', ')}`);
  const signature = programSignature(features, mode, generic, pitfalls);
  let defines = definesBySignature.get(signature);
  if (!defines) {
    defines = Object.freeze(programDefines(features, mode, generic, pitfalls));
    definesBySignature.set(signature, defines);
  }
  out.mode = mode;
  out.generic = generic;
  out.signature = signature;
  out.defines = defines;
  out.vertexFile = shaders.vertex;
  out.fragmentFile = shaders.fragment;
  return out;
}

/** The defines of `scene`'s program in `mode` (sceneFeatures, then programDefines). */
export function sceneDefines(scene, mode = scene.shading, generic = false, pitfalls = NO_PITFALLS) {
  return programDefines(sceneFeatures(scene), mode, generic, pitfalls);
}
