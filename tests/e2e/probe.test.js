// The probe as a student uses it: a tap or a click reads the surface point under the finger,
// also when the tap opens the controls and the picture changes size (the probe stays on the
// point, and the mark moves with it); on a phone its numbers are on screen and do not cover the
// picture.
import { describe, it, expect, beforeAll, afterAll, beforeEach } from 'vitest';
import { startApp, openApp } from '../helpers/app-page.js';

let app, page;

beforeAll(async () => {
  app = await startApp({ width: 1280, height: 800 });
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
const snapshot = () => page.evaluate(() => { const s = window.lab.snapshot(); return { width: s.width, height: s.height, data: Array.from(s.data) }; });
const canvasRect = () => page.evaluate(() => { const b = document.getElementById('view').getBoundingClientRect(); return { x: b.left, y: b.top, w: b.width, h: b.height }; });
const rgb = (img, px, py) => { const o = (py * img.width + px) * 4; return [img.data[o], img.data[o + 1], img.data[o + 2]]; };
const near = (a, b, tol) => a.every((x, k) => Math.abs(x - b[k]) <= tol);

/**
 * Tap (or click) at (x, y) CSS px on the picture, and check that the probe read the pixel that was
 * under the finger before the tap: its colour is that pixel's, and after the layout settles the
 * mark lies on a pixel of that colour (the same surface point, where it is now).
 */
async function probeAt(x, y, { touch }) {
  const before = await snapshot();
  const r0 = await canvasRect();
  const dpr = before.width / r0.w;
  const under = rgb(before, Math.floor((x - r0.x) * dpr), Math.floor((y - r0.y) * dpr));
  // The tap lands on a lit part of the surface.
  expect(Math.max(...under)).toBeGreaterThan(40);
  // The surface point under it, read with the layout as it is (the probe set in the state, nothing opened).
  const point = await page.evaluate(({ u, v }) => { window.lab.commit({ view: { probe: { pane: 0, u, v } } }); window.lab.renderNow(); const p = window.lab.probe?.point; window.lab.commit({ view: { probe: null } }); return p && [...p]; }, { u: (x - r0.x) / r0.w, v: (y - r0.y) / r0.h });
  expect(point).not.toBe(null);
  if (touch) await page.touchscreen.tap(x, y); else await page.mouse.click(x, y);
  await settled();
  const probe = await page.evaluate(() => window.lab.probe);
  expect(probe, 'a surface under the tap').not.toBe(null);
  const color = probe.color.map((c) => Math.round(Math.min(1, Math.max(0, c)) * 255));
  const after = await snapshot();
  const v = await page.evaluate(() => window.lab.view.probe);
  const mark = [Math.floor(v.u * after.width), Math.floor(v.v * after.height)];
  const r1 = await canvasRect();
  const moved = Math.hypot(...probe.point.map((c, k) => c - point[k]));
  return { under, color, markColor: rgb(after, ...mark), moved, r0, r1 };
}

describe('the probe reads the point that was tapped', () => {
  it('with the controls closed on a desktop: the click opens them and the probe stays on the clicked point', async () => {
    await page.evaluate(() => window.lab.commit({ view: { markers: false } }));
    await page.keyboard.press('c');
    await settled();
    expect(await page.evaluate(() => window.lab.view.panelOpen)).toBe(false);
    const r = await canvasRect();
    // Beside the teapot's highlight, where the shading changes fastest.
    const p = await probeAt(r.x + r.w * 0.53, r.y + r.h * 0.53, { touch: false });
    console.log(`desktop: under the click ${p.under}, probe ${p.color}, under the mark ${p.markColor}, ${p.moved.toFixed(4)} from the point; picture ${p.r0.w}×${p.r0.h} → ${p.r1.w}×${p.r1.h}`);
    expect(await page.evaluate(() => window.lab.view.panelOpen)).toBe(true);
    expect(p.moved, 'distance from the clicked surface point (eye space)').toBeLessThan(0.01);
    expect(near(p.color, p.under, 3), `probe ${p.color} vs the clicked pixel ${p.under}`).toBe(true);
    expect(near(p.markColor, p.under, 6), `under the mark ${p.markColor} vs the clicked pixel ${p.under}`).toBe(true);
    await page.keyboard.press('Escape');
  });

  it('on a 390×844 touch phone: the tap\'s numbers are on screen beside the picture, and read the tapped point', async () => {
    await page.setViewport({ width: 390, height: 844, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
    await openApp(page, app.url);
    await page.evaluate(() => window.lab.commit({ view: { markers: false } }));
    await settled();
    expect(await page.evaluate(() => window.lab.view.panelOpen)).toBe(false);
    const r = await canvasRect();
    // The teapot's highlight, as the tester tapped it.
    const p = await probeAt(195, r.y + r.h * 0.561, { touch: true });
    console.log(`phone: under the tap ${p.under}, probe ${p.color}, under the mark ${p.markColor}, ${p.moved.toFixed(4)} from the point; picture ${p.r0.w}×${p.r0.h} → ${p.r1.w}×${p.r1.h}`);
    expect(p.moved, 'distance from the tapped surface point (eye space)').toBeLessThan(0.01);
    expect(near(p.color, p.under, 3), `probe ${p.color} vs the tapped pixel ${p.under}`).toBe(true);
    expect(near(p.markColor, p.under, 6), `under the mark ${p.markColor} vs the tapped pixel ${p.under}`).toBe(true);
    // The probe's first lines are on screen, and not over the picture.
    const box = await page.evaluate(() => {
      const b = document.getElementById('probe-text').getBoundingClientRect();
      return { top: b.top, bottom: b.bottom, left: b.left, right: b.right, vh: innerHeight, hit: document.elementFromPoint(b.left + 20, b.top + 8)?.id };
    });
    expect(box.top).toBeGreaterThanOrEqual(p.r1.y + p.r1.h - 1);
    expect(box.top + 60).toBeLessThanOrEqual(box.vh);
    expect(box.hit).toBe('probe-text');
    expect(await page.$eval('#probe-text', (el) => el.textContent)).toMatch(/^Phong, triangle \d+/);
    // The picture still shows, whole, above the numbers.
    expect(p.r1.h).toBeGreaterThan(200);
  });

  it('logged no console error', () => {
    expect(app.problems).toEqual([]);
  });
});
