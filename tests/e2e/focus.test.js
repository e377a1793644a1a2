// The lab with the keyboard alone, at 1280×800: every control that Tab reaches shows a focus
// ring, at least 2 px wide and 3:1 against what is there without focus (WCAG 2.2 2.4.13's
// measure: the pixels that change between the focused and the unfocused control); the ? list
// takes the focus and Escape gives it back where it was. Each test loads the page afresh.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { PNG } from 'pngjs';
import { startApp } from '../helpers/app-page.js';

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

// WCAG relative luminance and contrast ratio of two sRGB pixels.
const lum = ([r, g, b]) => {
  const c = (x) => { const s = x / 255; return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4; };
  return 0.2126 * c(r) + 0.7152 * c(g) + 0.0722 * c(b);
};
const contrast = (a, b) => { const [x, y] = [lum(a), lum(b)].sort((p, q) => q - p); return (x + 0.05) / (y + 0.05); };

const focusedBox = () => page.evaluate(() => {
  const el = document.activeElement;
  if (!el || el === document.body) return null;
  // A transparent control (lil-gui's menus and colour wells) is seen as what it shows.
  const shown = getComputedStyle(el).opacity === '0' ? el.parentElement.querySelector('.lil-display') ?? el : el;
  const b = shown.getBoundingClientRect();
  const name = (el.closest('.lil-controller')?.querySelector('.lil-name')?.textContent ?? el.id) || el.textContent.trim().slice(0, 30) || el.tagName;
  return { name: `${el.tagName.toLowerCase()} "${name}"`, x: b.left, y: b.top, w: b.width, h: b.height };
});
async function shot(clip) {
  return PNG.sync.read(Buffer.from(await page.screenshot({ clip, encoding: 'binary' })));
}

describe('with the keyboard alone', () => {
  it('every control Tab reaches shows a ring: at least 2 px around it, 3:1 against its unfocused look', async () => {
    await fresh();
    // Every folder open, the program and the probe shown: every control is a Tab stop.
    await page.evaluate(() => { for (const t of document.querySelectorAll('.lil-gui.lil-closed > .lil-title')) t.click(); });
    await page.evaluate(() => window.lab.commit({ view: { glsl: true, probe: { pane: 0, u: 0.5, v: 0.55 } } }));
    await settled();
    await page.evaluate(() => document.activeElement?.blur());
    const faint = [], seen = new Set();
    for (let k = 0; k < 200; k++) {
      await page.keyboard.press('Tab');
      const box = await focusedBox();
      if (!box) continue;
      const key = `${box.name}@${Math.round(box.x)},${Math.round(box.y)}`;
      if (seen.has(key)) break; // round the page once
      seen.add(key);
      if (box.w < 1 || box.h < 1) { faint.push(`${box.name}: no box`); continue; }
      // The box and 4 px around it, focused and not (then focused again, where Tab goes on from).
      const clip = { x: Math.max(0, Math.floor(box.x) - 4), y: Math.max(0, Math.floor(box.y) - 4), width: Math.min(Math.ceil(box.w) + 8, 1280), height: Math.min(Math.ceil(box.h) + 8, 800) };
      clip.width = Math.min(clip.width, 1280 - clip.x); clip.height = Math.min(clip.height, 800 - clip.y);
      const on = await shot(clip);
      await page.evaluate(() => { window.__f = document.activeElement; window.__f.blur(); });
      const off = await shot(clip);
      await page.evaluate(() => window.__f.focus());
      let changed = 0;
      for (let i = 0; i < on.data.length; i += 4) {
        if (contrast([on.data[i], on.data[i + 1], on.data[i + 2]], [off.data[i], off.data[i + 1], off.data[i + 2]]) >= 3) changed++;
      }
      // A 2 px ring along the box's whole perimeter (inside or outside it), less its corners;
      // three quarters of it at 3:1, as a box at a fractional position antialiases its edges.
      const ring = 2 * (2 * Math.min(box.w, clip.width) + 2 * Math.min(box.h, clip.height)) - 16;
      if (changed < 0.75 * ring) faint.push(`${box.name}: ${changed} px changed at 3:1 of a ${ring} px ring`);
    }
    console.log(`${seen.size} Tab stops; without a visible ring: ${JSON.stringify(faint)}`);
    expect(seen.size).toBeGreaterThan(40);
    expect(faint).toEqual([]);
  }, 300_000); // two screenshots per Tab stop, ~80 stops, on a loaded machine

  it('? opens the list with the focus in it, and Escape brings the focus back where it was', async () => {
    await fresh();
    // The focus on a panel control, as a keyboard user leaves it.
    const checkbox = await page.$('#gui-host input[type=checkbox]');
    await checkbox.focus();
    const before = await page.evaluate(() => document.activeElement.getAttribute('aria-labelledby'));
    expect(before).toBeTruthy();
    await page.keyboard.press('?');
    await settled();
    const inHelp = await page.evaluate(() => ({ open: !document.getElementById('help').hidden, focus: document.activeElement.closest('#help') !== null, id: document.activeElement.id }));
    console.log(`after ?: help ${inHelp.open ? 'open' : 'closed'}, focus on #${inHelp.id}`);
    expect(inHelp.open).toBe(true);
    expect(inHelp.focus, 'the focus is in the list').toBe(true);
    await page.keyboard.press('Escape');
    await settled();
    const after = await page.evaluate(() => ({ open: !document.getElementById('help').hidden, labelled: document.activeElement.getAttribute('aria-labelledby') }));
    expect(after.open).toBe(false);
    expect(after.labelled, 'the focus is back on the checkbox').toBe(before);
    // The same from the picture, closed by the list's own Close button.
    await page.focus('#view');
    await page.keyboard.press('?');
    await settled();
    expect(await page.evaluate(() => document.activeElement.closest('#help') !== null)).toBe(true);
    await page.click('#help-close');
    await settled();
    expect(await page.evaluate(() => document.activeElement.id)).toBe('view');
  });

  it('logged no console error', () => {
    expect(app.problems).toEqual([]);
  });
});
