// The shader files, and a program's source made from them. Which program a scene needs (its
// files and defines) is decided in pure code, src/shading/program-features.js. The preprocessor
// (glsl-preprocess.js) pastes includes and decides the lab's own #if switches, so a program's
// source holds only the code its scene needs, and the line numbers in a compile error match the
// numbered source printed with it.
// Files live in shaders/ and are imported as text (Vite's ?raw; the CLI and benches register the
// same for Node, scripts/raw-hooks.mjs).
import precisionGlsl from '../../shaders/precision.glsl?raw';
import transformGlsl from '../../shaders/transform.glsl?raw';
import phongReflectionGlsl from '../../shaders/phong-reflection.glsl?raw';
import lightsGlsl from '../../shaders/lights.glsl?raw';
import lightsGenericGlsl from '../../shaders/lights-generic.glsl?raw';
import flatVert from '../../shaders/flat.vert?raw';
import gouraudVert from '../../shaders/gouraud.vert?raw';
import phongVert from '../../shaders/phong.vert?raw';
import phongFrag from '../../shaders/phong.frag?raw';
import interpolatedColorFrag from '../../shaders/interpolated-color.frag?raw';
import debugGlsl from '../../shaders/debug.glsl?raw';
import { preprocess } from './glsl-preprocess.js';
import { MODE_SHADERS } from '../shading/program-features.js';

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
