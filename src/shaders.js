// The shader files, and the program generator: which files make a mode's program and which
// switches (defines) a scene needs. The preprocessor (glsl-preprocess.js) pastes includes and
// decides the lab's own #if switches, so a program's source holds only the code its scene needs,
// and the line numbers in a compile error match the numbered source printed with it.
// Files live in shaders/ and are imported as text (Vite's ?raw; the CLI and benches register the
// same for Node, scripts/raw-hooks.mjs).
import precisionGlsl from '../shaders/precision.glsl?raw';
import transformGlsl from '../shaders/transform.glsl?raw';
import phongReflectionGlsl from '../shaders/phong-reflection.glsl?raw';
import lightsGlsl from '../shaders/lights.glsl?raw';
import lightsGenericGlsl from '../shaders/lights-generic.glsl?raw';
import flatVert from '../shaders/flat.vert?raw';
import gouraudVert from '../shaders/gouraud.vert?raw';
import phongVert from '../shaders/phong.vert?raw';
import phongFrag from '../shaders/phong.frag?raw';
import interpolatedColorFrag from '../shaders/interpolated-color.frag?raw';
import debugGlsl from '../shaders/debug.glsl?raw';
import { preprocess } from './glsl-preprocess.js';

export { preprocess };

export const SHADER_FILES = Object.freeze({
  'precision.glsl': precisionGlsl,
  'transform.glsl': transformGlsl,
  'phong-reflection.glsl': phongReflectionGlsl,
  'lights.glsl': lightsGlsl,
  'lights-generic.glsl': lightsGenericGlsl,
  'flat.vert': flatVert,
  'gouraud.vert': gouraudVert,
  'phong.vert': phongVert,
  'phong.frag': phongFrag,
  'interpolated-color.frag': interpolatedColorFrag,
  'debug.glsl': debugGlsl,
});

// Which files make each shading mode's program.
export const MODE_SHADERS = Object.freeze({
  flat: { vertex: 'flat.vert', fragment: 'interpolated-color.frag' },
  gouraud: { vertex: 'gouraud.vert', fragment: 'interpolated-color.frag' },
  phong: { vertex: 'phong.vert', fragment: 'phong.frag' },
});
const MODE_INDEX = { flat: 0, gouraud: 1, phong: 2 };

// Blinn-Phong's interpolated halfway vectors take one varying each; with v_position and
// v_normal that stays within the 8 varying vectors every GLSL ES 1.00 device has. Scenes with
// more lights form h per fragment instead.
export const MAX_HALFWAY_VARYINGS = 6;

const isNoFalloff = (a) => a[0] === 1 && a[1] === 0 && a[2] === 0;

/** Counts and flags the scene's program depends on (no allocation: fills `out`). */
export function sceneFeatures(out, scene) {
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
  return out;
}

// The lecture's warnings, made visible on purpose (draw options; the app's pitfall toggles):
//   noRenormalize       Phong uses the interpolated n, v (and i) without renormalizing
//   modelMatrixNormals  normals transformed by M instead of M^-T (set on the CPU: no define)
//   noMax               diffuse without max(cos theta, 0)
//   noSpecularGuard     specular without the cos theta > 0 guard
export const PITFALLS = Object.freeze(['noRenormalize', 'modelMatrixNormals', 'noMax', 'noSpecularGuard']);
export const NO_PITFALLS = Object.freeze({ noRenormalize: false, modelMatrixNormals: false, noMax: false, noSpecularGuard: false, debugNaN: false });

/**
 * One integer that names the program a (mode, scene, pitfalls) needs: equal integers, same
 * program. Computed every frame without allocating, so the renderer finds its cached program.
 */
export function programSignature(f, mode, generic = false, pit = NO_PITFALLS) {
  const pitfalls = (pit.noRenormalize && mode === 'phong' ? 1 << 21 : 0) | (pit.noMax ? 1 << 22 : 0) | (pit.noSpecularGuard ? 1 << 23 : 0) | (pit.debugNaN ? 1 << 24 : 0);
  if (generic) return (1 << 20) | MODE_INDEX[mode] | pitfalls;
  return MODE_INDEX[mode] | (f.point << 2) | (f.spot << 6) | (f.directional << 10) |
    (f.ambient << 14) | (f.specular << 15) | (f.blinnPhong << 16) | (f.attenuation << 17) | pitfalls;
}

/** The #defines for a mode and a scene's features (see shaders/lights.glsl). */
export function programDefines(f, mode, generic = false, pit = NO_PITFALLS) {
  // debugNaN rides along with the pitfalls: a per-draw switch that changes the program.
  const pitfalls = { PITFALL_NO_MAX: pit.noMax ? 1 : 0, PITFALL_NO_GUARD: pit.noSpecularGuard ? 1 : 0, DEBUG_NAN: pit.debugNaN ? 1 : 0 };
  const noRenormalize = Boolean(pit.noRenormalize) && mode === 'phong';
  if (generic) return { GENERIC_LIGHTS: 1, SPECULAR: 1, BLINN_PHONG: 0, HALFWAY_VARYINGS: 0, ATTENUATION: 1, LIGHT_DIR_VARYINGS: 0, PITFALL_NO_RENORMALIZE: 0, ...pitfalls };
  const lit = f.point + f.spot + f.directional;
  const halfway = !noRenormalize && mode === 'phong' && f.blinnPhong && lit > 0 && lit <= MAX_HALFWAY_VARYINGS ? lit : 0;
  // The pitfall's interpolated unit i per light needs a varying each: v_position, v_normal and
  // v_view take three of the eight, so up to five lights; beyond that i stays exact.
  const lightDirs = noRenormalize && lit > 0 && lit <= 5 ? lit : 0;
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

/** The defines of `scene`'s program in `mode` (a convenience over sceneFeatures + programDefines). */
export function sceneDefines(scene, mode = scene.shading, generic = false, pitfalls = NO_PITFALLS) {
  return programDefines(sceneFeatures({}, scene), mode, generic, pitfalls);
}

/** Vertex and fragment source for a mode and define set, and the cache key that names them. */
export function programSource(mode, defines, files = SHADER_FILES) {
  const shaders = MODE_SHADERS[mode];
  if (!shaders) throw new Error(`no shaders for shading mode "${mode}"`);
  const key = `${mode}|${Object.keys(defines).sort().map((k) => `${k}=${defines[k]}`).join(',')}`;
  return {
    key,
    name: mode,
    defines,
    vertex: preprocess(shaders.vertex, files, defines),
    fragment: preprocess(shaders.fragment, files, defines),
    vertexFile: shaders.vertex,
    fragmentFile: shaders.fragment,
  };
}
