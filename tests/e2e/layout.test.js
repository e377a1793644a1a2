// The page's layout as a student sees it, at three desktop sizes and on a phone: the picture is
// never covered (the panel is a sidebar, or a sheet below the picture), every pane and its
// caption can be reached, the caption and the stats always show, one key leaves the picture
// alone for a projector, and an accessibility scan (axe-core) finds nothing serious. The
// screenshots land in $SCREENSHOT_DIR (default: a temporary folder, printed); with
// UPDATE_DOCS_IMAGES=1 the README's picture of the layout (docs/images/app-layout.png) is
// rewritten from this run.
import { describe, it, expect, beforeAll, afterAll, beforeEach } from 'vitest';
import { readFileSync, mkdirSync, mkdtempSync, copyFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { startApp, openApp, ROOT } from '../helpers/app-page.js';

const SHOTS = process.env.SCREENSHOT_DIR ?? mkdtempSync(path.join(tmpdir(), 'shading-lab-shots-'));
mkdirSync(SHOTS, { recursive: true });
let app, page;

beforeAll(async () => {
  app = await startApp({ width: 1280, height: 800 });
  page = app.page;
  await page.setBypassCSP(true); // axe-core's source is injected as an inline script
  console.log(`screenshots: ${SHOTS}`);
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

// The element at a point, named: 'canvas', 'caption k', or what it is (the failure says).
const hitAt = (x, y) => page.evaluate((px, py) => {
  const el = document.elementFromPoint(px, py);
  if (!el) return 'nothing';
  if (el.id === 'view') return 'canvas';
  const cap = el.closest('.pane-caption');
  if (cap) return `caption ${[...cap.parentElement.children].indexOf(cap)}`;
  return `${el.tagName.toLowerCase()}#${el.id}.${el.className}`;
}, x, y);

async function checkPanes(n) {
  const rects = await page.evaluate(() => {
    const r = (el) => { const b = el.getBoundingClientRect(); return { x: b.left, y: b.top, w: b.width, h: b.height }; };
    return { canvas: r(document.getElementById('view')), captions: [...document.querySelectorAll('#captions .pane-caption')].map(r), stats: r(document.getElementById('stats')), vw: innerWidth, vh: innerHeight };
  });
  expect(rects.captions).toHaveLength(n);
  for (let k = 0; k < n; k++) {
    const c = rects.canvas;
    expect(await hitAt(c.x + ((k + 0.5) * c.w) / n, c.y + c.h / 2), `pane ${k}`).toBe('canvas');
    const cap = rects.captions[k];
    expect(await hitAt(cap.x + cap.w / 2, cap.y + cap.h / 2), `caption ${k}`).toBe(`caption ${k}`);
    // Each caption lies under its own pane.
    expect(Math.abs(cap.x + cap.w / 2 - (c.x + ((k + 0.5) * c.w) / n))).toBeLessThan(c.w / n / 4);
  }
  // The stats line is on screen and not under anything.
  const s = rects.stats;
  expect(s.y + s.h).toBeLessThanOrEqual(rects.vh);
  expect(await hitAt(s.x + 5, s.y + s.h / 2)).toMatch(/^span#stats/);
  return rects;
}

describe('the layout', () => {
  it('at 1280×800, 1024×768 and 800×600 the three-way split and its captions are never under the panel', async () => {
    await page.evaluate(() => window.lab.loadPreset('lost-highlight'));
    await page.evaluate(() => window.lab.commit({ view: { layout: 'flat | Gouraud | Phong' } }));
    for (const [w, h] of [[1280, 800], [1024, 768], [800, 600]]) {
      await page.setViewport({ width: w, height: h });
      await settled();
      const r = await checkPanes(3);
      // The sidebar is beside the picture, not over it.
      const side = await page.evaluate(() => { const b = document.getElementById('sidebar').getBoundingClientRect(); return { x: b.left, w: b.width }; });
      expect(side.x).toBeGreaterThanOrEqual(r.canvas.x + r.canvas.w - 1);
      console.log(`${w}×${h}: picture ${Math.round(r.canvas.w)}×${Math.round(r.canvas.h)} (${((100 * r.canvas.w * r.canvas.h) / (w * h)).toFixed(0)}% of the window), panel ${Math.round(side.w)} px wide, captions ${Math.round(Math.max(...r.captions.map((c) => c.h)))} px tall`);
      await page.screenshot({ path: path.join(SHOTS, `split-${w}x${h}.png`) });
    }
  });

  it('does not move the picture when a pitfall adds to the captions; each caption\'s line names its pitfalls and ends in … where it is cut, the whole formula a click away beside the picture', async () => {
    const box = () => page.evaluate(() => {
      const r = (el) => { const b = el.getBoundingClientRect(); return [b.left, b.top, b.width, b.height].map((x) => Math.round(x * 10) / 10); };
      return { canvas: r(document.getElementById('view')), captions: [...document.querySelectorAll('#captions .pane-caption')].map(r) };
    });
    for (const [w, h, touch] of [[1280, 800], [800, 600], [390, 844, true]]) {
      await page.setViewport({ width: w, height: h, deviceScaleFactor: touch ? 2 : 1, isMobile: !!touch, hasTouch: !!touch });
      if (touch) await openApp(page, app.url); // a touch screen is a new page
      await page.evaluate(() => window.lab.loadPreset('lost-highlight'));
      await page.evaluate(() => window.lab.commit({ view: { layout: 'flat | Gouraud | Phong', formulas: false, panelOpen: innerWidth > 720 } }));
      await settled();
      const before = await box();
      for (const pitfalls of [{ noMax: true }, { noMax: true, noSpecularGuard: true, modelMatrixNormals: true, noRenormalize: true }]) {
        await page.evaluate((p) => window.lab.commit({ view: { pitfalls: p } }), pitfalls);
        await settled();
        expect(await box(), `${w}×${h} with ${Object.keys(pitfalls)}`).toEqual(before);
        const lines = await page.$$eval('#captions .pane-caption', (els) => els.map((e) => ({
          text: e.textContent,
          // Cut: its text is taller than its box; then the browser draws the … of line-clamp.
          cut: e.scrollHeight > e.clientHeight + 1, clamp: getComputedStyle(e).webkitLineClamp,
        })));
        for (const [k, l] of lines.entries()) {
          // The pitfalls come right after where the pane is lit, so even a cut line shows them.
          expect(l.text, `${w}×${h} pane ${k}`).toMatch(/^\w+: [^·]+ · pitfalls?: /);
          if (l.cut) expect(Number(l.clamp), `${w}×${h} pane ${k} is cut with an ellipsis`).toBeGreaterThan(0);
        }
        console.log(`${w}×${h}, pitfalls ${Object.keys(pitfalls).join(', ')}: captions ${lines.map((l) => (l.cut ? 'cut …' : 'whole')).join(', ')}`);
      }
      // A click (a tap) on a caption: its whole formula, in the panel, not over the picture.
      if (touch) await page.tap('#captions .pane-caption'); else await page.click('#captions .pane-caption');
      await settled();
      const shown = await page.evaluate(() => {
        const f = document.getElementById('formulas'), b = f.getBoundingClientRect(), c = document.getElementById('view').getBoundingClientRect();
        const overlaps = b.left < c.right && b.right > c.left && b.top < c.bottom && b.bottom > c.top;
        return { hidden: f.hidden, overlaps, top: b.top, vh: innerHeight, text: [...f.querySelectorAll('.formula-entry')].map((e) => e.textContent), hit: document.elementFromPoint(b.left + 30, b.top + 10)?.closest('#formulas') !== null };
      });
      expect(shown.hidden).toBe(false);
      expect(shown.overlaps).toBe(false);
      expect(shown.hit).toBe(true);
      expect(shown.top).toBeLessThan(shown.vh - 60);
      expect(shown.text[0]).toMatch(/^Flat: one colour per face, lit at its centroid.*pitfall: no max\(…, 0\) on the diffuse term/);
      await page.screenshot({ path: path.join(SHOTS, `formulas-${w}x${h}.png`) });
      await page.evaluate(() => window.lab.commit({ view: { pitfalls: { noMax: false, noSpecularGuard: false, modelMatrixNormals: false, noRenormalize: false }, formulas: false, layout: 'single' } }));
    }
    await page.setViewport({ width: 1280, height: 800 });
    await openApp(page, app.url);
  });

  it('shows the whole falloff plot, its title clear of the curve, and keeps the info bar on one line', async () => {
    await page.setViewport({ width: 1280, height: 800 });
    await page.evaluate(() => window.lab.loadPreset('teapot'));
    await settled();
    const plot = await page.evaluate(() => {
      const c = document.getElementById('plot-attenuation'), b = c.getBoundingClientRect();
      const hit = (x, y) => document.elementFromPoint(x, y) === c;
      // The curve's colour (#ffd060) in the title's band, the top 18 rows.
      const d = c.getContext('2d').getImageData(0, 0, c.width, 18).data;
      let curveInTitle = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] > 200 && Math.abs(d[i + 1] - 208) < 40 && d[i + 2] < 150) curveInTitle++;
      return { h: b.height, w: b.width, whole: hit(b.left + 5, b.top + 5) && hit(b.right - 5, b.bottom - 5), curveInTitle };
    });
    expect(plot.whole, 'the plot is all in view, not under or cut by anything').toBe(true);
    expect(plot.h).toBeGreaterThanOrEqual(110); // its whole 140 × 110 canvas
    expect(plot.curveInTitle).toBe(0);
    const bar = await page.evaluate(() => ['infobar', 'panel-toggle', 'formulas-toggle'].map((id) => document.getElementById(id).getBoundingClientRect().height));
    console.log(`info bar ${bar[0]} px tall, its buttons ${bar[1]} and ${bar[2]} px`);
    expect(bar[1]).toBeLessThan(28); // one line of 12 px text and its padding
    expect(bar[2]).toBe(bar[1]);
    await page.screenshot({ path: path.join(SHOTS, 'plot-1280x800.png') });
    // The plots keep their size whichever light is selected (a click on a light's control
    // selects it: the panel must not move under the pointer).
    await page.evaluate(() => window.lab.loadPreset('several-lights'));
    await settled();
    const heights = [];
    for (let k = 0; k < 4; k++) {
      await page.evaluate((j) => window.lab.commit({ view: { selectedLight: j } }), k);
      heights.push(await page.evaluate(() => [document.getElementById('plots').getBoundingClientRect().height, document.getElementById('gui-host').getBoundingClientRect().height]));
    }
    console.log(`plots and panel heights with the ambient, point, directional and spot light selected: ${JSON.stringify(heights)}`);
    for (const h of heights) expect(h).toEqual(heights[0]);
  });

  it('keeps the difference map and its legend (a colour bar with numbers) off the captions', async () => {
    await page.setViewport({ width: 1024, height: 768 });
    await page.evaluate(() => window.lab.commit({ view: { difference: 'mode vs exact reference' } }));
    await settled();
    const r = await checkPanes(1);
    const legend = await page.evaluate(() => { const b = document.getElementById('heat-legend').getBoundingClientRect(); return { y: b.top, h: b.height }; });
    expect(legend.y).toBeGreaterThanOrEqual(r.canvas.y + r.canvas.h - 1); // under the picture
    expect(legend.y).toBeGreaterThanOrEqual(r.captions[0].y + r.captions[0].h - 1); // and under the caption
    expect(await page.$$eval('#heat-ticks span', (els) => els.map((e) => e.textContent))).toHaveLength(4);
    await page.screenshot({ path: path.join(SHOTS, 'difference-1024x768.png') });
    await page.evaluate(() => window.lab.commit({ view: { difference: 'off' } }));
  });

  it('hides every panel and caption with one key, for projecting, and shows them again', async () => {
    await page.setViewport({ width: 1280, height: 800 });
    await settled();
    await page.keyboard.press('f');
    await settled();
    const c = await page.evaluate(() => { const b = document.getElementById('view').getBoundingClientRect(); return [b.width, b.height]; });
    expect(c).toEqual([1280, 800]);
    for (const id of ['sidebar', 'captions', 'infobar']) expect(await page.$eval(`#${id}`, (el) => getComputedStyle(el).display), id).toBe('none');
    await page.screenshot({ path: path.join(SHOTS, 'picture-only-1280x800.png') });
    await page.keyboard.press('Escape');
    await settled();
    expect(await page.$eval('#sidebar', (el) => getComputedStyle(el).display)).toBe('flex');
  });

  it('makes the README picture of the layout (with UPDATE_DOCS_IMAGES=1)', async () => {
    await page.setViewport({ width: 1280, height: 800 });
    await page.evaluate(() => window.lab.loadPreset('lost-highlight'));
    await page.evaluate(() => window.lab.commit({ view: { layout: 'flat | Gouraud | Phong' } }));
    await settled();
    const box = await page.evaluate(() => { const b = document.getElementById('view').getBoundingClientRect(); return { x: b.left + (5 * b.width) / 6, y: b.top + b.height * 0.42 }; });
    await page.mouse.click(box.x, box.y); // probe the Phong third
    await settled();
    expect(await page.$eval('#probe', (el) => el.hidden)).toBe(false);
    const file = path.join(SHOTS, 'app-layout.png');
    await page.screenshot({ path: file });
    if (process.env.UPDATE_DOCS_IMAGES) copyFileSync(file, path.join(ROOT, 'docs', 'images', 'app-layout.png'));
  });

  it('passes an axe-core scan with no serious or critical violation (panel, probe, help, legend open)', async () => {
    await page.addScriptTag({ content: readFileSync(path.join(ROOT, 'node_modules', 'axe-core', 'axe.min.js'), 'utf8') });
    const scan = () => page.evaluate(async () => {
      const r = await window.axe.run(document, { resultTypes: ['violations'] });
      return r.violations.map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.length, help: v.help, target: v.nodes[0]?.target?.join(' ') }));
    });
    const results = [];
    results.push(...(await scan()));
    await page.evaluate(() => window.lab.commit({ view: { help: true, difference: 'Gouraud vs Phong' } }));
    await settled();
    results.push(...(await scan()));
    await page.evaluate(() => window.lab.commit({ view: { help: false, difference: 'off' } }));
    console.log(`axe violations (any impact): ${JSON.stringify(results)}`);
    expect(results.filter((v) => v.impact === 'serious' || v.impact === 'critical')).toEqual([]);
  });

  it('on a 390×844 touch phone: the picture takes most of the screen, the controls open below it and close', async () => {
    await page.setViewport({ width: 390, height: 844, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
    await page.goto(app.url, { waitUntil: 'load' });
    await page.waitForFunction(() => Boolean(window.lab && window.lab.ready));
    await page.evaluate(() => window.lab.ready);
    await settled();
    const area = () => page.evaluate(() => { const b = document.getElementById('view').getBoundingClientRect(); return (b.width * b.height) / (innerWidth * innerHeight); });
    expect(await page.$eval('#sidebar', (el) => getComputedStyle(el).display)).toBe('none');
    const closed = await area();
    console.log(`phone: the picture covers ${(100 * closed).toFixed(0)}% of the screen with the controls closed`);
    expect(closed).toBeGreaterThanOrEqual(0.6);
    await page.screenshot({ path: path.join(SHOTS, 'phone-390x844-closed.png') });
    await page.tap('#panel-toggle');
    await settled();
    expect(await page.$eval('#sidebar', (el) => getComputedStyle(el).display)).toBe('flex');
    const open = await area();
    expect(open).toBeGreaterThan(0.25); // still there, above the sheet
    const c = await page.evaluate(() => { const b = document.getElementById('view').getBoundingClientRect(); return { x: b.left + b.width / 2, y: b.top + b.height / 2 }; });
    expect(await hitAt(c.x, c.y)).toBe('canvas');
    await page.screenshot({ path: path.join(SHOTS, 'phone-390x844-open.png') });
    await page.tap('#panel-toggle');
    await settled();
    expect(await page.$eval('#sidebar', (el) => getComputedStyle(el).display)).toBe('none');
    expect(await area()).toBeCloseTo(closed, 5);
    await page.evaluate(() => window.lab.commit({ view: { layout: 'flat | Gouraud | Phong' } }));
    await settled();
    await checkPanes(3);
    await page.screenshot({ path: path.join(SHOTS, 'phone-390x844-split.png') });
    // The help: nearly the phone's width, its Close button in view.
    await page.evaluate(() => window.lab.commit({ view: { help: true } }));
    await settled();
    const help = await page.evaluate(() => {
      const b = document.getElementById('help').getBoundingClientRect(), c = document.getElementById('help-close').getBoundingClientRect();
      return { w: b.width, left: b.left, right: b.right, close: { top: c.top, bottom: c.bottom, hit: document.elementFromPoint(c.left + c.width / 2, c.top + c.height / 2)?.id }, vw: innerWidth, vh: innerHeight };
    });
    console.log(`phone help: ${help.w} px wide of ${help.vw}`);
    expect(help.w).toBeGreaterThanOrEqual(0.85 * help.vw);
    expect(help.left).toBeGreaterThanOrEqual(0);
    expect(help.right).toBeLessThanOrEqual(help.vw);
    expect(help.close.bottom).toBeLessThanOrEqual(help.vh);
    expect(help.close.hit).toBe('help-close');
    await page.screenshot({ path: path.join(SHOTS, 'phone-390x844-help.png') });
    await page.tap('#help-close');
    await settled();
    expect(await page.$eval('#help', (el) => el.hidden)).toBe(true);
  });

  it('logged no console error', () => {
    expect(app.problems).toEqual([]);
  });
});
