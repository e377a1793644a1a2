// The public API: everything here runs in plain Node, with no browser and no GPU.
// (The renderer needs a WebGL context and the shader files: import src/renderer.js.)
export { parseOBJ, OBJError } from './mesh/obj.js';
export { sphere } from './mesh/sphere.js';
export { cube } from './mesh/cube.js';
export { teapot, bunny } from './mesh/models.js';
export { weld } from './mesh/weld.js';
export { fitUnitSphere } from './mesh/fit.js';
export { loadMesh } from './mesh/load.js';
export { faceNormals, vertexNormals, flatAttributes } from './normals.js';
export { lookAt, lookAtInverse, lookAtInverseTranspose, normalMatrix } from './camera.js';
export { modelMatrix } from './transform.js';
export { projectionMatrix } from './projection.js';
export { readScene, defaultScene, SceneError, DEFAULT_SCENE, SHADING_MODES, SHAPES, LIGHT_TYPES, SPECULAR_MODELS } from './scene.js';
export { attenuation, halfway, phongReflection, incidence, pointLightReflection, lighting, clamp01 } from './lighting.js';
