// The lab on a projector and in files, at 1280×800: picture only (F) labels each pane with its
// mode in a corner, big enough to read from the back of a hall; a split view's PNG is named for
// its panes; a count in words agrees with its number; the darkness and clipping notices never
// move or shrink the picture. Each test loads the page afresh.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { startApp, openApp } from '../helpers/app-page.js';

let app, page;

beforeAll(async () => {
  app = await startApp({ width: 1280, height: 800 });
  page = app.page;
});

afterAll(async () => {
  await app?.close();
});

const settled = () => page.evaluate(() => window.lab.settled());
// The known page state (app.reset: the viewport startApp was given, storage cleared, the app
// loaded afresh), drawn.
async function fresh() {
  await app.reset();
  await settled();
}
const commit = async (change) => { await page.evaluate((c) => window.lab.commit(c), change); await settled(); };
const rect = (sel) => page.evaluate((s) => { const b = document.querySelector(s).getBoundingClientRect(); return { x: b.left, y: b.top, w: b.width, h: b.height }; }, sel);

describe('on a projector and in files', () => {
  it('picture only labels each pane with its mode, small, in its top left corner, readable from afar', async () => {
    await fresh();
    for (const [layout, names] of [['Gouraud | Phong', ['Gouraud', 'Phong']], ['flat | Gouraud | Phong', ['Flat', 'Gouraud', 'Phong']], ['single', ['Phong']]]) {
      await commit({ view: { layout, chrome: true } });
      await page.keyboard.press('f');
      await settled();
      const c = await rect('#view');
      expect([c.w, c.h], 'the picture fills the window').toEqual([1280, 800]);
      const labels = await page.$$eval('.pane-label', (els) => els.filter((e) => e.getClientRects().length && getComputedStyle(e).visibility !== 'hidden').map((e) => {
        const b = e.getBoundingClientRect(), cs = getComputedStyle(e);
        // On top of the canvases: what a hit test finds there (the label lets the pointer through, so it is made to catch it for this).
        e.style.pointerEvents = 'auto';
        const hit = document.elementFromPoint(b.left + 2, b.top + 2) === e;
        e.style.pointerEvents = '';
        return { text: e.textContent, x: b.left, y: b.top, w: b.width, h: b.height, size: parseFloat(cs.fontSize), hit };
      }));
      console.log(`${layout}, picture only: ${JSON.stringify(labels.map((l) => `${l.text} at (${l.x}, ${l.y}) ${Math.round(l.w)}×${Math.round(l.h)}, ${l.size} px`))}`);
      expect(labels.map((l) => l.text), layout).toEqual(names);
      labels.forEach((l, k) => {
        const x0 = c.x + (k * c.w) / names.length;
        // In the pane's top left corner, inside it, small.
        expect(l.x - x0, `${l.text}: from the pane's left edge`).toBeGreaterThanOrEqual(0);
        expect(l.x - x0).toBeLessThan(24);
        expect(l.y - c.y).toBeGreaterThanOrEqual(0);
        expect(l.y - c.y).toBeLessThan(24);
        expect(l.x + l.w).toBeLessThanOrEqual(x0 + c.w / names.length);
        expect(l.w * l.h, `${l.text}: a small part of its pane`).toBeLessThan(0.02 * (c.w / names.length) * c.h);
        // Readable on a projector: 16 px or more, on top.
        expect(l.size).toBeGreaterThanOrEqual(16);
        expect(l.hit, `${l.text} is on top`).toBe(true);
      });
      await page.keyboard.press('f');
      await settled();
      // With the controls, the captions name the panes: no label over the picture.
      expect(await page.$$eval('.pane-label', (els) => els.filter((e) => e.getClientRects().length).length), `${layout} with the controls`).toBe(0);
    }
  });

  it('a split view\'s PNG is named for its panes', async () => {
    await fresh();
    // What the page downloads, by name, instead of a file.
    await page.evaluate(() => { window.__saved = []; HTMLAnchorElement.prototype.click = function click() { window.__saved.push(this.download); }; });
    const cases = [
      [{ layout: 'single', difference: 'off' }, 'shading-lab-phong.png'],
      [{ layout: 'Gouraud | Phong' }, 'shading-lab-gouraud-phong.png'],
      [{ layout: 'flat | Gouraud | Phong' }, 'shading-lab-flat-gouraud-phong.png'],
      [{ layout: 'flat | Gouraud' }, 'shading-lab-flat-gouraud.png'],
      [{ layout: 'Phong | Blinn-Phong (4α)' }, 'shading-lab-phong-phong-specular-phong-blinn-phong-specular-4a.png'],
      [{ layout: 'correct | with pitfalls', pitfalls: { noMax: true } }, 'shading-lab-phong-correct-phong-with-pitfalls.png'],
      [{ layout: 'single', difference: 'Gouraud vs Phong', pitfalls: { noMax: false } }, 'shading-lab-difference-gouraud-vs-phong.png'],
      [{ difference: 'mode vs exact reference' }, 'shading-lab-difference-phong-vs-exact.png'],
    ];
    for (const [k, [view, name]] of cases.entries()) {
      await commit({ view });
      await page.evaluate(() => window.lab.saveScreenshot());
      await page.waitForFunction((n) => window.__saved.length === n, { timeout: 20000 }, k + 1);
      expect(await page.evaluate(() => window.__saved.at(-1)), JSON.stringify(view)).toBe(name);
    }
  });

  it('a count in words agrees with its number: one light switched off', async () => {
    await fresh();
    expect(await page.evaluate(() => window.lab.scene.lights.length)).toBe(1);
    await commit({ view: { lightsOff: [0] } });
    const text = await page.$eval('#darkness', (el) => el.textContent);
    const said = await page.$eval('#status', (el) => el.textContent);
    console.log(`one light off: "${text}"; the status: "${said}"`);
    expect(text).toMatch(/^The only light is switched off: only the background is drawn/);
    expect(said).toMatch(/0 of 1 light on/);
  });

  it('the darkness and clipping notices never move or shrink the picture, and show over it', async () => {
    await fresh();
    const boxes = () => page.evaluate(() => Object.fromEntries(['view', 'captions', 'infobar'].map((id) => { const b = document.getElementById(id).getBoundingClientRect(); return [id, [b.left, b.top, b.width, b.height]]; })));
    for (const [w, h] of [[1280, 800], [800, 600], [390, 844]]) {
      await page.setViewport({ width: w, height: h });
      await commit({ view: { lightsOff: [], panelOpen: w > 720 } });
      expect(await page.$eval('#darkness', (el) => el.hidden)).toBe(true);
      const before = await boxes();
      for (const [what, change] of [['all lights off', { view: { lightsOff: [0] } }], ['a light on the surface', { view: { lightsOff: [] }, scene: { lights: [{ type: 'point', position: [0, 0.45, 0.1], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [0, 0, 1] }] } }]]) {
        await commit(change);
        const notice = await page.evaluate(() => { const e = document.getElementById('darkness'), b = e.getBoundingClientRect(); return { hidden: e.hidden, text: e.textContent, x: b.left, y: b.top, w: b.width, h: b.height }; });
        expect(notice.hidden, `${w}×${h}, ${what}: the notice shows`).toBe(false);
        expect(await boxes(), `${w}×${h}, ${what}: "${notice.text.slice(0, 40)}…"`).toEqual(before);
        // Whole, on the picture.
        const v = before.view;
        expect(notice.y).toBeGreaterThanOrEqual(v[1]);
        expect(notice.y + notice.h).toBeLessThanOrEqual(v[1] + v[3] + 0.5);
        expect(notice.x + notice.w).toBeLessThanOrEqual(v[0] + v[2] + 0.5);
      }
      await page.screenshot({ path: `${process.env.SCREENSHOT_DIR ?? '/tmp'}/notice-${w}x${h}.png` });
      await openApp(page, app.url); // the lights as they were
      await settled();
    }
  });

  it('logged no console error', () => {
    expect(app.problems).toEqual([]);
  });
});
