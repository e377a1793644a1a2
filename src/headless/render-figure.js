// Render a scene file to an image in Node: read and check the scene, load its mesh (OBJ paths
// are relative to the scene file), draw it with the shared renderer into headless-gl.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { readScene, litScene } from '../scene/scene.js';
import { loadMesh } from '../mesh/load.js';
import { withNormals } from '../mesh/prepare.js';
import { createRenderer } from '../gpu/renderer.js';
import { createHeadlessContext, readImage, destroyHeadless } from './headless-gl.js';

export async function readSceneFile(file) {
  let text;
  try {
    text = await readFile(file, 'utf8');
  } catch (err) {
    throw new Error(`cannot read scene file ${file}: ${err.code === 'ENOENT' ? 'no such file' : err.message}`);
  }
  return readScene(text, { source: file });
}

/** Load a scene's mesh: its embedded OBJ text, else from disk; `baseDir` is where relative OBJ paths start. */
export function loadSceneMesh(scene, baseDir = process.cwd()) {
  const readText = async (p) => {
    if (scene.mesh.text !== undefined) return scene.mesh.text;
    const file = path.resolve(baseDir, p);
    try {
      return await readFile(file, 'utf8');
    } catch (err) {
      throw new Error(`mesh.obj: cannot read ${p} (${file}): ${err.code === 'ENOENT' ? 'no such file' : err.message}`);
    }
  };
  return loadMesh(scene.mesh, { readText }).then((mesh) => withNormals(mesh, scene.normals));
}

/**
 * Render `scene` (already read) at width x height. Returns the image. Pass `gl` to reuse one
 * context (tests do); otherwise one is made and destroyed.
 */
export async function renderScene(scene, { width = 512, height = 512, mode = scene.shading, baseDir, gl: given, mesh, pitfalls } = {}) {
  const gl = given ?? createHeadlessContext(width, height);
  try {
    const renderer = createRenderer(gl);
    const gpu = renderer.upload(mesh ?? (await loadSceneMesh(scene, baseDir)));
    renderer.draw(gpu, litScene(scene), { width, height, mode, pitfalls });
    const image = readImage(gl, width, height);
    renderer.release(gpu);
    renderer.dispose();
    return image;
  } finally {
    if (!given) destroyHeadless(gl);
  }
}
