// Scene files that round-trip and spots that stay aimed (issue 18), as a user meets them: a
// scene saved from the panel and opened in a fresh page draws the same picture and shows the
// same panel (a light switched off stays off, the wireframe and markers stay as they were); a
// scene made with the user's own OBJ reopens where that file was never opened; a preset's note
// goes when the scene stops being that preset; a spot aimed at the mesh (or at a probed point)
// still lights it after it moves; the falloff plots fold away in the phone's sheet. Each test
// starts from a freshly loaded page.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { writeFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { startApp, openApp } from '../helpers/app-page.js';

let app, page;
const DIR = mkdtempSync(path.join(tmpdir(), 'shading-lab-scene-files-'));
const W = 480, H = 320;

beforeAll(async () => {
  app = await startApp({ width: 1024, height: 700 });
  page = app.page;
});

afterAll(async () => {
  await app?.close();
});

/** A freshly loaded page (nothing opened, nothing in memory) at a viewport, its picture at W x H. */
async function fresh({ width = 1024, height = 700 } = {}) {
  await page.goto('about:blank');
  await page.setViewport({ width, height });
  await openApp(page, app.url);
  await page.evaluate((w, h) => window.lab.setSize(w, h), W, H);
  await settled();
}
const settled = () => page.evaluate(() => window.lab.settled());
const snapshot = () => page.evaluate(() => { const s = window.lab.snapshot(); return { width: s.width, height: s.height, data: Array.from(s.data) }; });
const differing = (a, b) => { let n = 0; for (let i = 0; i < a.data.length; i += 4) if (Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]) > 6) n++; return n; };
const lit = (img) => { let n = 0; for (let i = 0; i < img.data.length; i += 4) if (img.data[i] + img.data[i + 1] + img.data[i + 2] > 30) n++; return n; };
// Every controller of the panel, by folder path and label, with what it shows; and the notes.
const panelState = () => page.evaluate(() => ({
  controls: [...document.querySelectorAll('.lil-controller')].map((c) => {
    const folders = [];
    for (let g = c.closest('.lil-gui'); g; g = g.parentElement?.closest('.lil-gui')) folders.unshift(g.querySelector(':scope > .lil-title')?.textContent);
    const input = c.querySelector('select, input');
    const value = !input ? null : input.type === 'checkbox' ? input.checked : input.value;
    return `${folders.join(' / ')} / ${c.querySelector('.lil-name')?.textContent} = ${value}${input?.disabled ? ' (disabled)' : ''}`;
  }),
  notes: [...document.querySelectorAll('#gui-host .lil-note')].filter((n) => !n.hidden && n.textContent).map((n) => n.textContent),
}));
const control = (label, within = null) => page.evaluateHandle((l, w) => [...document.querySelectorAll('.lil-controller')].find((el) => el.querySelector('.lil-name')?.textContent === l
  && (!w || el.closest('.lil-gui')?.querySelector(':scope > .lil-title')?.textContent === w)), label, within);
const select = async (label, value, within) => (await (await control(label, within)).asElement().$('select')).select(value);
const typeInto = async (label, value, within) => {
  const input = await (await control(label, within)).asElement().$('input');
  await input.click({ count: 3 });
  await input.type(String(value));
  await input.press('Enter');
};
/** Click "save scene file" in the panel; the download's text, written to DIR/name. */
async function saveFromPanel(name) {
  const text = await page.evaluate(() => new Promise((resolve) => {
    const orig = URL.createObjectURL;
    URL.createObjectURL = (blob) => { URL.createObjectURL = orig; blob.text().then(resolve); return orig(blob); };
    [...document.querySelectorAll('.lil-controller button')].find((b) => b.textContent === 'save scene file').click();
  }));
  const file = path.join(DIR, name);
  writeFileSync(file, text);
  return { file, text };
}
async function openFromPanel(input, file) {
  await (await page.$(input)).uploadFile(file);
  await page.waitForFunction(() => window.lab.state && true);
  await settled();
}

describe('a scene file saved from the panel', () => {
  it('opens in a fresh page with the same picture and the same panel: lights off, wireframe, markers, layout', async () => {
    await fresh();
    await page.evaluate(() => window.lab.loadScene({
      mesh: { shape: 'sphere', segments: 20, rings: 10 },
      camera: { eye: [0, 0.6, 3.2], at: [0, 0, 0], up: [0, 1, 0] },
      lights: [
        { type: 'point', position: [2, 2, 3], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], Ia: [0.1, 0.1, 0.1] },
        { type: 'point', position: [-2, 0.5, 2], Id: [0.2, 0.5, 1], Is: [0.2, 0.5, 1] },
      ],
    }));
    await settled();
    // As the user does it: the second light switched off, the wireframe on, the markers off, the Gouraud | Phong views.
    const box = await (await control('switched on', '2: point')).asElement().$('input');
    await box.click();
    await select('wireframe', 'edges');
    await select('views', 'Gouraud | Phong');
    const markers = await (await control('light markers')).asElement().$('input');
    await markers.click();
    await settled();
    const state = await page.evaluate(() => window.lab.state);
    expect([state.view.lightsOff, state.view.wireframe, state.view.markers, state.view.layout]).toEqual([[1], 'edges', false, 'Gouraud | Phong']);
    const before = await snapshot();
    const panelBefore = await panelState();
    const { file } = await saveFromPanel('two-lights.json');

    await fresh();
    await openFromPanel('#scene-file', file);
    expect(await page.$eval('#message', (el) => el.hidden)).toBe(true);
    const after = await page.evaluate(() => window.lab.state);
    expect(after.scene).toEqual(state.scene);
    expect([after.view.lightsOff, after.view.wireframe, after.view.markers, after.view.layout]).toEqual([[1], 'edges', false, 'Gouraud | Phong']);
    expect(differing(before, await snapshot())).toBe(0);
    expect(await panelState()).toEqual(panelBefore);
  }, 120_000);

  it('carries the user\'s OBJ, so the scene reopens in a fresh page that never opened the file', async () => {
    await fresh();
    // A dodecahedron-ish closed mesh of the user's own: an octahedron, written by hand.
    const obj = path.join(DIR, 'mymesh.obj');
    writeFileSync(obj, 'v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\nf 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n');
    await openFromPanel('#file', obj);
    await page.waitForFunction(() => window.lab.scene.mesh.obj === 'mymesh.obj');
    await settled();
    const before = await snapshot();
    expect(lit(before)).toBeGreaterThan(2000);
    const scene = await page.evaluate(() => window.lab.scene);
    const { file, text } = await saveFromPanel('mymesh-scene.json');
    expect(JSON.parse(text).mesh.text).toMatch(/^v 1 0 0\n/);

    await fresh();
    await openFromPanel('#scene-file', file);
    await page.waitForFunction(() => window.lab.scene.mesh.obj === 'mymesh.obj' || !document.getElementById('message').hidden);
    await settled();
    expect(await page.$eval('#message', (el) => el.hidden || el.textContent)).toBe(true);
    expect(await page.evaluate(() => window.lab.mesh.triangleCount)).toBe(8);
    // The same scene, its mesh entry as the reader completes it (winding "auto" is what was drawn).
    expect(await page.evaluate(() => window.lab.scene)).toEqual({ ...scene, mesh: { ...scene.mesh, winding: 'auto' } });
    expect(differing(before, await snapshot())).toBe(0);
  }, 120_000);

  it('opens a second OBJ of the same name as the new mesh, and a scene whose OBJ has that name too', async () => {
    await fresh();
    const octahedron = 'v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\nf 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n';
    const tetrahedron = 'v 1 1 1\nv -1 -1 1\nv -1 1 -1\nv 1 -1 -1\nf 1 2 4\nf 1 3 2\nf 1 4 3\nf 2 3 4\n';
    // Two folders, one file name: the student edits model.obj and opens it again.
    const first = path.join(mkdtempSync(path.join(DIR, 'a-')), 'model.obj');
    const second = path.join(mkdtempSync(path.join(DIR, 'b-')), 'model.obj');
    writeFileSync(first, octahedron);
    writeFileSync(second, tetrahedron);
    await openFromPanel('#file', first);
    await page.waitForFunction(() => window.lab.scene.mesh.obj === 'model.obj');
    await settled();
    expect(await page.evaluate(() => window.lab.mesh.triangleCount)).toBe(8);
    await openFromPanel('#file', second);
    await settled();
    expect(await page.evaluate(() => window.lab.mesh.triangleCount)).toBe(4);
    // A scene file carrying its own model.obj (the octahedron again) replaces the one open.
    const sceneFile = path.join(DIR, 'model-scene.json');
    writeFileSync(sceneFile, JSON.stringify({ mesh: { obj: 'model.obj', fit: true, text: octahedron } }));
    await openFromPanel('#scene-file', sceneFile);
    await settled();
    expect(await page.$eval('#message', (el) => el.hidden || el.textContent)).toBe(true);
    expect(await page.evaluate(() => window.lab.mesh.triangleCount)).toBe(8);
    // A broken model.obj after it: its error shown, the octahedron kept and still drawn.
    const before = await snapshot();
    expect(lit(before)).toBeGreaterThan(1000);
    const broken = path.join(mkdtempSync(path.join(DIR, 'c-')), 'model.obj');
    writeFileSync(broken, 'v 1 0 0\nv 0 1 0\nf 1 2 7\n');
    await openFromPanel('#file', broken);
    await settled();
    expect(await page.$eval('#message', (el) => !el.hidden && el.textContent)).toMatch(/model\.obj/);
    expect(await page.evaluate(() => window.lab.mesh.triangleCount)).toBe(8);
    expect(differing(before, await snapshot())).toBe(0);
  }, 120_000);

  it('drops the preset\'s note when the scene stops being that preset, and keeps it while orbiting', async () => {
    await fresh();
    await select('scene', 'lost highlight (16 × 8 sphere)');
    await settled();
    expect(await page.$eval('#preset-note', (el) => !el.hidden && el.textContent)).toMatch(/The dots are the vertices/);
    await page.keyboard.press('3'); // Phong: comparing the modes is the lesson
    await page.evaluate(() => window.lab.commit({ scene: { camera: { eye: [0.5, 0.8, 3] } } }));
    await settled();
    expect(await page.$eval('#preset-note', (el) => !el.hidden && el.textContent)).toMatch(/The dots are the vertices/);
    await select('mesh', 'cube');
    await page.waitForFunction(() => window.lab.scene.mesh.shape === 'cube');
    await settled();
    expect(await page.$eval('#preset-note', (el) => el.hidden)).toBe(true);
    expect(await page.evaluate(() => [...document.querySelectorAll('.lil-controller')].find((el) => el.querySelector('.lil-name')?.textContent === 'scene').querySelector('select').value)).toBe('(choose a scene)');
  }, 120_000);
});

describe('a spot light aimed from the panel', () => {
  // A sphere at the origin lit by one narrow spot only: where the cone points is what is lit.
  const SPOT_SCENE = {
    mesh: { shape: 'sphere', segments: 32, rings: 16 },
    camera: { eye: [0, 0, 4], at: [0, 0, 0], up: [0, 1, 0] },
    lights: [{ type: 'spot', position: [0, 0, 2.5], direction: [0, 0, -1], exponent: 2, cutoff: 12, Id: [1, 1, 1], Is: [0.5, 0.5, 0.5] }],
  };
  async function spotPage() {
    await fresh();
    await page.evaluate((s) => window.lab.loadScene(s), SPOT_SCENE);
    await page.evaluate(() => window.lab.commit({ view: { markers: false } }));
    await settled();
  }

  it('keeps lighting the mesh from where it is moved when aimed at its centre; unaimed, the cone leaves it', async () => {
    await spotPage();
    const start = lit(await snapshot());
    expect(start).toBeGreaterThan(1000);
    // Unaimed, moved 2.5 to the side: the old axis points past the sphere.
    await typeInto('p0 (world).x', 2.5, '1: spot');
    await settled();
    expect(lit(await snapshot())).toBeLessThan(start / 10);
    // Back, aimed at the mesh's centre from the panel, then moved the same way.
    await typeInto('p0 (world).x', 0, '1: spot');
    await select('aim at', "the mesh's centre", '1: spot');
    await settled();
    expect((await page.evaluate(() => window.lab.scene.lights[0])).aim).toBe('center');
    await typeInto('p0 (world).x', 2.5, '1: spot');
    await settled();
    const L = await page.evaluate(() => window.lab.scene.lights[0]);
    expect(L.position).toEqual([2.5, 0, 2.5]);
    expect(L.direction.map((x) => x / Math.hypot(...L.direction))).toEqual([-Math.SQRT1_2, 0, -Math.SQRT1_2].map((x) => expect.closeTo(x, 5)));
    expect(lit(await snapshot())).toBeGreaterThan(start / 3);
    // The panel says where it is aimed.
    expect((await panelState()).notes.join(' ')).toMatch(/Aimed at the mesh's centre \(0, 0, 0\): its axis u follows as it moves/);
    // Saved and reopened, it is still aimed.
    const { file } = await saveFromPanel('aimed.json');
    const before = await snapshot();
    await fresh();
    await openFromPanel('#scene-file', file);
    expect((await page.evaluate(() => window.lab.scene.lights[0])).aim).toBe('center');
    expect(differing(before, await snapshot())).toBe(0);
  }, 120_000);

  it('aims at a clicked point of the surface and keeps aiming there as it moves', async () => {
    await spotPage();
    // Click a point up and to the right on the sphere: the probe reads it, then the spot is aimed at it.
    const r = await page.$eval('#view', (c) => { const b = c.getBoundingClientRect(); return { x: b.left, y: b.top, w: b.width, h: b.height }; });
    await page.mouse.click(r.x + r.w * 0.5 + r.h * 0.12, r.y + r.h * 0.38);
    await page.waitForFunction(() => window.lab.view.probe && window.lab.probe?.point);
    await settled();
    await page.evaluate(() => [...document.querySelectorAll('.aim-note button')].find((b) => b.textContent === 'Aim at the point the probe reads').click());
    await settled();
    const aim = (await page.evaluate(() => window.lab.scene.lights[0])).aim;
    expect(Array.isArray(aim)).toBe(true);
    expect(Math.hypot(...aim)).toBeCloseTo(1, 1); // on the unit sphere
    expect(aim[0]).toBeGreaterThan(0.1);
    expect(aim[1]).toBeGreaterThan(0.1);
    await page.evaluate(() => window.lab.commit({ view: { probe: null } }));
    await typeInto('p0 (world).y', -2, '1: spot');
    await settled();
    const L = await page.evaluate(() => window.lab.scene.lights[0]);
    const u = L.direction.map((x) => x / Math.hypot(...L.direction));
    const want = aim.map((x, i) => x - L.position[i]);
    const wl = Math.hypot(...want);
    u.forEach((x, i) => expect(x).toBeCloseTo(want[i] / wl, 4));
    expect(lit(await snapshot())).toBeGreaterThan(300);
  }, 120_000);
});

describe('the falloff plots in the phone\'s sheet', () => {
  it('fold away to one line and come back', async () => {
    await fresh({ width: 390, height: 844 });
    await page.evaluate(() => window.lab.commit({ view: { panelOpen: true } }));
    await settled();
    const toggle = await page.$('#plots-toggle');
    expect(toggle).not.toBeNull();
    const open = await page.evaluate(() => ({ plots: document.getElementById('plots').getBoundingClientRect().height, expanded: document.getElementById('plots-toggle').getAttribute('aria-expanded') }));
    expect(open.expanded).toBe('true');
    expect(open.plots).toBeGreaterThan(100);
    await toggle.click();
    await settled();
    const folded = await page.evaluate(() => ({
      hidden: document.getElementById('plots').hidden,
      toggle: document.getElementById('plots-toggle').getBoundingClientRect().height,
      expanded: document.getElementById('plots-toggle').getAttribute('aria-expanded'),
      text: document.getElementById('plots-toggle').textContent,
    }));
    expect(folded).toMatchObject({ hidden: true, expanded: 'false' });
    expect(folded.toggle).toBeGreaterThanOrEqual(24);
    expect(folded.toggle).toBeLessThan(open.plots / 3);
    expect(folded.text).toMatch(/Falloff plots/);
    await toggle.click();
    await settled();
    expect(await page.$eval('#plots', (el) => el.hidden)).toBe(false);
  }, 120_000);

  it('logged no console error', () => {
    expect(app.problems).toEqual([]);
  });
});
