// Scenes saved by the app, read by the CLI (issue 18): an embedded OBJ renders headless with no
// other file, the lights its view switches off are not drawn, and an aimed spot's axis follows
// its position in the frame every renderer reads.
import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, copyFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { decodePNG } from '../../src/headless/headless-gl.js';
import { readScene } from '../../src/scene/scene.js';
import { frameOf } from '../../src/shading/frame.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-scene-files-'));
const run = (...args) => spawnSync(process.execPath, [path.join(root, 'scripts', 'render.mjs'), ...args], { cwd: root, encoding: 'utf8' });
const OBJ = path.join(root, 'tests', 'fixtures', 'cube-vn.obj');
const render = (scene, name) => {
  const dir = mkdtempSync(path.join(tmp, `${name}-`));
  const file = path.join(dir, 'scene.json');
  writeFileSync(file, JSON.stringify(scene));
  const out = path.join(dir, 'out.png');
  const r = run('--scene', file, '--out', out, '--width', '64', '--height', '48');
  return { r, dir, png: r.status === 0 ? readFileSync(out) : null };
};
const lit = (png) => { const img = decodePNG(png); let n = 0; for (let i = 0; i < img.data.length; i += 4) if (img.data[i] > 8) n++; return n; };

describe('a scene file saved by the app, drawn headless', () => {
  const base = { mesh: { obj: 'cube.obj' }, camera: { eye: [2, 1.5, 3], at: [0, 0, 0], up: [0, 1, 0] }, lights: [{ type: 'point', position: [2, 3, 4] }, { type: 'point', position: [-3, 1, 2], Id: [0.5, 0.5, 0.5] }] };

  it('renders its embedded OBJ with no file beside it, as the scene with the file does', () => {
    const withFile = (() => {
      const dir = mkdtempSync(path.join(tmp, 'file-'));
      copyFileSync(OBJ, path.join(dir, 'cube.obj'));
      writeFileSync(path.join(dir, 'scene.json'), JSON.stringify(base));
      const r = run('--scene', path.join(dir, 'scene.json'), '--out', path.join(dir, 'out.png'), '--width', '64', '--height', '48');
      expect(r.status, r.stderr).toBe(0);
      return readFileSync(path.join(dir, 'out.png'));
    })();
    const embedded = render({ ...base, mesh: { obj: 'cube.obj', text: readFileSync(OBJ, 'utf8') } }, 'embedded');
    expect(embedded.r.status, embedded.r.stderr).toBe(0);
    expect(lit(embedded.png)).toBeGreaterThan(200);
    expect(Buffer.compare(embedded.png, withFile)).toBe(0);
    // Without the text, the same scene looks for the file, and there is none.
    const missing = render(base, 'missing');
    expect(missing.r.status).toBe(1);
    expect(missing.r.stderr).toMatch(/cube\.obj.*no such file/);
  });

  it('leaves out the lights its view switches off', () => {
    const text = readFileSync(OBJ, 'utf8');
    const off = render({ ...base, mesh: { obj: 'cube.obj', text }, view: { lightsOff: [1], wireframe: 'edges' } }, 'off');
    const without = render({ ...base, mesh: { obj: 'cube.obj', text }, lights: [base.lights[0]] }, 'without');
    const all = render({ ...base, mesh: { obj: 'cube.obj', text } }, 'all');
    expect(off.r.status, off.r.stderr).toBe(0);
    expect(Buffer.compare(off.png, without.png)).toBe(0);
    expect(Buffer.compare(off.png, all.png)).not.toBe(0);
  });
});

describe('an aimed spot in the frame', () => {
  const eyeDir = (scene) => [...frameOf(scene, { width: 8, height: 8 }).lights.spot[0].direction];
  const unit = (v) => { const l = Math.hypot(...v); return v.map((x) => x / l); };

  it('points at the mesh\'s centre from wherever it has moved, its stale direction notwithstanding', () => {
    const scene = readScene({ transform: { translate: [0.5, 0, -1] }, camera: { eye: [0, 0, 3], at: [0, 0, -1], up: [0, 1, 0] }, lights: [{ type: 'spot', position: [2, 0, -1], aim: 'center', cutoff: 20 }] });
    // The app moves the light and leaves `direction` as it was: the frame aims it anew.
    const moved = { ...scene, lights: [{ ...scene.lights[0], position: [0.5, 2, -1] }] };
    const d = eyeDir(moved);
    // The camera looks down -z with y up: eye space is world space shifted, so the axis is (0, -1, 0).
    expect(d[0]).toBeCloseTo(0, 6); expect(d[1]).toBeCloseTo(-1, 6); expect(d[2]).toBeCloseTo(0, 6);
    // Unaimed, the stale axis stays (what the issue saw: the cone leaves the object).
    const { aim, ...unaimed } = moved.lights[0];
    expect(aim).toBe('center');
    expect(eyeDir({ ...moved, lights: [unaimed] })).toEqual(unit([-1.5, 0, 0]).map((x) => Math.fround(x)));
  });

  it('points at a world point, and follows the mesh\'s translation only when aimed at its centre', () => {
    const scene = readScene({ camera: { eye: [0, 0, 3], at: [0, 0, 0], up: [0, 1, 0] }, lights: [{ type: 'spot', position: [0, 0, 2], aim: [1, 0, 2] }] });
    const d = eyeDir({ ...scene, transform: { ...scene.transform, translate: [0, 5, 0] } });
    expect(d[0]).toBeCloseTo(1, 6); expect(d[1]).toBeCloseTo(0, 6);
  });
});
