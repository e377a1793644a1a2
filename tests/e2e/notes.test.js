// A pitfall's note in the panel is true in every mode: "no renormalization" switched on in
// Gouraud or flat says it is a Phong-only pitfall and offers Phong (once it said "In this scene
// it changes no pixel… open 'lost highlight'"), and every note says which modes it affects.
// Each test loads the page afresh.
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
const NOTE = '.pitfall-note[data-pitfall="noRenormalize"]';
const note = () => page.$eval(NOTE, (el) => ({ lead: el.querySelector('p').textContent, none: el.querySelector('.no-effect').hidden ? null : el.querySelector('.no-effect').textContent, offer: el.querySelector('.offer').hidden ? null : el.querySelector('.offer').textContent, effect: el.dataset.effect }));

describe('the pitfalls\' notes', () => {
  it('each says which modes it affects', async () => {
    await openApp(page, app.url);
    const leads = await page.$$eval('.pitfall-note', (els) => els.map((el) => [el.dataset.pitfall, el.querySelector('p').textContent]));
    expect(leads).toHaveLength(4);
    for (const [name, text] of leads) expect(text, name).toMatch(name === 'noRenormalize' ? /^Phong only: / : /^In every mode \(flat, Gouraud and Phong\): /);
  });

  for (const key of ['2', '1']) {
    it(`"no renormalization" in ${key === '2' ? 'Gouraud' : 'flat'}: Phong only, not "changes no pixel", and an offer of Phong that shows it`, async () => {
      await openApp(page, app.url);
      await page.keyboard.press(key);
      await page.evaluate(() => document.querySelectorAll('.lil-gui.lil-closed > .lil-title').forEach((t) => t.click()));
      await page.evaluate(() => [...document.querySelectorAll('.lil-controller')].find((el) => el.querySelector('.lil-name')?.textContent === 'no renormalization (Phong)').querySelector('input').click());
      await settled();
      // Said once the picture is idle and measured: data-effect is absent or '' until then.
      await page.waitForFunction((sel) => ['changes', 'none'].includes(document.querySelector(sel).dataset.effect), { timeout: 30000 }, NOTE);
      const n = await note();
      console.log(`noRenormalize in mode ${key}: "${n.none}" [${n.offer}]`);
      const mode = key === '2' ? 'Gouraud' : 'flat';
      expect(n.none).toBe(`It shows only in Phong, and this view draws ${mode}: here it changes nothing.`);
      expect(n.offer).toBe('Show it in Phong');
      await page.click(`${NOTE} .offer`);
      await settled();
      expect(await page.evaluate(() => [window.lab.scene.shading, window.lab.view.pitfalls.noRenormalize])).toEqual(['phong', true]);
      // Measured again in Phong: it changes the teapot, and the note has nothing to add.
      await page.waitForFunction((sel) => document.querySelector(sel).dataset.effect === 'changes', { timeout: 30000 }, NOTE);
      expect((await note()).none).toBe(null);
    });
  }

  it('logged no console error', () => {
    expect(app.problems).toEqual([]);
  });
});
