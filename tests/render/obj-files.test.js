// OBJ files as a user brings them, drawn headless: the file's own normals reach the pixels,
// a clockwise file draws exactly as its counter-clockwise twin, and the CLI says what it did.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createHeadlessContext, destroyHeadless } from '../../src/headless/headless-gl.js';
import { renderScene, loadSceneMesh } from '../../src/headless/render-figure.js';
import { readScene } from '../../src/scene/scene.js';
import { sphere } from '../../src/mesh/sphere.js';
import { formatOBJ } from '../../src/mesh/obj-write.js';
import { flipCells } from '../../src/mesh/winding.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-obj-'));
const SIZE = 64;
let gl;
beforeAll(() => { gl = createHeadlessContext(SIZE, SIZE); });
afterAll(() => { if (gl) destroyHeadless(gl); });

const cubeText = readFileSync(path.join(root, 'tests', 'fixtures', 'cube-vn.obj'), 'utf8');
// The same text with every face written the other way round (f a b c d -> f a d c b).
const clockwise = (text) => text.split('\n').map((l) => (l.startsWith('f ') ? (([a, ...rest]) => `f ${[a, ...rest.reverse()].join(' ')}`)(l.slice(2).trim().split(/\s+/)) : l)).join('\n');
const write = (name, text) => { writeFileSync(path.join(tmp, name), text); return name; };

// A corner of the cube toward the camera, lit straight along -z: the true normals light the
// +z face fully and leave +x and +y dark (n . l = 0); only diffuse, no ambient, no specular.
const sceneFor = (obj, extra = {}) => readScene({
  mesh: { obj, fit: false, ...extra.mesh },
  camera: { eye: [3, 2.5, 4], at: [0, 0, 0], up: [0, 1, 0] },
  material: { ka: [0, 0, 0], kd: [0.6, 0.6, 0.6], ks: [0, 0, 0], alpha: 1 },
  lights: [{ type: 'directional', direction: [0, 0, -1], Id: [1, 1, 1], Is: [0, 0, 0] }],
  background: [0, 0, 1],
  shading: extra.shading ?? 'phong',
});
const render = async (scene) => renderScene(scene, { width: SIZE, height: SIZE, gl, mesh: await loadSceneMesh(scene, tmp) });
// The cube's pixels: everything not the blue background, as [r, g, b].
const cubePixels = ({ data }) => {
  const out = [];
  for (let i = 0; i < data.length; i += 4) if (!(data[i] === 0 && data[i + 1] === 0 && data[i + 2] === 255)) out.push([data[i], data[i + 1], data[i + 2]]);
  return out;
};

describe('an OBJ file\'s own normals, on screen', () => {
  it('draws deliberately wrong normals: every face lit as if it faced the light', async () => {
    // Every vn is (0, 0, 1): by its file normals the whole cube faces the light.
    const wrong = write('cube-wrong-vn.obj', cubeText.replace(/^vn .*$/gm, 'vn 0 0 1'));
    for (const shading of ['phong', 'gouraud']) {
      const px = cubePixels(await render(sceneFor(wrong, { shading })));
      expect(px.length).toBeGreaterThan(SIZE * SIZE * 0.2);
      // kd * Id * (n . l) = 0.6 * 1 * 1, everywhere, where the cube's own +x and +y faces are dark.
      for (const [r, g, b] of px) {
        expect(Math.abs(r - 0.6 * 255)).toBeLessThanOrEqual(1);
        expect(g).toBe(r);
        expect(b).toBe(r);
      }
    }
    // The right normals: the +z face at 0.6, the two others at 0, nothing between but the edges'.
    const right = cubePixels(await render(sceneFor(write('cube-vn.obj', cubeText))));
    const lit = right.filter(([r]) => Math.abs(r - 153) <= 1).length, dark = right.filter(([r]) => r === 0).length;
    expect(lit).toBeGreaterThan(right.length * 0.2);
    expect(dark).toBeGreaterThan(right.length * 0.4);
  });
});

describe('a clockwise OBJ file', () => {
  it('draws exactly as the counter-clockwise one, with the file\'s normals and with computed ones', async () => {
    const ccw = write('cube-ccw.obj', cubeText), cw = write('cube-cw.obj', clockwise(cubeText));
    const s = sphere({ segments: 16, rings: 8 });
    const sphereCcw = write('sphere-ccw.obj', formatOBJ(s)), sphereCw = write('sphere-cw.obj', formatOBJ({ ...s, cells: flipCells(s.cells) }));
    for (const [a, b] of [[ccw, cw], [sphereCcw, sphereCw]]) {
      for (const shading of ['flat', 'gouraud', 'phong']) {
        const imgA = await render(sceneFor(a, { shading })), imgB = await render(sceneFor(b, { shading }));
        expect(Buffer.compare(Buffer.from(imgA.data), Buffer.from(imgB.data)), `${b} ${shading}`).toBe(0);
      }
    }
    // Kept as written ("ccw" forced), the clockwise cube is inside-out: its near faces are culled
    // as back faces and the far ones show, so the picture differs.
    const kept = await render(sceneFor(cw, { mesh: { winding: 'ccw' } }));
    const turned = await render(sceneFor(cw));
    expect(Buffer.compare(Buffer.from(kept.data), Buffer.from(turned.data))).not.toBe(0);
  });
});

describe('npm run render with OBJ files', () => {
  const run = (scene) => {
    const file = path.join(tmp, `${scene.name}.json`);
    writeFileSync(file, JSON.stringify(scene.json));
    return spawnSync(process.execPath, [path.join(root, 'scripts', 'render.mjs'), '--scene', file, '--out', path.join(tmp, `${scene.name}.png`), '--width', '32', '--height', '32'], { cwd: root, encoding: 'utf8' });
  };

  it('warns on stderr that it turned an inside-out mesh, and still draws it (exit status 0)', () => {
    write('cube-cw.obj', clockwise(cubeText));
    const r = run({ name: 'cw', json: { mesh: { obj: 'cube-cw.obj' } } });
    expect(r.status, r.stderr).toBe(0);
    expect(r.stderr).toMatch(/^render: warning: cube-cw\.obj: the mesh is closed and inside-out \(signed volume -8\.00 < 0/m);
    const quiet = run({ name: 'ccw', json: { mesh: { obj: 'cube-vn.obj' } } });
    expect(quiet.status, quiet.stderr).toBe(0);
    expect(quiet.stderr).toBe('');
  });

  it('reads a file whose faces name undefined normals, warning with the first line', () => {
    write('normals-missing.obj', readFileSync(path.join(root, 'tests', 'fixtures', 'normals-missing.obj'), 'utf8'));
    const r = run({ name: 'missing', json: { mesh: { obj: 'normals-missing.obj' } } });
    expect(r.status, r.stderr).toBe(0);
    expect(r.stderr).toMatch(/^render: warning: normals-missing\.obj: line 13: face vertex 1 refers to normal 2, but only 0 are defined so far/m);
  });
});
