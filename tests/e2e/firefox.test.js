// A smoke test in Firefox ESR (Debian's firefox-esr, puppeteer-core over WebDriver BiDi, headful
// on npm test's X server: headless Firefox has no WebGL here, headful Firefox draws with Mesa's
// llvmpipe): both pages load with no console error, the default teapot draws and matches
// Chromium's picture (SwiftShader) inside the silhouette, a shortcut switches the mode, and the
// Practice page grades an exercise. Each test starts from a blank page of the app's origin with
// its storage cleared and the same viewport (beforeEach).
import { describe, it, expect, beforeAll, afterAll, beforeEach } from 'vitest';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { startApp, openApp, ROOT } from '../helpers/app-page.js';

const W = 480, H = 360;
// Firefox (llvmpipe) against Chromium (SwiftShader), interior pixels: the same triangles and
// shaders, rounded alike to within 2/255 but for the edges inside the silhouette, where the
// handle and the spout cross the body, which each browser antialiases its own way. Measured
// here: 22 of 29,361 interior pixels over 2/255 (0.075%), all on those two edges, the worst
// 12/255. Allowed: 0.2% over 2/255, none over 16/255 (a lost term or a wrong normal moves
// thousands of pixels by more). The run prints its own figures.
const TOLERANCE = { level: 2, fraction: 0.002, worst: 16 };

let firefox, chromium;

beforeAll(async () => {
  firefox = await startApp({ browser: 'firefox', width: 900, height: 650 });
  chromium = await startApp({ width: 900, height: 650 });
  console.log(`Firefox ${await firefox.browser.version()} against ${await chromium.browser.version()}`);
});

afterAll(async () => {
  await firefox?.close();
  await chromium?.close();
});

beforeEach(async () => {
  for (const app of [firefox, chromium]) {
    // A page of the app's origin that is not the app, to clear what the app stores.
    await app.page.goto(`${app.url}package.json`, { waitUntil: 'load' });
    await app.page.evaluate(() => { localStorage.clear(); sessionStorage.clear(); });
    await app.page.setViewport({ width: 900, height: 650 });
  }
});

// Firefox under llvmpipe is slow (a test takes tens of seconds on a loaded machine).
const SLOW = 180_000;

// The picture at W x H once everything is drawn, as RGBA rows. Sent as base64: an array of
// numbers takes Firefox's BiDi tens of seconds to serialize at this size.
async function picture(page) {
  await page.evaluate(([w, h]) => window.lab.setSize(w, h), [W, H]);
  await page.evaluate(() => window.lab.settled());
  const { width, height, b64 } = await page.evaluate(() => {
    const s = window.lab.snapshot();
    let bin = '';
    for (let k = 0; k < s.data.length; k += 0x8000) bin += String.fromCharCode(...s.data.subarray(k, k + 0x8000));
    return { width: s.width, height: s.height, b64: btoa(bin) };
  });
  return { width, height, data: Buffer.from(b64, 'base64') };
}

describe('Firefox ESR', () => {
  it('loads index.html with no console error and draws the default teapot as Chromium does, inside the silhouette', async () => {
    await openApp(firefox.page, firefox.url);
    await openApp(chromium.page, chromium.url);
    expect(await firefox.page.evaluate(() => window.lab.scene.mesh.shape)).toBe('teapot');
    const ff = await picture(firefox.page), ch = await picture(chromium.page);
    expect([ff.width, ff.height]).toEqual([W, H]);
    expect([ch.width, ch.height]).toEqual([W, H]);
    // Interior: pixels whose 5x5 neighbourhood is off the background in both pictures (the
    // silhouette's antialiasing and the markers' edges are each browser's own).
    const bg = ch.data.slice(0, 3);
    const isBg = (img, x, y) => { const o = (y * W + x) * 4; return Math.abs(img.data[o] - bg[0]) + Math.abs(img.data[o + 1] - bg[1]) + Math.abs(img.data[o + 2] - bg[2]) <= 3; };
    let compared = 0, over = 0, worst = 0, lit = 0;
    for (let y = 2; y < H - 2; y++) {
      for (let x = 2; x < W - 2; x++) {
        let inside = true;
        for (let dy = -2; dy <= 2 && inside; dy++) for (let dx = -2; dx <= 2 && inside; dx++) inside = !isBg(ch, x + dx, y + dy) && !isBg(ff, x + dx, y + dy);
        if (!inside) continue;
        compared++;
        const o = (y * W + x) * 4;
        const d = Math.max(...[0, 1, 2].map((k) => Math.abs(ff.data[o + k] - ch.data[o + k])));
        worst = Math.max(worst, d);
        if (d > TOLERANCE.level) over++;
        if (ff.data[o] + ff.data[o + 1] + ff.data[o + 2] > 60) lit++;
      }
    }
    console.log(`Firefox vs Chromium, the default teapot at ${W}×${H}: ${compared} interior pixels, ${over} over ${TOLERANCE.level}/255 (${((100 * over) / compared).toFixed(3)}%), worst ${worst}/255`);
    expect(compared, 'the teapot covers a good part of the picture in both').toBeGreaterThan(W * H * 0.1);
    expect(lit, 'and is lit').toBeGreaterThan(compared * 0.3);
    expect(over / compared).toBeLessThanOrEqual(TOLERANCE.fraction);
    expect(worst).toBeLessThanOrEqual(TOLERANCE.worst);
    expect(firefox.problems).toEqual([]);
  }, SLOW);

  it('switches the mode with a shortcut (2: Gouraud, 3: Phong)', async () => {
    const { page } = firefox;
    await openApp(page, firefox.url);
    expect(await page.$eval('#mode-name', (el) => el.textContent)).toBe('Phong:');
    const before = await picture(page);
    await page.click('#view');
    await page.keyboard.press('2');
    await page.waitForFunction(() => window.lab.scene.shading === 'gouraud', { timeout: 10_000 });
    expect(await page.$eval('#mode-name', (el) => el.textContent)).toBe('Gouraud:');
    const gouraud = await picture(page);
    let changed = 0;
    for (let i = 0; i < before.data.length; i += 4) if (Math.abs(before.data[i] - gouraud.data[i]) > 6) changed++;
    expect(changed, 'Gouraud draws another picture').toBeGreaterThan(100);
    await page.keyboard.press('3');
    await page.waitForFunction(() => window.lab.scene.shading === 'phong', { timeout: 10_000 });
    expect(await page.$eval('#mode-name', (el) => el.textContent)).toBe('Phong:');
    expect(firefox.problems).toEqual([]);
  }, SLOW);

  it('loads practice.html with no console error and grades an exercise: the starter short of full marks, the lab\'s solution full', async () => {
    const { page } = firefox;
    await page.goto(`${firefox.url}practice.html#diffuse`, { waitUntil: 'load' });
    await page.waitForFunction(() => Boolean(window.practice?.ready), { timeout: 60_000 });
    const summary = () => page.evaluate(() => { const s = document.getElementById('summary'); return { score: Number(s.dataset.score), max: Number(s.dataset.max), reason: s.dataset.reason }; });
    const starter = await summary();
    expect(starter.max).toBe(10);
    expect(starter.score).toBeLessThan(10);
    const solution = readFileSync(path.join(ROOT, 'shaders', 'phong-reflection.glsl'), 'utf8'); // the lab's file is the solution
    const n = await page.evaluate(() => window.practice.verdicts);
    // One transaction, as a paste makes.
    await page.evaluate((t) => { const v = window.practice.editors[0].view; v.dispatch({ changes: { from: 0, to: v.state.doc.length, insert: t } }); }, solution);
    await page.waitForFunction((k) => window.practice.verdicts > k && window.practice.settled(), { timeout: 60_000 }, n);
    expect(await summary()).toEqual({ score: 10, max: 10, reason: 'pass' });
    const passes = await page.$$eval('#results .scene', (s) => s.map((x) => x.dataset.pass));
    expect(passes.length).toBeGreaterThan(0);
    expect(passes.every((p) => p === 'true')).toBe(true);
    expect(firefox.problems).toEqual([]);
  }, SLOW);
});
