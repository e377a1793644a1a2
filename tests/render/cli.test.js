// The CLI as a user runs it: npm run render -- --scene ... --out ...
import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { decodePNG } from '../../src/headless/headless-gl.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-cli-'));
const run = (...args) => spawnSync(process.execPath, [path.join(root, 'scripts', 'render.mjs'), ...args], { cwd: root, encoding: 'utf8' });

describe('npm run render', () => {
  it('writes a PNG of the asked size for each mode', () => {
    for (const mode of ['flat', 'gouraud', 'phong']) {
      const out = path.join(tmp, `cube-${mode}.png`);
      const r = run('--scene', 'tests/scenes/cube.json', '--out', out, '--mode', mode, '--width', '96', '--height', '64');
      expect(r.status, r.stderr).toBe(0);
      const img = decodePNG(readFileSync(out));
      expect([img.width, img.height]).toEqual([96, 64]);
      // The cube.json background is 0.05 grey; the cube covers the centre.
      const at = (x, y) => img.data[(y * 96 + x) * 4 + 2];
      expect(Math.abs(at(0, 0) - 0.05 * 255)).toBeLessThanOrEqual(1);
      expect(at(48, 32)).toBeGreaterThan(40);
    }
  });

  it('exits non-zero and names the bad field for a bad scene, writing nothing', () => {
    const scene = path.join(tmp, 'bad.json');
    writeFileSync(scene, JSON.stringify({ mesh: { shape: 'cube' }, lights: [{ type: 'point', position: [0, 0, 1], attenuation: [0, 0, 0] }] }));
    const out = path.join(tmp, 'bad.png');
    const r = run('--scene', scene, '--out', out);
    expect(r.status).toBe(1);
    expect(r.stderr).toContain('lights[0].attenuation');
    expect(r.stderr).toContain('divides by zero');
    expect(r.stderr).not.toMatch(/\n\s+at /); // a message, not a stack trace
    expect(existsSync(out)).toBe(false);
  });

  it('says which line of a broken JSON file is wrong', () => {
    const scene = path.join(tmp, 'broken.json');
    writeFileSync(scene, '{\n  "shading": "phong",\n  "mesh": { "shape": "cube" }\n  "lights": []\n}\n');
    const r = run('--scene', scene, '--out', path.join(tmp, 'x.png'));
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/broken\.json: line 4: not valid JSON/);
  });

  it('names a missing OBJ file, a bad option and a missing argument', () => {
    const scene = path.join(tmp, 'missing-obj.json');
    writeFileSync(scene, JSON.stringify({ mesh: { obj: 'nowhere.obj' } }));
    const r1 = run('--scene', scene, '--out', path.join(tmp, 'y.png'));
    expect(r1.status).toBe(1);
    expect(r1.stderr).toMatch(/nowhere\.obj/);
    const r2 = run('--scene', 'tests/scenes/cube.json', '--out', path.join(tmp, 'z.png'), '--mode', 'toon');
    expect(r2.status).toBe(2);
    expect(r2.stderr).toMatch(/--mode must be flat, gouraud or phong/);
    const r3 = run('--out', path.join(tmp, 'z.png'));
    expect(r3.status).toBe(2);
    expect(r3.stderr).toMatch(/--scene is required/);
  });
});

describe('npm run render -- --print-glsl', () => {
  it('prints both generated stages for the scene and mode, and nothing else is needed', () => {
    const scene = path.join(tmp, 'dir.json');
    writeFileSync(scene, JSON.stringify({ lights: [{ type: 'directional', direction: [0, -1, 0] }] }));
    const r = spawnSync(process.execPath, [path.join(root, 'scripts', 'render.mjs'), '--scene', scene, '--print-glsl', '--mode', 'phong'], { cwd: root, encoding: 'utf8', env: { ...process.env, DISPLAY: '' } });
    expect(r.status, r.stderr).toBe(0);
    expect(r.stdout).toMatch(/\/\/ ======== phong: vertex shader \(phong\.vert\)/);
    expect(r.stdout).toMatch(/\/\/ ======== phong: fragment shader \(phong\.frag\)/);
    expect(r.stdout).toMatch(/#define NUM_DIRECTIONAL_LIGHTS 1/);
    expect(r.stdout).toMatch(/uniform DirectionalLight u_directionalLights\[NUM_DIRECTIONAL_LIGHTS\];/);
    expect(r.stdout).not.toMatch(/PointLight|SpotLight/);
  });

  it('prints the program the picture is drawn with: a light the scene\'s view switches off is not in it', () => {
    const scene = path.join(tmp, 'off.json');
    writeFileSync(scene, JSON.stringify({ lights: [{ type: 'directional', direction: [0, -1, 0] }, { type: 'spot', position: [0, 2, 2], direction: [0, -1, -1] }], view: { lightsOff: [1] } }));
    const r = spawnSync(process.execPath, [path.join(root, 'scripts', 'render.mjs'), '--scene', scene, '--print-glsl', '--mode', 'phong'], { cwd: root, encoding: 'utf8', env: { ...process.env, DISPLAY: '' } });
    expect(r.status, r.stderr).toBe(0);
    expect(r.stdout).toMatch(/#define NUM_DIRECTIONAL_LIGHTS 1/);
    expect(r.stdout).toMatch(/#define NUM_SPOT_LIGHTS 0/);
  });
});

describe('npm run render --pitfall', () => {
  const sceneFile = path.join(tmp, 'squashed.json');
  const scene = { mesh: { shape: 'sphere', segments: 24, rings: 12 }, transform: { scale: [1.6, 0.5, 1] }, lights: [{ type: 'point', position: [2, 2, 2] }, { type: 'point', position: [-2, -1, -2] }] };
  writeFileSync(sceneFile, JSON.stringify(scene));
  const render = (file, ...extra) => {
    const out = path.join(tmp, `${path.basename(file, '.json')}-${extra.join('-') || 'none'}.png`);
    const r = run('--scene', file, '--out', out, '--width', '64', '--height', '64', ...extra);
    expect(r.status, r.stderr).toBe(0);
    return { r, img: decodePNG(readFileSync(out)) };
  };
  const same = (a, b) => a.data.every((x, k) => x === b.data[k]);

  it('draws each named mistake, as the scene file\'s own pitfalls would, and says so', () => {
    const clean = render(sceneFile).img;
    for (const name of ['noMax', 'modelMatrixNormals', 'noSpecularGuard', 'noRenormalize']) {
      const { r, img } = render(sceneFile, '--pitfall', name);
      expect(r.stdout).toContain(`pitfalls: ${name}`);
      expect(same(img, clean), `${name} changes the picture`).toBe(false);
      const inFile = path.join(tmp, `in-file-${name}.json`);
      writeFileSync(inFile, JSON.stringify({ ...scene, pitfalls: { [name]: true } }));
      expect(same(render(inFile).img, img), `${name}: flag and scene file agree`).toBe(true);
    }
    // Repeatable: two at once differ from each alone.
    const both = render(sceneFile, '--pitfall', 'noMax', '--pitfall', 'modelMatrixNormals').img;
    expect(same(both, render(sceneFile, '--pitfall', 'noMax').img)).toBe(false);
  });

  it('refuses an unknown pitfall by name, listing the known ones', () => {
    const r = run('--scene', sceneFile, '--out', path.join(tmp, 'x.png'), '--pitfall', 'noMaxx');
    expect(r.status).toBe(2);
    expect(r.stderr).toContain('"noMaxx"');
    expect(r.stderr).toContain('noSpecularGuard');
  });
});

