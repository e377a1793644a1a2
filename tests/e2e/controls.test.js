// Every control in the panel, exercised once as a user would (select, click, type), and the
// page left of the panel must change — or the test says why it should not. The test starts from
// a freshly loaded app (beforeEach).
import { describe, it, expect, beforeAll, afterAll, beforeEach } from 'vitest';
import { PNG } from 'pngjs';
import { startApp } from '../helpers/app-page.js';

let app, page;

// Controls whose effect is not on the page by design.
const NO_VISIBLE_CHANGE = {
  'new light type': 'only chooses what "add light" adds (exercised by it next)',
  'save PNG (s)': 'downloads a file; tests/e2e/robust.test.js checks the PNG',
  'open an OBJ file… (or drop one)': 'opens the system file picker; tests/e2e/robust.test.js loads a file through it',
  'hard edges (crease)': 'the 24 x 12 sphere has no edge sharper than 30 degrees, so nothing splits; tests/render/normals.test.js creases the cube',
  'error budget (/255, p99)': 'a parameter of "choose the cheapest", exercised next; tests/e2e/app.test.js checks its effect',
  'open scene file…': 'opens the system file picker; tests/e2e/scenes.test.js opens scene files through it',
  'save scene file': 'downloads a file; tests/e2e/scenes.test.js reads the scene file back',
  'at.z': 'after the eye.x, eye.y, at.x and at.y edits before it, eye and at share x and y, so moving at.z slides it along the line of sight: the view direction, hence the picture, stays',
};

beforeAll(async () => {
  app = await startApp({ width: 900, height: 700 });
  page = app.page;
});

// Each test from the app freshly loaded (app.reset), then set up as below.
beforeEach(async () => {
  await app.reset();
  // Start from a sphere, so its segments and rings controls are shown; a spot light, so every
  // light control exists.
  await page.evaluate(() => window.lab.loadScene({
    mesh: { shape: 'sphere', segments: 24, rings: 12 },
    lights: [
      { type: 'point', position: [1.5, 1, 2], Ia: [0.1, 0.1, 0.1], Id: [0.7, 0.7, 0.7], Is: [0.7, 0.7, 0.7], attenuation: [1, 0, 0.05] },
      { type: 'spot', position: [-1, 1, 2], direction: [0.4, -0.4, -1], exponent: 5, cutoff: 35, Ia: [0, 0, 0], Id: [0.6, 0.6, 0.6], Is: [0.5, 0.5, 0.5], attenuation: [1, 0, 0] },
    ],
  }));
  // Open every folder.
  await page.evaluate(() => document.querySelectorAll('.lil-gui.lil-closed > .lil-title').forEach((t) => t.click()));
  await new Promise((r) => setTimeout(r, 400));
});

afterAll(async () => {
  await app?.close();
});

// The page but the panel's own controls (canvas, overlays, captions, plots, probe, GLSL), as raw
// RGBA: the part of the lil-gui panel in view is blanked (its box runs on below the scrolled
// host, over the plots and the GLSL, which must count).
async function view() {
  const r = await page.evaluate(() => {
    const b = document.querySelector('.lil-gui.lil-root').getBoundingClientRect(), h = document.getElementById('gui-host').getBoundingClientRect();
    const top = Math.max(b.top, h.top), bottom = Math.min(b.bottom, h.bottom);
    return { x: Math.floor(b.left), y: Math.floor(top), w: Math.ceil(b.width), h: Math.ceil(bottom - top) };
  });
  const png = PNG.sync.read(await page.screenshot());
  for (let y = Math.max(0, r.y); y < Math.min(png.height, r.y + r.h); y++) png.data.fill(0, (y * png.width + Math.max(0, r.x)) * 4, (y * png.width + Math.min(png.width, r.x + r.w)) * 4);
  return png.data;
}
const settle = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 60)))));
const changed = (a, b) => { let n = 0; for (let i = 0; i < a.length; i += 4) if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 6) n++; return n; };

// Every controller, by folder path and label, in panel order.
const listControls = () => page.evaluate(() => [...document.querySelectorAll('.lil-controller')].map((c) => {
  const folders = [];
  for (let g = c.closest('.lil-gui'); g; g = g.parentElement?.closest('.lil-gui')) folders.unshift(g.querySelector(':scope > .lil-title')?.textContent);
  return { id: `${folders.join(' / ')} / ${c.querySelector('.lil-name')?.textContent}`, name: c.querySelector('.lil-name')?.textContent, type: [...c.classList].find((x) => x !== 'lil-controller' && x.startsWith('lil-')), visible: c.offsetParent !== null };
}));

async function act(id, type) {
  const handle = await page.evaluateHandle((wanted) => [...document.querySelectorAll('.lil-controller')].find((c) => {
    const folders = [];
    for (let g = c.closest('.lil-gui'); g; g = g.parentElement?.closest('.lil-gui')) folders.unshift(g.querySelector(':scope > .lil-title')?.textContent);
    return `${folders.join(' / ')} / ${c.querySelector('.lil-name')?.textContent}` === wanted;
  }), id);
  const el = handle.asElement();
  if (!el) throw new Error(`control ${id} is gone`);
  if (type === 'lil-option') {
    const select = await el.$('select');
    const next = await select.evaluate((s) => s.options[(s.selectedIndex + 1) % s.options.length].value);
    await select.select(next);
  } else if (type === 'lil-boolean') {
    const input = await el.$('input');
    const was = await input.evaluate((i) => i.checked);
    await input.click();
    // A box that did not turn was missed by the click, which is the test's failure, not the
    // control's: click once more, and say so if it still does not turn. (Once, in a full run on
    // a loaded machine, a pitfall's box left the page unchanged, and nothing told a missed click
    // from a silent control.)
    if (await input.evaluate((i, w) => i.checked === w, was)) await input.click();
    expect(await input.evaluate((i) => i.checked), `${id}: the box did not turn`).toBe(!was);
  } else if (type === 'lil-function') {
    await (await el.$('button')).click();
  } else if (type === 'lil-number') {
    const input = await el.$('input');
    const v = Number(await input.evaluate((i) => i.value));
    const degrees = /deg/.test(id);
    const next = v === 0 ? (degrees ? 40 : 0.3) : Math.abs(v) < 1 ? v * 0.5 + 0.3 : v * 0.7;
    await input.click({ count: 3 });
    await input.type(String(Number(next.toFixed(3))));
    await input.press('Enter');
  } else if (type === 'lil-color') {
    const input = await el.$('input[type=text]');
    const v = await input.evaluate((i) => i.value);
    const next = v.toLowerCase() === 'ff3020' ? '20a0ff' : 'ff3020';
    await input.click({ count: 3 });
    await input.type(next);
    await input.press('Enter');
  } else {
    throw new Error(`no way to exercise ${id} (${type})`);
  }
}

describe('every control in the panel', () => {
  it('changes what the page shows', async () => {
    const all = await listControls();
    // The mesh and scene selectors last: they hide the sphere's controls. Removing lights last: it rebuilds the folders.
    // Shown only for the patch teapot: exercised after choosing it, below.
    const later = all.filter((c) => c.name === 'patch tessellation');
    const last = new Set(['mesh', 'scene', 'remove this light', 'patch tessellation', 'aim at']);
    const order = [
      ...all.filter((c) => !last.has(c.name)),
      // A spot's aim after its axis sliders and colours: aimed, then turned by hand, its cone can
      // leave the sphere, and its Ia and Is would change no pixel.
      ...all.filter((c) => c.name === 'aim at'),
      ...all.filter((c) => c.name === 'remove this light').slice(0, 1),
      ...all.filter((c) => c.name === 'scene'),
      ...all.filter((c) => c.name === 'mesh'),
    ];
    const silent = [];
    const exercised = [];
    for (const c of order) {
      // The pitfalls and the lights' highlights show best in Phong shading (no renormalization
      // is Phong's own): look at them there.
      if (c.id.includes('/ Pitfalls /') || c.id.includes('/ Lights /')) await page.evaluate(() => { window.lab.commit({ scene: { shading: 'phong' } }); window.lab.renderNow(); });
      // A light is aimed and removed last, after the switches and the View folder may have turned
      // it, the markers and the plots off (then nothing shows): it is aimed and removed while it shines.
      if (c.name === 'remove this light' || c.name === 'aim at') await page.evaluate(() => window.lab.commit({ view: { lightsOff: [] } }));
      await settle();
      const before = await view();
      await act(c.id, c.type);
      await settle();
      if (c.name === 'mesh') await page.waitForFunction(() => window.lab.scene.mesh.shape !== 'sphere');
      if (c.name === 'scene') await page.evaluate(() => window.lab.settled());
      const n = changed(before, await view());
      exercised.push(c.id);
      if (n < 20 && !(c.name in NO_VISIBLE_CHANGE)) silent.push(`${c.id} (${c.type}): ${n} pixels changed`);
      // Undo what would hide later controls: closing the help, showing the panel again, leaving
      // split or difference views.
      await page.evaluate(() => window.lab.commit({ view: { help: false, chrome: true, panelOpen: true, difference: 'off', layout: 'single' } }));
      await settle();
    }
    // The patch teapot's tessellation: choose that mesh as a user would, then move the slider.
    const meshSelect = await page.evaluateHandle(() => [...document.querySelectorAll('.lil-controller')].find((c) => c.querySelector('.lil-name')?.textContent === 'mesh').querySelector('select'));
    await meshSelect.asElement().select('teapot (Bézier patches)');
    await page.waitForFunction(() => window.lab.scene.mesh.tessellation > 0);
    await settle();
    for (const c of later) {
      const before = await view();
      await act(c.id, c.type);
      await page.waitForFunction(() => window.lab.scene.mesh.tessellation !== 8);
      await settle();
      const n = changed(before, await view());
      exercised.push(c.id);
      if (n < 20) silent.push(`${c.id} (${c.type}): ${n} pixels changed`);
    }
    expect(silent).toEqual([]);
    // Every control was reached (the remove buttons of the other lights do the same as the first).
    const types = new Set(all.map((c) => c.type));
    expect([...types].sort()).toEqual(['lil-boolean', 'lil-color', 'lil-function', 'lil-number', 'lil-option']);
    expect(exercised.length).toBe(order.length + later.length);
    expect(exercised.length).toBeGreaterThan(60);
  }, 240_000);

  it('logged no console error', () => {
    expect(app.problems).toEqual([]);
  });
});
