// The renderer's programs: what it generates for a scene, its cache (a program per signature,
// found again when a mode is toggled back) and what it does with a shader that stops compiling.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { vec3 } from 'gl-matrix';
import { createHeadlessContext, destroyHeadless, readImage } from '../../../src/headless/headless-gl.js';
import { readSceneFile, loadSceneMesh, renderScene } from '../../../src/headless/render-figure.js';
import { createRenderer } from '../../../src/gpu/renderer.js';
import { frameOf } from '../../../src/shading/frame.js';
import { readScene } from '../../../src/scene/scene.js';
import { lighting, clamp01 } from '../../../src/shading/lighting.js';
import { LIGHTS } from '../../helpers/lights.js';
import { pixel } from '../../helpers/baseline.js';
import { pixelRay, hitPlaneZ0, barycentric2 } from '../../helpers/rays.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const SCENES = path.join(here, '..', '..', 'scenes');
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
  // What the linked program takes (gl.getActiveUniform), not what its source text says.
  const activeUniforms = (p) => {
    const names = [];
    for (let k = 0; k < gl.getProgramParameter(p.program, gl.ACTIVE_UNIFORMS); k++) names.push(gl.getActiveUniform(p.program, k).name);
    return names;
  };

  it('links no point, spot or attenuation inputs for one directional light (and does for the lights that need them)', () => {
    const renderer = createRenderer(gl);
    for (const mode of ['flat', 'gouraud', 'phong']) {
      const one = activeUniforms(renderer.programFor(mode, sceneWith(LIGHTS.directional)));
      expect(one).toContain('u_directionalLights[0].direction');
      expect(one.filter((n) => /point|spot|u_lights|attenuation|cosCutoff|exponent/i.test(n))).toEqual([]);
      // The same question of a program that has them, so the question can tell.
      const all = activeUniforms(renderer.programFor(mode, sceneWith(LIGHTS.multi)));
      expect(all).toContain('u_pointLights[1].attenuation');
      expect(all).toContain('u_spotLights[0].cosCutoff');
      expect(all).toContain('u_directionalLights[0].direction');
      // Decided when generated, not left to the GPU: no lab switch survives in the source.
      const p = renderer.programFor(mode, sceneWith(LIGHTS.directional));
      expect(p.source.vertex + p.source.fragment).not.toMatch(/#if\s+(NUM_|ATTENUATION|SPECULAR|BLINN|HALFWAY|GENERIC|HAS_)/);
    }
    renderer.dispose();
  });

  it('generates no specular term when every ks is 0 (a ks uploaded by hand changes nothing), and r . v or n . h as the material says', async () => {
    // Flat shading lights the whole triangle by the equation at its centroid: one colour per
    // frame, worked out here with the twin.
    const verts = [0, 1, 2].map((k) => [...mesh.positions.subarray(k * 3, k * 3 + 3)]);
    const centroid = [0, 1, 2].map((c) => (verts[0][c] + verts[1][c] + verts[2][c]) / 3);
    const at = hitPlaneZ0(pixelRay(sceneWith(LIGHTS.point), SIZE, SIZE, 64, 70));
    expect(Math.min(...barycentric2(at, ...verts))).toBeGreaterThan(0.1); // pixel (64, 70) is well inside
    const twin = (scene) => clamp01([], lighting([], scene.lights, scene.material, centroid, [0, 0, 1], vec3.normalize([], vec3.sub([], scene.camera.eye, centroid))));
    const shiny = sceneWith(LIGHTS.point, { ks: [1, 1, 1], alpha: 2 }), matte = sceneWith(LIGHTS.point, { ks: [0, 0, 0], alpha: 2 });
    const highlight = twin(shiny), none = twin(matte);
    expect(Math.max(...[0, 1, 2].map((c) => highlight[c] - none[c]))).toBeGreaterThan(20 / 255);
    const renderer = createRenderer(gl);
    const gpu = renderer.upload(mesh);
    const drawn = (frame) => { renderer.drawFrame(gpu, frame); return pixel(readImage(gl, SIZE, SIZE), 64, 70); };
    const close = (got, want) => { for (let c = 0; c < 3; c++) expect(Math.abs(got[c] - want[c]), `${got} vs ${want}`).toBeLessThanOrEqual(1 / 255); };
    // The matte scene's program, handed a frame whose material has ks = 1: it has no term to
    // use it in, so it draws the matte colour; the shiny scene's program draws the highlight.
    const matteFrame = frameOf(matte, { width: SIZE, height: SIZE, mode: 'flat' });
    matteFrame.material = shiny.material;
    close(drawn(matteFrame), none);
    close(drawn(frameOf(shiny, { width: SIZE, height: SIZE, mode: 'flat' })), highlight);
    renderer.release(gpu);
    renderer.dispose();

    // Flat shading lights the whole triangle by the equation at its centroid, so each specular
    // model is one colour, worked out here with the twin: they differ, and each is what is drawn.
    const drawnBy = {}, want = {};
    for (const specular of ['phong', 'blinn-phong']) {
      const scene = sceneWith(LIGHTS.point, { specular });
      const v = vec3.normalize([], vec3.sub([], scene.camera.eye, centroid));
      want[specular] = clamp01([], lighting([], scene.lights, scene.material, centroid, [0, 0, 1], v));
      const image = await renderScene(scene, { width: SIZE, height: SIZE, mode: 'flat', gl, mesh });
      drawnBy[specular] = pixel(image, 64, 70);
    }
    expect(Math.max(...[0, 1, 2].map((c) => Math.abs(want.phong[c] - want['blinn-phong'][c])))).toBeGreaterThan(10 / 255);
    for (const specular of ['phong', 'blinn-phong']) {
      close(drawnBy[specular], want[specular]);
    }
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
    const { SHADER_FILES } = await import('../../../src/gpu/shaders.js');
    const renderer = createRenderer(gl);
    const scene = sceneWith(LIGHTS.point);
    const gpu = renderer.upload(mesh);
    const read = () => { const px = new Uint8Array(SIZE * SIZE * 4); gl.readPixels(0, 0, SIZE, SIZE, gl.RGBA, gl.UNSIGNED_BYTE, px); return px; };
    renderer.draw(gpu, scene, { width: SIZE, height: SIZE, mode: 'phong' });
    const good = read();
    // Broken by an added line (not by editing one the test would have to know): any shader text.
    renderer.setShaderFiles({ ...SHADER_FILES, 'phong.frag': `${SHADER_FILES['phong.frag']}\nfloat brokenHelper() { return undefinedThing; }\n` });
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
