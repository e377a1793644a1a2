// The renderer's programs: what it generates for a scene, its cache (a program per signature,
// found again when a mode is toggled back) and what it does with a shader that stops compiling.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createHeadlessContext, destroyHeadless } from '../../src/node/headless.js';
import { readSceneFile, loadSceneMesh } from '../../src/node/render.js';
import { createRenderer } from '../../src/renderer.js';
import { readScene } from '../../src/scene.js';
import { LIGHTS } from '../helpers/lights.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const SCENES = path.join(here, '..', 'scenes');
const SIZE = 128;
let gl, base, mesh;

beforeAll(async () => {
  gl = createHeadlessContext(SIZE, SIZE);
  base = await readSceneFile(path.join(SCENES, 'triangle.json'));
  mesh = await loadSceneMesh(base, SCENES);
});
afterAll(() => { if (gl) destroyHeadless(gl); });

function sceneWith(lights, material = {}) {
  return readScene({ ...base, mesh: { ...base.mesh }, lights, material: { ...base.material, ...material } });
}

describe('programs generated for the scene', () => {
  it('compiles no point, spot or attenuation code for one directional light', () => {
    const renderer = createRenderer(gl);
    const scene = sceneWith(LIGHTS.directional);
    for (const mode of ['flat', 'gouraud', 'phong']) {
      const p = renderer.programFor(mode, scene);
      const src = p.source.vertex + p.source.fragment;
      expect(src).toMatch(/DirectionalLight/);
      expect(src).not.toMatch(/PointLight|SpotLight|u_pointLights|u_spotLights|attenuation\(|cosCutoff|u_lights\b/);
      expect(src).not.toMatch(/#if\s+(NUM_|ATTENUATION|SPECULAR|BLINN|HALFWAY|GENERIC|HAS_)/); // decided, not left to the GPU
    }
    renderer.dispose();
  });

  it('compiles no specular code when every ks is 0, and r . v or n . h as the material says', () => {
    const renderer = createRenderer(gl);
    const matte = renderer.programFor('phong', sceneWith(LIGHTS.point, { ks: [0, 0, 0] })).source.fragment;
    expect(matte).not.toMatch(/pow\(|cosphi/);
    const phong = renderer.programFor('phong', sceneWith(LIGHTS.point)).source.fragment;
    expect(phong).toMatch(/vec3 r = 2\.0 \* costheta \* n - i;/);
    expect(phong).not.toMatch(/dot\(n, h\)/);
    const blinn = renderer.programFor('phong', sceneWith(LIGHTS.point, { specular: 'blinn-phong' }));
    expect(blinn.source.fragment).toMatch(/dot\(n, h\)/);
    expect(blinn.source.vertex).toMatch(/v_halfway\[0\] = normalize\(i \+ v\)/);
    renderer.dispose();
  });

  it('hits the cache when a mode is toggled back, and on every frame in between', () => {
    const renderer = createRenderer(gl);
    const scene = sceneWith(LIGHTS.multi);
    const gpu = renderer.upload(mesh);
    const draw = (mode) => renderer.draw(gpu, scene, { width: SIZE, height: SIZE, mode });
    draw('phong');
    const first = renderer.programFor('phong', scene);
    draw('gouraud');
    draw('flat');
    expect(renderer.programs()).toHaveLength(3);
    for (let k = 0; k < 5; k++) { draw('phong'); draw('gouraud'); }
    expect(renderer.programs()).toHaveLength(3);
    expect(renderer.programFor('phong', scene)).toBe(first);
    // Editing a value the program does not depend on keeps it; adding a light type does not.
    scene.lights[1].Id[0] = 0.9;
    draw('phong');
    expect(renderer.programs()).toHaveLength(3);
    scene.lights.push({ type: 'directional', direction: [0, 0, -1], Id: [1, 1, 1], Is: [1, 1, 1] });
    draw('phong');
    expect(renderer.programs()).toHaveLength(4);
    renderer.release(gpu);
    renderer.dispose();
  });

  it('draws the same image with the generic program (it only branches where the specialized one was generated)', async () => {
    const scene = sceneWith(LIGHTS.multi);
    for (const mode of ['gouraud', 'phong']) {
      const renderer = createRenderer(gl);
      const gpu = renderer.upload(mesh);
      const read = () => { const px = new Uint8Array(SIZE * SIZE * 4); gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, px); return px; };
      renderer.draw(gpu, scene, { width: SIZE, height: SIZE, mode });
      const special = read();
      renderer.draw(gpu, scene, { width: SIZE, height: SIZE, mode, generic: true });
      const generic = read();
      let worst = 0;
      for (let k = 0; k < special.length; k++) worst = Math.max(worst, Math.abs(special[k] - generic[k]));
      expect(worst).toBeLessThanOrEqual(1);
      renderer.release(gpu);
      renderer.dispose();
    }
  });
});

describe('a shader that stops compiling', () => {
  it('throws a ShaderError with the info log and numbered source, and the last good program keeps drawing', async () => {
    const { SHADER_FILES } = await import('../../src/shaders.js');
    const renderer = createRenderer(gl);
    const scene = sceneWith(LIGHTS.point);
    const gpu = renderer.upload(mesh);
    const read = () => { const px = new Uint8Array(SIZE * SIZE * 4); gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, px); return px; };
    renderer.draw(gpu, scene, { width: SIZE, height: SIZE, mode: 'phong' });
    const good = read();
    renderer.setShaderFiles({ ...SHADER_FILES, 'phong.frag': SHADER_FILES['phong.frag'].replace('vec3 n = normalize(v_normal);', 'vec3 n = normalize(v_normal) + undefinedThing;') });
    let err;
    gl.clearColor(0, 0, 0, 1); gl.clear(gl.COLOR_BUFFER_BIT);
    try { renderer.draw(gpu, scene, { width: SIZE, height: SIZE, mode: 'phong' }); } catch (e) { err = e; }
    expect(err?.name).toBe('ShaderError');
    expect(err.message).toMatch(/fragment shader phong\.frag failed to compile/);
    expect(err.message).toMatch(/undefinedThing/);
    expect(err.message).toMatch(/\n\s*\d+ \| .*undefinedThing/); // the numbered line
    expect(read()).toEqual(good); // drawn with the last good program
    // Fixed again: it compiles, and the picture is the same.
    renderer.setShaderFiles(SHADER_FILES);
    renderer.draw(gpu, scene, { width: SIZE, height: SIZE, mode: 'phong' });
    expect(read()).toEqual(good);
    renderer.release(gpu);
    renderer.dispose();
  });
});
