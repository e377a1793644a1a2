// The public API: everything here runs in plain Node, with no browser and no GPU.
// (The renderer needs a WebGL context and the shader files: import src/gpu/renderer.js.)
export { parseOBJ, OBJError, OBJ_SIZE_LIMIT, OBJ_MAX_WARNINGS, OBJ_NONPLANAR_RATIO } from './mesh/obj.js';
export { formatOBJ, formatFloat32 } from './mesh/obj-write.js';
export { sphere } from './mesh/sphere.js';
export { cube } from './mesh/cube.js';
export { torus, torusNormal } from './mesh/torus.js';
export { ellipsoid, ellipsoidNormal } from './mesh/ellipsoid.js';
export { sphereNormal, analyticNormal } from './mesh/analytic.js';
export { tetrasphere, TETRASPHERE_MAX_SUBDIVISIONS } from './mesh/tetrasphere.js';
export { signedVolume, flipCells, orient, WINDINGS } from './mesh/winding.js';
export { teapot, bunny } from './mesh/models.js';
export { teapotFromPatches, teapotPart, TEAPOT_PARTS } from './mesh/teapot.js';
export { weld, weldMap, WELD_TOLERANCE } from './mesh/weld.js';
export { splitCreases, CREASE_ANGLE } from './mesh/creases.js';
export { boundingBox, boundingDiagonal } from './mesh/bounds.js';
export { fitUnitSphere } from './mesh/fit.js';
export { loadMesh } from './mesh/load.js';
export { withNormals, splitByFileNormals, normalsCaption, NORMAL_SOURCES } from './mesh/prepare.js';
export { faceNormals, vertexNormals, flatAttributes, WEIGHTINGS } from './mesh/normals.js';
export { normalError } from './mesh/normal-error.js';
export { faceNormalLines, vertexNormalLines } from './gpu/normal-lines.js';
export { lookAt, lookAtInverse, lookAtInverseTranspose, normalMatrix } from './camera/camera.js';
export { modelMatrix } from './camera/transform.js';
export { projectionMatrix } from './camera/projection.js';
export { readScene, defaultScene, SceneError, DEFAULT_SCENE, SHADING_MODES, SHAPES, LIGHT_TYPES, SPECULAR_MODELS, LIGHT_SPACES, SCENE_KEYS, OBJ_NORMALS, SHAPE_NORMALS } from './scene/scene.js';
export { attenuation, halfway, phongReflection, incidence, pointLightReflection, lighting, clamp01 } from './shading/lighting.js';
