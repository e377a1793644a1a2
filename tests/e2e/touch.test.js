// The lab on a 390×844 touch phone, as a student uses it: one tap is one action (the tap that
// probes opens the sheet, and the click the browser sends after it never lands on what the
// sheet moved under the finger), the probe's mark and its numbers describe the same pixel
// before and after the sheet opens, every control is a target of at least 24×24 px (WCAG 2.2,
// 2.5.8), the captions are at least 12 px and the stats line is whole. Each test loads the page
// afresh.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { startApp, openApp } from '../helpers/app-page.js';

let app, page;

beforeAll(async () => {
  app = await startApp({ width: 390, height: 844 });
  page = app.page;
});

afterAll(async () => {
  await app?.close();
});

const PHONE = { width: 390, height: 844, deviceScaleFactor: 2, isMobile: true, hasTouch: true };
const settled = () => page.evaluate(() => window.lab.settled());
async function freshPhone() {
  await page.setViewport(PHONE);
  await openApp(page, app.url);
  await page.evaluate(() => window.lab.commit({ view: { markers: false } }));
  await settled();
  expect(await page.evaluate(() => window.lab.view.panelOpen), 'the sheet starts closed on a phone').toBe(false);
}
const rectOf = (id) => page.evaluate((i) => { const b = document.getElementById(i).getBoundingClientRect(); return { x: b.left, y: b.top, w: b.width, h: b.height }; }, id);
const snapshot = () => page.evaluate(() => { const s = window.lab.snapshot(); return { width: s.width, height: s.height, data: Array.from(s.data) }; });
// Is the pixel at (px, py) of a snapshot the background (the default scene's is black)?
const isBackground = (img, px, py) => { const o = (py * img.width + px) * 4; return img.data[o] + img.data[o + 1] + img.data[o + 2] === 0; };
// Every click from now on, by the id (or tag) of what it landed on.
const recordClicks = () => page.evaluate(() => { window.__clicks = []; document.addEventListener('click', (e) => window.__clicks.push(e.target.id || e.target.tagName.toLowerCase()), true); });
const clicks = () => page.evaluate(() => window.__clicks);

describe('on a 390×844 touch phone', () => {
  it('a tap on the picture probes and opens the sheet, and nothing else: the button the sheet moves under the finger is not clicked', async () => {
    await freshPhone();
    // Where the info bar's buttons are once the sheet is open; with the sheet closed that is picture.
    await page.evaluate(() => window.lab.commit({ view: { panelOpen: true } }));
    await settled();
    const targets = { 'panel-toggle': await rectOf('panel-toggle'), 'formulas-toggle': await rectOf('formulas-toggle') };
    await page.evaluate(() => window.lab.commit({ view: { panelOpen: false } }));
    await settled();
    const canvas = await rectOf('view');
    for (const [id, b] of Object.entries(targets)) {
      const x = b.x + b.w / 2, y = b.y + b.h / 2;
      expect(y, `${id} lies over the closed sheet's picture`).toBeLessThan(canvas.y + canvas.h);
      await recordClicks();
      await page.touchscreen.tap(x, y);
      await settled();
      const v = await page.evaluate(() => window.lab.view);
      console.log(`tap at (${x}, ${y}), where ${id} appears: clicks on ${JSON.stringify(await clicks())}, sheet ${v.panelOpen ? 'open' : 'closed'}, formulas ${v.formulas ? 'open' : 'closed'}`);
      expect(await clicks(), `the tap's follow-up click (${id} is under the finger now)`).not.toContain(id);
      expect(v.probe, 'the tap probed').not.toBe(null);
      expect(v.panelOpen, 'the sheet stays open').toBe(true);
      expect(v.formulas, 'the formulas stay closed').toBe(false);
      await page.evaluate(() => window.lab.commit({ view: { panelOpen: false, probe: null } }));
      await settled();
    }
  });

  it('a tap beside the surface: the mark stays on the tapped background when the sheet opens, and the numbers name the pixel under the mark', async () => {
    await freshPhone();
    // A row of the picture's middle column that is background with the sheet closed and
    // surface (the lid) with the sheet open: where the tester's mark moved onto the knob.
    const closed = await snapshot();
    await page.evaluate(() => window.lab.commit({ view: { panelOpen: true } }));
    await settled();
    const open = await snapshot();
    await page.evaluate(() => window.lab.commit({ view: { panelOpen: false } }));
    await settled();
    const cx = (img) => Math.floor(img.width / 2);
    const all = (img, py, bg) => [-4, 0, 4].every((d) => [-4, 0, 4].every((e) => isBackground(img, cx(img) + e, py + d) === bg));
    let v = null;
    for (let py = 8; py < open.height - 8 && v === null; py++) {
      const u = py / open.height;
      if (all(open, py, false) && all(closed, Math.floor(u * closed.height), true)) v = u;
    }
    expect(v, 'a row that is lid with the sheet open and background with it closed').not.toBe(null);
    const r = await rectOf('view');
    await page.touchscreen.tap(r.x + r.w / 2, r.y + v * r.h);
    await settled();
    const state = await page.evaluate(() => ({ probe: window.lab.view.probe, panelOpen: window.lab.view.panelOpen, text: document.getElementById('probe-text').textContent }));
    expect(state.panelOpen).toBe(true);
    const after = await snapshot();
    const mark = [Math.floor(state.probe.u * after.width), Math.floor(state.probe.v * after.height)];
    console.log(`tapped background at v = ${v.toFixed(3)}: the mark at ${mark} of ${after.width}×${after.height}, ${isBackground(after, ...mark) ? 'background' : 'surface'} there; the text: ${state.text.split('\n')[0]}`);
    expect(isBackground(after, ...mark), 'under the mark, as under the finger: background').toBe(true);
    expect(state.text).toBe(`No surface under this pixel (${mark[0]}, ${mark[1]}). Click or tap the surface.`);
  });

  it('every control of the sheet, the info bar, the probe and the help is at least 24×24 px', async () => {
    await freshPhone();
    const r = await rectOf('view');
    await page.touchscreen.tap(r.x + r.w * 0.5, r.y + r.h * 0.56); // the probe, with its Close button
    await settled();
    await page.evaluate(() => window.lab.commit({ view: { panelOpen: true, glsl: true, pitfalls: { noRenormalize: true } } }));
    await settled();
    // Every folder open, so every control is laid out.
    await page.evaluate(() => { for (const t of document.querySelectorAll('.lil-gui.lil-closed > .lil-title')) t.click(); });
    await settled();
    const small = () => page.evaluate(() => {
      const out = [];
      for (const el of document.querySelectorAll('a[href], button, input:not([type=hidden]), select, summary, textarea, [tabindex], [role=button]')) {
        if (el.closest('[hidden]')) continue;
        const cs = getComputedStyle(el);
        if (cs.display === 'none' || cs.visibility === 'hidden') continue;
        const b = el.getBoundingClientRect();
        if (b.width === 0 && b.height === 0) continue; // not laid out (a closed folder's)
        const name = (el.closest('.lil-controller')?.querySelector('.lil-name')?.textContent ?? el.id) || el.textContent.slice(0, 30);
        if (b.width < 24 || b.height < 24) out.push(`${el.tagName.toLowerCase()} "${name}" ${b.width.toFixed(0)}×${b.height.toFixed(0)}`);
      }
      return out;
    });
    const sheet = await small();
    await page.evaluate(() => window.lab.commit({ view: { help: true } }));
    await settled();
    const help = await small();
    console.log(`targets under 24×24 px: ${JSON.stringify([...sheet, ...help])}`);
    expect(sheet).toEqual([]);
    expect(help).toEqual([]);
  });

  it('the captions are at least 12 px, in one pane and in three, and the stats line is whole', async () => {
    await freshPhone();
    for (const layout of ['single', 'flat | Gouraud | Phong']) {
      await page.evaluate((l) => window.lab.commit({ view: { layout: l } }), layout);
      await settled();
      const sizes = await page.$$eval('#captions .pane-caption, #captions .pane-name, #captions .pane-formula', (els) => els.map((e) => parseFloat(getComputedStyle(e).fontSize)));
      expect(Math.min(...sizes), `${layout}: caption font sizes ${sizes}`).toBeGreaterThanOrEqual(12);
    }
    for (const panelOpen of [false, true]) {
      await page.evaluate((o) => window.lab.commit({ view: { panelOpen: o } }), panelOpen);
      await settled();
      const stats = await page.evaluate(() => {
        const s = document.getElementById('stats'), b = s.getBoundingClientRect();
        return { text: s.textContent, scrollW: s.scrollWidth, clientW: s.clientWidth, scrollH: s.scrollHeight, clientH: s.clientHeight, right: b.right, bottom: b.bottom, vw: innerWidth, vh: innerHeight };
      });
      console.log(`stats with the sheet ${panelOpen ? 'open' : 'closed'}: "${stats.text}" in ${stats.clientW}×${stats.clientH} (its text ${stats.scrollW}×${stats.scrollH})`);
      expect(stats.text).toMatch(/^992 triangles, 529 vertices\b.* · frame \d+\.\d ms$/);
      expect(stats.scrollW, 'no line of the stats is cut').toBeLessThanOrEqual(stats.clientW);
      expect(stats.scrollH).toBeLessThanOrEqual(stats.clientH);
      expect(stats.right).toBeLessThanOrEqual(stats.vw);
      expect(stats.bottom).toBeLessThanOrEqual(stats.vh);
    }
  });

  it('logged no console error', () => {
    expect(app.problems).toEqual([]);
  });
});
