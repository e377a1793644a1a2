// Scenes, not six edits: the presets, scene files opened and saved, a new mesh framed by the
// camera, lights placed where they show and switched off, a black picture that says why, a
// pitfall that changes nothing here and the preset where it does, zoom within its limits, and a
// two-finger pinch on a touch screen.
import { describe, it, expect, beforeAll, afterAll, beforeEach } from 'vitest';
import { writeFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { startApp, openApp } from '../helpers/app-page.js';
import { readScene } from '../../src/scene/scene.js';

let app, page;

beforeAll(async () => {
  app = await startApp({ width: 1024, height: 700 });
  page = app.page;
});

// Each test from the app freshly loaded at the viewport above, nothing stored (app.reset), so one
// failure never fails the next.
beforeEach(async () => {
  await app.reset();
});

afterAll(async () => {
  await app?.close();
});

const settled = () => page.evaluate(() => window.lab.settled());
const commit = (change) => page.evaluate((c) => window.lab.commit(c), change);
const snapshot = () => page.evaluate(() => { const s = window.lab.snapshot(); return { width: s.width, height: s.height, data: Array.from(s.data) }; });
const differing = (a, b) => { let n = 0; for (let i = 0; i < a.data.length; i += 4) if (Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]) > 6) n++; return n; };
const select = async (name, value) => {
  const h = await page.evaluateHandle((label) => [...document.querySelectorAll('.lil-controller')].find((el) => el.querySelector('.lil-name')?.textContent === label)?.querySelector('select'), name);
  await h.asElement().select(value);
};
const button = (label) => page.evaluate((l) => [...document.querySelectorAll('.lil-controller button, .lil-note button')].find((b) => b.textContent === l || b.textContent.startsWith(l)).click(), label);
// Fractions of the picture that are surface (not the background colour) and surface clipped
// white.
const exposure = (img, background = [0, 0, 0]) => {
  let surface = 0, white = 0, pale = 0;
  const bg = background.map((x) => Math.round(x * 255));
  for (let i = 0; i < img.data.length; i += 4) {
    const s = Math.abs(img.data[i] - bg[0]) + Math.abs(img.data[i + 1] - bg[1]) + Math.abs(img.data[i + 2] - bg[2]);
    if (s <= 12) continue;
    surface++;
    if (img.data[i] > 250 && img.data[i + 1] > 250 && img.data[i + 2] > 250) white++;
    if (Math.min(img.data[i], img.data[i + 1], img.data[i + 2]) > 225) pale++;
  }
  const n = img.width * img.height;
  return { surface: surface / n, white: white / n, pale: pale / n };
};

describe('scenes and lights', () => {
  it('loads each preset from the scenes menu, with its lesson, and none is blown out or black', async () => {
    const names = await page.evaluate(() => [...[...document.querySelectorAll('.lil-controller')].find((el) => el.querySelector('.lil-name')?.textContent === 'scene').querySelectorAll('option')].map((o) => o.value).slice(1));
    expect(names.length).toBeGreaterThanOrEqual(6);
    for (const name of names) {
      await select('scene', name);
      await settled();
      const e = exposure(await snapshot(), await page.evaluate(() => window.lab.scene.background));
      // The textbook's sphere fills a third of its orthographic box's width, as in the demos.
      expect(e.surface, name).toBeGreaterThan(name.startsWith('textbook') ? 0.05 : 0.1);
      expect(e.white, name).toBeLessThan(0.02);
      expect(await page.$eval('#preset-note', (el) => el.textContent), name).toMatch(/\w+/);
      expect(await page.$eval('#darkness', (el) => el.hidden), name).toBe(true);
    }
    // The lost highlight is the README's scene, in one step.
    await select('scene', 'lost highlight (16 × 8 sphere)');
    await settled();
    const s = await page.evaluate(() => window.lab.scene);
    expect([s.mesh.shape, s.mesh.segments, s.mesh.rings, s.material.alpha]).toEqual(['sphere', 16, 8, 32]);
    expect(s.lights.map((L) => [L.position, L.attenuation])).toEqual([[[1, 1, 2], [1, 0, 0]]]);
  });

  it('draws an orthographic scene round in a pane of any aspect (the box widened, never cropped), exactly as given in a pane of its own aspect', async () => {
    await page.evaluate(() => window.lab.loadPreset('textbook-shadedSphere1'));
    await commit({ view: { markers: false } });
    // The sphere's extent in pixels: where the picture is not the white background.
    const extent = (img) => {
      let x0 = Infinity, x1 = -1, y0 = Infinity, y1 = -1;
      for (let y = 0; y < img.height; y++) for (let x = 0; x < img.width; x++) {
        const o = (y * img.width + x) * 4;
        if (img.data[o] + img.data[o + 1] + img.data[o + 2] < 3 * 250) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
      }
      return { w: x1 - x0 + 1, h: y1 - y0 + 1, cx: (x0 + x1 + 1) / 2, cy: (y0 + y1 + 1) / 2 };
    };
    const differ = {};
    for (const [w, h] of [[300, 300], [600, 300], [300, 600], [450, 360]]) {
      await page.evaluate(([a, b]) => window.lab.setSize(a, b), [w, h]);
      await settled();
      const e = extent(await snapshot());
      // The unit sphere in the demo's 6 × 6 box: a third of the box's shorter side, and round.
      const d = Math.min(w, h) / 3;
      expect(Math.abs(e.w - d), `${w}×${h}: ${e.w} px wide, ${d.toFixed(1)} expected`).toBeLessThanOrEqual(2);
      expect(Math.abs(e.h - d), `${w}×${h}: ${e.h} px tall, ${d.toFixed(1)} expected`).toBeLessThanOrEqual(2);
      // About the box's centre: the middle of the pane.
      expect(Math.abs(e.cx - w / 2)).toBeLessThanOrEqual(1.5);
      expect(Math.abs(e.cy - h / 2)).toBeLessThanOrEqual(1.5);
      // The exact reference is of the picture drawn: its sphere lies where the GPU's does (no
      // silhouette of one over the background of the other).
      await commit({ view: { difference: 'mode vs exact reference' } });
      await settled();
      const far = await page.evaluate(() => window.lab.heat.differing);
      const heat = await page.evaluate(() => ({ max: window.lab.heat.max, mean: window.lab.heat.mean }));
      console.log(`${w}×${h}: sphere ${e.w}×${e.h} px; |gouraud − exact| max ${heat.max}/255, mean ${heat.mean.toFixed(3)}/255, ${far} pixels differ`);
      expect(heat.mean, `${w}×${h}`).toBeLessThan(2);
      differ[`${w}×${h}`] = far;
      await commit({ view: { difference: 'off' } });
    }
    // The same 100 px sphere at 300², 600×300 and 300×600: the same pixels differ from the
    // reference (a reference of the box unwidened would be an oval, 2× as wide or tall).
    for (const size of ['600×300', '300×600']) expect(Math.abs(differ[size] / differ['300×300'] - 1), size).toBeLessThan(0.05);
    await page.evaluate(() => window.lab.setSize(null));
    await commit({ view: { markers: true } });
  });

  it('frames the camera to a new mesh: the teapot\'s sphere is in view and whole, and the note says when a light is too close', async () => {
    await page.evaluate(() => window.lab.loadPreset('teapot'));
    await settled();
    expect(await page.$eval('#darkness', (el) => el.hidden)).toBe(true);
    await select('mesh', 'sphere');
    await page.waitForFunction(() => window.lab.scene.mesh.shape === 'sphere');
    await settled();
    const cam = await page.evaluate(() => window.lab.scene.camera);
    expect(cam.at).toEqual([0, 0, -1]); // the sphere's centre, under the scene's translate
    const img = await snapshot();
    // Whole: no surface pixel on the picture's border.
    let border = 0;
    for (let x = 0; x < img.width; x++) for (const y of [0, img.height - 1]) if (img.data[(y * img.width + x) * 4] > 12) border++;
    expect(border).toBe(0);
    expect(exposure(img).surface).toBeGreaterThan(0.2);
    // The lecture's light is 0.6 from this sphere with 1/d²: the picture says why it is white.
    expect(await page.$eval('#darkness', (el) => !el.hidden && el.textContent)).toMatch(/Light 1 is only 0\.60 from the surface.*clips at white/);
  });

  it('opens a scene file, says what is wrong with a bad one and keeps the scene, and saves the scene file', async () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'shading-lab-scenes-'));
    const good = path.join(dir, 'cube.json');
    writeFileSync(good, JSON.stringify({ mesh: { shape: 'cube' }, shading: 'flat', camera: { eye: [2, 1.5, 3] } }));
    await (await page.$('#scene-file')).uploadFile(good);
    await page.waitForFunction(() => window.lab.scene.mesh.shape === 'cube');
    await settled();
    expect(await page.evaluate(() => window.lab.scene.shading)).toBe('flat');
    const before = await snapshot();
    const sceneBefore = await page.evaluate(() => window.lab.scene);
    const bad = path.join(dir, 'bad.json');
    writeFileSync(bad, '{\n  "lights": [{ "type": "point", "Id": [1, 1, 1] }]\n}\n');
    await (await page.$('#scene-file')).uploadFile(bad);
    await page.waitForFunction(() => !document.getElementById('message').hidden);
    expect(await page.$eval('#message-title', (el) => el.textContent)).toBe('Cannot open bad.json');
    expect(await page.$eval('#message-text', (el) => el.textContent)).toMatch(/^bad\.json: lights\[0\]\.position: a point light needs a position/);
    expect(await page.evaluate(() => window.lab.scene)).toEqual(sceneBefore);
    expect(differing(before, await snapshot())).toBe(0);
    await page.keyboard.press('Escape');
    // A scene file naming a model the page does not have: the model's error, the scene stays.
    await page.evaluate(() => window.lab.openSceneText(JSON.stringify({ mesh: { obj: 'models/missing.obj' } }), 'missing.json'));
    expect(await page.$eval('#message-text', (el) => el.textContent)).toMatch(/models\/missing\.obj: no such model/);
    expect(await page.evaluate(() => window.lab.scene)).toEqual(sceneBefore);
    // Save: the download is the CLI's scene format and reads back to the same scene.
    const saved = await page.evaluate(() => new Promise((resolve) => {
      const orig = URL.createObjectURL;
      URL.createObjectURL = (blob) => { URL.createObjectURL = orig; blob.text().then((t) => resolve({ type: blob.type, text: t })); return orig(blob); };
      [...document.querySelectorAll('.lil-controller button')].find((b) => b.textContent === 'save scene file').click();
    }));
    expect(saved.type).toBe('application/json');
    const { view, ...savedScene } = readScene(saved.text, { source: 'saved' }); // and the view it is shown in (tests/e2e/scene-files.test.js)
    expect(savedScene).toEqual(sceneBefore);
    expect(view.layout).toBe(await page.evaluate(() => window.lab.view.layout));
  });

  it('places new lights where they show and apart, switches each off, and says why the picture is black', async () => {
    await page.evaluate(() => window.lab.loadPreset('blinn-phong'));
    // Without markers: a switched-off light keeps a grey one, and the pictures compare the lighting.
    await commit({ view: { layout: 'single', markers: false } });
    await settled();
    await page.evaluate(() => document.querySelectorAll('.lil-gui.lil-closed > .lil-title').forEach((t) => t.click()));
    const pictures = [await snapshot()];
    for (let k = 0; k < 3; k++) {
      await select('new light type', 'point');
      await button('add light');
      await settled();
      pictures.push(await snapshot());
      expect(differing(pictures[k], pictures[k + 1]), `light ${k + 2} adds a highlight`).toBeGreaterThan(200);
    }
    const { lights, camera } = await page.evaluate(() => window.lab.scene);
    const fovy = (camera.projection.fovy * Math.PI) / 180;
    const axis = camera.at.map((a, i) => a - camera.eye[i]);
    const unit = (v) => { const l = Math.hypot(...v); return v.map((x) => x / l); };
    for (const L of lights.slice(1)) {
      // In view: within the vertical half-angle of the view axis, in front of the eye.
      const to = unit(L.position.map((x, i) => x - camera.eye[i]));
      expect(Math.acos(to.reduce((s, x, i) => s + x * unit(axis)[i], 0))).toBeLessThan(fovy / 2);
    }
    for (let a = 1; a < lights.length; a++) for (let b = 0; b < a; b++) expect(Math.hypot(...lights[a].position.map((x, i) => x - lights[b].position[i]))).toBeGreaterThan(0.5);
    // Switched off from the panel: the picture without it, and back.
    const boxes = await page.$$eval('.lil-controller.lil-boolean', (els) => els.filter((e) => e.querySelector('.lil-name').textContent === 'switched on').length);
    expect(boxes).toBe(4);
    await page.evaluate(() => [...document.querySelectorAll('.lil-controller.lil-boolean')].filter((e) => e.querySelector('.lil-name').textContent === 'switched on')[3].querySelector('input').click());
    await settled();
    expect(await page.evaluate(() => window.lab.view.lightsOff)).toEqual([3]);
    expect(differing(pictures[3], await snapshot())).toBeGreaterThan(200);
    expect(differing(pictures[2], await snapshot())).toBe(0); // as before the fourth light came
    // Everything off: black, and the page says why.
    await commit({ view: { lightsOff: [0, 1, 2, 3] } });
    await settled();
    expect(exposure(await snapshot()).surface).toBe(0);
    expect(await page.$eval('#darkness', (el) => el.textContent)).toMatch(/All 4 lights are switched off/);
    await commit({ view: { lightsOff: [] }, scene: { lights: [] } });
    await settled();
    expect(await page.$eval('#darkness', (el) => el.textContent)).toMatch(/^No lights: the surface reflects nothing/);
    await commit({ view: { lightsOff: [], markers: true } });
  });

  it('adds lights that keep the picture in range, each told apart by the colour of its highlight and marker', async () => {
    await page.evaluate(() => window.lab.loadPreset('lost-highlight'));
    await commit({ view: { layout: 'single', wireframe: 'off', markers: false } });
    await page.evaluate(() => window.lab.setSize(400, 300));
    await settled();
    await page.evaluate(() => document.querySelectorAll('.lil-gui.lil-closed > .lil-title').forEach((t) => t.click()));
    const before = exposure(await snapshot());
    // As the tester did: point, point, spot, directional.
    for (const type of ['point', 'point', 'spot', 'directional']) {
      await select('new light type', type);
      await button('add light');
      await settled();
    }
    const after = exposure(await snapshot());
    console.log(`lost highlight: surface ${(100 * before.surface).toFixed(1)}% of the picture, clipped white ${(100 * before.white).toFixed(2)}% (near white ${(100 * before.pale).toFixed(2)}%) before, ${(100 * after.white).toFixed(2)}% (${(100 * after.pale).toFixed(2)}%) with four lights added`);
    // The sphere stays shaded: no more than a twentieth of it clipped white or near it.
    expect(after.white / after.surface).toBeLessThan(0.05);
    expect(after.pale / after.surface).toBeLessThan(0.05);
    // Each added light is a hue of its own, and its marker shows it bright (not a pale grey).
    const { lights } = await page.evaluate(() => window.lab.scene);
    const hue = (c) => { const m = Math.max(...c); return c.map((x) => x / m); };
    const added = lights.slice(1).map((L) => hue(L.Id));
    for (let a = 0; a < added.length; a++) for (let b = 0; b < a; b++) expect(Math.hypot(...added[a].map((x, i) => x - added[b][i])), `lights ${a + 2} and ${b + 2}`).toBeGreaterThan(0.3);
    // The markers: each light's marker drawn in its hue at full brightness (src/gpu/light-markers.js lifts
    // a colour c to 0.4 + 0.6 c), found in the picture pixel by pixel.
    await commit({ view: { markers: true } });
    await settled();
    const img = await snapshot();
    const marker = added.map((h) => h.map((x) => 255 * (0.4 + 0.6 * x)));
    const seen = added.map(() => 0);
    for (let i = 0; i < img.data.length; i += 4) {
      const c = [img.data[i], img.data[i + 1], img.data[i + 2]];
      marker.forEach((m, k) => { if (m.every((x, j) => Math.abs(x - c[j]) <= 12)) seen[k]++; });
    }
    console.log(`saturated marker pixels per added light: ${seen.join(', ')}`);
    for (const [k, n] of seen.entries()) expect(n, `light ${k + 2}'s marker`).toBeGreaterThan(3);
    await page.evaluate(() => window.lab.setSize(null));
  });

  it('shows "darker than ambient" in the light-behind preset: the pitfalls\' black side stands out from the background', async () => {
    await page.evaluate(() => window.lab.loadPreset('light-behind'));
    await commit({ view: { markers: false } });
    await page.evaluate(() => window.lab.setSize(400, 200));
    await settled();
    const s = await page.evaluate(() => window.lab.scene);
    const img = await snapshot();
    const bg = s.background.map((x) => Math.round(255 * x));
    // The lecture's ambient term: ka·Ia, the least a surface point gets with max(i·n, 0).
    const ambient = Math.round(255 * s.material.ka[0] * s.lights[0].Ia[0]);
    const count = (x0, x1) => {
      let seen = 0;
      for (let y = 0; y < img.height; y++) for (let x = x0; x < x1; x++) {
        const o = (y * img.width + x) * 4, c = [img.data[o], img.data[o + 1], img.data[o + 2]];
        const surface = c.some((v, k) => Math.abs(v - bg[k]) > 20);
        if (surface && Math.max(...c) < ambient - 4) seen++;
      }
      return seen;
    };
    const [correct, pitfalls] = [count(0, 200), count(200, 400)];
    console.log(`pixels darker than ambient (${ambient}/255) and told from the background ${bg}: correct pane ${correct}, with the pitfalls ${pitfalls}`);
    expect(correct).toBe(0);
    expect(pitfalls).toBeGreaterThan(500);
    await commit({ view: { markers: true } });
    await page.evaluate(() => window.lab.setSize(null));
  });

  it('says a pitfall changes no pixel only where no pixel of the picture as drawn changes (the teapot\'s missing guard at 959 × 711)', async () => {
    await page.setViewport({ width: 1280, height: 800 });
    await page.evaluate(() => window.lab.loadPreset('teapot'));
    await commit({ view: { markers: false, pitfalls: { noSpecularGuard: false } } });
    await settled();
    const note = '.pitfall-note[data-pitfall="noSpecularGuard"]';
    await page.waitForFunction((sel) => document.querySelector(sel).dataset.effect === '', { timeout: 20000 }, note); // measured with it off
    // The truth, from the picture itself: the canvas with and without the guard, inside the
    // surface (a pixel whose eight neighbours are surface too), and at its antialiased edge.
    const changed = await page.evaluate(() => {
      const a = window.lab.snapshot();
      window.lab.commit({ view: { pitfalls: { noSpecularGuard: true } } });
      const b = window.lab.snapshot();
      const bg = window.lab.scene.background.map((x) => Math.round(255 * x));
      const { width: w, height: h } = a;
      const isBg = (x, y) => { const o = (y * w + x) * 4; return [0, 1, 2].every((c) => a.data[o + c] === bg[c]); };
      let n = 0, edge = 0;
      for (let y = 1; y < h - 1; y++) for (let x = 1; x < w - 1; x++) {
        const o = (y * w + x) * 4;
        let d = 0;
        for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(a.data[o + c] - b.data[o + c]));
        if (d <= 1) continue;
        // Inside: no background around it, and no edge of one part of the surface over another
        // (the spout over the body): the canvas antialiases those too, the note's measure
        // (an offscreen framebuffer, not multisampled) does not see them, and the note says so.
        let inside = true;
        for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) {
          if (isBg(x + dx, y + dy)) inside = false;
          const q = ((y + dy) * w + x + dx) * 4;
          for (let c = 0; c < 3; c++) if (Math.abs(a.data[q + c] - a.data[o + c]) > 24) inside = false;
        }
        if (inside) n++; else edge++;
      }
      return { n, edge, width: w, height: h };
    });
    // What the panel says, once it has measured (after the picture is idle).
    await page.waitForFunction((sel) => document.querySelector(sel).dataset.effect, { timeout: 20000 }, note);
    const said = await page.$eval(note, (el) => ({ effect: el.dataset.effect, none: !el.querySelector('.no-effect').hidden, text: el.querySelector('.no-effect').textContent }));
    console.log(`no guard on the teapot at ${changed.width}×${changed.height}: ${changed.n} pixels inside the surface and ${changed.edge} at its edge change by more than 1/255; the panel says ${said.effect}${said.none ? `: "${said.text}"` : ''}`);
    // The canvas is multisampled: along every triangle edge, inside the surface too, a pixel's
    // samples may come from two triangles, so a pixel or two can move there where the note's
    // single-sampled measure sees none. "Changes" must be backed by the picture; "none" may
    // leave a few such pixels (at most 1 in 10,000 of the picture).
    const few = Math.max(3, Math.round(1e-4 * changed.width * changed.height));
    if (said.effect === 'changes') expect(changed.n).toBeGreaterThan(0);
    else expect(changed.n).toBeLessThanOrEqual(few);
    expect(said.none).toBe(said.effect === 'none');
    // It says what it measured: the picture at the size it is drawn, and where it may not look.
    if (said.none) expect(said.text).toMatch(new RegExp(`inside the surface as drawn \\(${changed.width} × ${changed.height}:.*antialiased edges`));
    await commit({ view: { markers: true, pitfalls: { noSpecularGuard: false } } });
    await page.setViewport({ width: 1024, height: 700 });
  });

  it('says when a pitfall changes no pixel here, and opens the preset where it does', async () => {
    await page.evaluate(() => window.lab.loadPreset('teapot'));
    await settled();
    await page.evaluate(() => document.querySelectorAll('.lil-gui.lil-closed > .lil-title').forEach((t) => t.click()));
    const note = () => page.$eval('.pitfall-note[data-pitfall="modelMatrixNormals"]', (el) => ({ text: el.textContent, none: !el.querySelector('.no-effect').hidden, offer: !el.querySelector('.offer').hidden }));
    expect((await note()).text).toMatch(/M\^-T/);
    await page.evaluate(() => [...document.querySelectorAll('.lil-controller')].find((el) => el.querySelector('.lil-name')?.textContent === 'normals by M, not M^-T').querySelector('input').click());
    await page.waitForFunction(() => !document.querySelector('.pitfall-note[data-pitfall="modelMatrixNormals"] .no-effect').hidden, { timeout: 5000 });
    const n = await note();
    expect(n.none && n.offer).toBe(true);
    expect(n.text).toMatch(/In this scene it changes no pixel/);
    await page.evaluate(() => document.querySelector('.pitfall-note[data-pitfall="modelMatrixNormals"] .offer').click());
    await page.waitForFunction(() => window.lab.scene.transform.scale[1] !== 1);
    await settled();
    await new Promise((r) => setTimeout(r, 600)); // the check runs when the picture is idle
    expect(await page.evaluate(() => [window.lab.view.layout, window.lab.view.pitfalls.modelMatrixNormals])).toEqual(['correct | with pitfalls', true]);
    expect((await note()).none).toBe(false);
    // The two panes, correct and with the pitfall, differ.
    const img = await snapshot();
    let d = 0;
    const half = Math.floor(img.width / 2);
    for (let y = 0; y < img.height; y++) for (let x = 0; x < half; x++) { const a = (y * img.width + x) * 4, b = a + half * 4; if (Math.abs(img.data[a] - img.data[b]) > 6) d++; }
    expect(d).toBeGreaterThan(500);
    // Each pitfall's preset shows it.
    for (const name of ['noRenormalize', 'noMax', 'noSpecularGuard']) {
      await page.evaluate((p) => document.querySelector(`.pitfall-note[data-pitfall="${p}"] .offer`).click(), name);
      await settled();
      await new Promise((r) => setTimeout(r, 600));
      expect(await page.evaluate((p) => window.lab.view.pitfalls[p], name)).toBe(true);
      expect(await page.$eval(`.pitfall-note[data-pitfall="${name}"] .no-effect`, (el) => el.hidden), name).toBe(true);
    }
  });

  it('stops zooming just outside the mesh\'s bounding sphere and at 20 times its radius', async () => {
    await page.evaluate(() => window.lab.loadPreset('lost-highlight'));
    await commit({ view: { layout: 'single' } });
    await settled();
    const c = await page.evaluate(() => { const b = document.getElementById('view').getBoundingClientRect(); return { x: b.left + b.width / 2, y: b.top + b.height / 2 }; });
    const dist = () => page.evaluate(() => Math.hypot(...window.lab.scene.camera.eye));
    await page.mouse.move(c.x, c.y);
    for (let k = 0; k < 40; k++) await page.mouse.wheel({ deltaY: -400 });
    await settled();
    const near = await dist();
    expect(near).toBeGreaterThan(1); // the sphere's radius
    expect(near).toBeLessThan(1.3);
    // The stop is said where a student looks, not only to a screen reader.
    const seen = () => page.evaluate(() => { const n = document.getElementById('notice'); const b = n.getBoundingClientRect(); return { shown: !n.hidden && b.width > 20 && b.bottom <= innerHeight, text: n.textContent }; });
    expect(await seen()).toEqual({ shown: true, text: 'Closest zoom: the eye is just outside the mesh.' });
    for (let k = 0; k < 40; k++) await page.mouse.wheel({ deltaY: 400 });
    await settled();
    expect(await seen()).toEqual({ shown: true, text: 'Farthest zoom: 20 times the mesh\'s radius.' });
    await settled();
    expect(await dist()).toBeCloseTo(20, 3);
    // The keyboard on the focused picture: + zooms in, the arrows orbit.
    await page.focus('#view');
    await page.keyboard.press('+');
    expect(await dist()).toBeLessThan(20);
    const eye = await page.evaluate(() => window.lab.scene.camera.eye);
    await page.keyboard.press('ArrowLeft');
    expect(await page.evaluate(() => window.lab.scene.camera.eye)).not.toEqual(eye);
    await page.keyboard.press('r');
  });

  it('zooms with a two-finger pinch and pans with two fingers on a touch screen', async () => {
    await page.setViewport({ width: 390, height: 844, deviceScaleFactor: 1, isMobile: true, hasTouch: true });
    await page.evaluate(() => window.lab.loadPreset('lost-highlight'));
    await settled();
    const c = await page.evaluate(() => { const b = document.getElementById('view').getBoundingClientRect(); return { x: b.left + b.width / 2, y: b.top + b.height / 2 }; });
    const cdp = await page.createCDPSession();
    const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
    const cam = () => page.evaluate(() => window.lab.scene.camera);
    const d = (k) => Math.hypot(...k.eye.map((x, i) => x - k.at[i]));
    const before = await cam();
    // Fingers 60 px apart move to 120 px apart: half as far.
    await touch('touchStart', [[c.x - 30, c.y], [c.x + 30, c.y]]);
    for (let s = 1; s <= 6; s++) await touch('touchMove', [[c.x - 30 - 5 * s, c.y], [c.x + 30 + 5 * s, c.y]]);
    await touch('touchEnd', []);
    await settled();
    const pinched = await cam();
    expect(d(pinched)).toBeCloseTo(d(before) / 2, 1);
    expect(d(pinched)).toBeGreaterThan(1); // and not into the sphere
    // Two fingers moving together: a pan (at moves), the distance kept.
    await touch('touchStart', [[c.x - 40, c.y], [c.x + 40, c.y]]);
    for (let s = 1; s <= 5; s++) await touch('touchMove', [[c.x - 40 + 12 * s, c.y + 8 * s], [c.x + 40 + 12 * s, c.y + 8 * s]]);
    await touch('touchEnd', []);
    await settled();
    const panned = await cam();
    expect(panned.at).not.toEqual(pinched.at);
    expect(d(panned)).toBeCloseTo(d(pinched), 3);
    // One finger orbits.
    await touch('touchStart', [[c.x, c.y]]);
    for (let s = 1; s <= 5; s++) await touch('touchMove', [[c.x + 15 * s, c.y]]);
    await touch('touchEnd', []);
    await settled();
    const orbited = await cam();
    expect(orbited.eye).not.toEqual(panned.eye);
    expect(orbited.at).toEqual(panned.at);
  });

  it('logged no console error', () => {
    expect(app.problems).toEqual([]);
  });
});
