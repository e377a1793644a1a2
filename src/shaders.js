// The shader files, and the small preprocessor that turns them into a program's source.
// Files live in shaders/ and are imported as text (Vite's ?raw; the CLI registers the same
// for Node, scripts/raw-hooks.mjs). `#include "name"` pastes a file in once; `defines` are
// written as #define lines at the top. The result is exactly what the GPU compiles, so the
// line numbers in a compile error match the numbered source we print with it.
import precisionGlsl from '../shaders/precision.glsl?raw';
import transformGlsl from '../shaders/transform.glsl?raw';
import phongReflectionGlsl from '../shaders/phong-reflection.glsl?raw';
import flatVert from '../shaders/flat.vert?raw';
import gouraudVert from '../shaders/gouraud.vert?raw';
import phongVert from '../shaders/phong.vert?raw';
import phongFrag from '../shaders/phong.frag?raw';
import interpolatedColorFrag from '../shaders/interpolated-color.frag?raw';

export const SHADER_FILES = Object.freeze({
  'precision.glsl': precisionGlsl,
  'transform.glsl': transformGlsl,
  'phong-reflection.glsl': phongReflectionGlsl,
  'flat.vert': flatVert,
  'gouraud.vert': gouraudVert,
  'phong.vert': phongVert,
  'phong.frag': phongFrag,
  'interpolated-color.frag': interpolatedColorFrag,
});

// Which files make each shading mode's program.
export const MODE_SHADERS = Object.freeze({
  flat: { vertex: 'flat.vert', fragment: 'interpolated-color.frag' },
  gouraud: { vertex: 'gouraud.vert', fragment: 'interpolated-color.frag' },
  phong: { vertex: 'phong.vert', fragment: 'phong.frag' },
});

const INCLUDE = /^[ \t]*#include[ \t]+"([^"]+)"[ \t]*$/gm;

/** Expand the includes of file `name` (each file at most once) and prepend the defines. */
export function preprocess(name, files = SHADER_FILES, defines = {}) {
  const seen = new Set();
  const expand = (file, from) => {
    const text = files[file];
    if (text === undefined) throw new Error(`shader ${from ? `${from}: ` : ''}#include "${file}": no such shader file`);
    if (seen.has(file)) return '';
    seen.add(file);
    return text.replace(INCLUDE, (_, inner) => `// ---- begin ${inner}\n${expand(inner, file).replace(/\n$/, '')}\n// ---- end ${inner}`);
  };
  const header = Object.entries(defines).map(([k, v]) => `#define ${k} ${v}\n`).join('');
  return `${header}// ---- ${name}\n${expand(name, null)}`;
}

/** The defines a scene's program needs. Later issues add more (light types, specular model). */
export function sceneDefines(scene) {
  return { NUM_POINT_LIGHTS: scene.lights.length };
}

/** Vertex and fragment source for a mode and define set, and the cache key that names them. */
export function programSource(mode, defines, files = SHADER_FILES) {
  const shaders = MODE_SHADERS[mode];
  if (!shaders) throw new Error(`no shaders for shading mode "${mode}"`);
  const key = `${mode}|${Object.keys(defines).sort().map((k) => `${k}=${defines[k]}`).join(',')}`;
  return {
    key,
    name: mode,
    vertex: preprocess(shaders.vertex, files, defines),
    fragment: preprocess(shaders.fragment, files, defines),
    vertexFile: shaders.vertex,
    fragmentFile: shaders.fragment,
  };
}
