// src/headless/render-figure.js: a scene file on disk with its OBJ beside it, rendered in Node.
// Lit by one ambient light only, every covered pixel is ka * Ia exactly (in 8 bits, worked out
// by hand) and every other pixel the background; the triangle's outline says which is which.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { readSceneFile, loadSceneMesh, renderScene } from '../../src/headless/render-figure.js';

let dir;
beforeAll(() => {
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'render-figure-'));
  fs.mkdirSync(path.join(dir, 'meshes'));
  // One triangle across the view, its normal +z, towards the camera.
  fs.writeFileSync(path.join(dir, 'meshes', 'tri.obj'), 'v -1 -0.9 0\nv 1 -0.9 0\nv 0 1 0\nf 1 2 3\n');
  fs.writeFileSync(path.join(dir, 'scene.json'), JSON.stringify({
    mesh: { obj: 'meshes/tri.obj', fit: false },
    camera: { eye: [0, 0, 2], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'orthographic', left: -1, right: 1, bottom: -1, top: 1, near: 0.1, far: 10 } },
    material: { ka: [0.2, 0.4, 0.6], kd: [0, 0, 0], ks: [0, 0, 0], alpha: 1 },
    lights: [{ type: 'ambient', Ia: [1, 1, 1] }],
    background: [1, 0, 0],
    shading: 'flat',
  }));
});
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));

describe('render-figure', () => {
  it('reads a scene file, and says plainly when there is none', async () => {
    const scene = await readSceneFile(path.join(dir, 'scene.json'));
    expect(scene.material.ka).toEqual([0.2, 0.4, 0.6]);
    await expect(readSceneFile(path.join(dir, 'missing.json'))).rejects.toThrow(/cannot read scene file .*missing\.json: no such file/);
  });

  it('loads the OBJ relative to the given folder, and names the path it could not read', async () => {
    const scene = await readSceneFile(path.join(dir, 'scene.json'));
    const mesh = await loadSceneMesh(scene, dir);
    expect(mesh.positions.length / 3).toBe(3);
    await expect(loadSceneMesh(scene, os.tmpdir())).rejects.toThrow(/mesh\.obj: cannot read meshes\/tri\.obj .*no such file/);
  });

  it('renders the ambient colour where the triangle is and the background elsewhere', async () => {
    const scene = await readSceneFile(path.join(dir, 'scene.json'));
    const size = 20;
    const image = await renderScene(scene, { width: size, height: size, baseDir: dir });
    expect([image.width, image.height]).toEqual([size, size]);
    const at = (x, y) => Array.from(image.data.subarray((y * size + x) * 4, (y * size + x) * 4 + 4));
    expect(at(10, 10)).toEqual([51, 102, 153, 255]); // the middle: inside
    expect(at(10, 1)).toEqual([51, 102, 153, 255]); // just under the apex (0, 1) at the top
    expect(at(0, 0)).toEqual([255, 0, 0, 255]); // the top corners: outside
    expect(at(size - 1, 0)).toEqual([255, 0, 0, 255]);
    expect(at(10, size - 1)).toEqual([255, 0, 0, 255]); // below the base y = -0.9
  });
});
