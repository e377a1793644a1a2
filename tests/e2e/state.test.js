// One state, every view derived from it, in Chromium as a user would drive it: shortcuts that
// work after any panel click, a link that reopens the same pixels (split layout, difference map,
// pitfalls) and Back, captions that name what each pane draws, a probe that follows the state,
// and a difference map computed off the main thread (in a worker, the page's frames running
// meanwhile). Each test starts from the app freshly loaded (beforeEach).
import { describe, it, expect, beforeAll, afterAll, beforeEach } from 'vitest';
import { startApp, openApp } from '../helpers/app-page.js';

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

const settled = (p = page) => p.evaluate(() => window.lab.settled());
const state = (p = page) => p.evaluate(() => window.lab.state);
const commit = (change) => page.evaluate((c) => window.lab.commit(c), change);
const picture = (p = page) => p.evaluate(() => {
  const s = window.lab.snapshot();
  const h = window.lab.heat;
  return { width: s.width, height: s.height, data: Array.from(s.data), heat: h && Array.from(h.image.data) };
});
const control = async (name, selector) => {
  const h = await page.evaluateHandle((label, sel) => [...document.querySelectorAll('.lil-controller')].find((el) => el.querySelector('.lil-name')?.textContent === label)?.querySelector(sel) ?? null, name, selector);
  if (!h.asElement()) throw new Error(`no "${name}" control`);
  return h.asElement();
};
const openFolders = () => page.evaluate(() => document.querySelectorAll('.lil-gui.lil-closed > .lil-title').forEach((t) => t.click()));
// Pixels of pane k of n that differ between two snapshots.
const paneDiff = (a, b, k, n) => {
  let d = 0;
  const x0 = Math.floor((k * a.width) / n), x1 = Math.floor(((k + 1) * a.width) / n);
  for (let y = 0; y < a.height; y++) for (let x = x0; x < x1; x++) {
    const o = (y * a.width + x) * 4;
    if (Math.abs(a.data[o] - b.data[o]) + Math.abs(a.data[o + 1] - b.data[o + 1]) + Math.abs(a.data[o + 2] - b.data[o + 2]) > 6) d++;
  }
  return d;
};

describe('one state in Chromium', () => {
  it('after a click on any panel checkbox (or a choice in a menu), pressing 2 switches to Gouraud', async () => {
    await openFolders();
    await new Promise((r) => setTimeout(r, 400));
    const boxes = await page.$$eval('.lil-controller.lil-boolean input', (els) => els.map((e, k) => k));
    expect(boxes.length).toBeGreaterThanOrEqual(9);
    for (const k of boxes) {
      await commit({ scene: { shading: 'phong' } });
      const box = (await page.$$('.lil-controller.lil-boolean input'))[k];
      await box.click();
      expect(await page.evaluate(() => document.activeElement?.type)).toBe('checkbox');
      await page.keyboard.press('2');
      expect(await page.evaluate(() => window.lab.scene.shading), `checkbox ${k}`).toBe('gouraud');
      await box.click(); // back as it was
    }
    // A <select> keeps the focus too: its letter-jump must not eat the key.
    const select = await control('specular model', 'select');
    await select.select('phong');
    await select.focus();
    await page.keyboard.press('3');
    expect(await page.evaluate(() => window.lab.scene.shading)).toBe('phong');
    expect(await page.evaluate(() => window.lab.scene.material.specular)).toBe('phong');
    // A number typed into the panel keeps its digits.
    const alpha = await control('α (shininess)', 'input');
    await alpha.click({ count: 3 });
    await alpha.type('2');
    await alpha.press('Enter');
    await page.waitForFunction(() => window.lab.scene.material.alpha === 2);
    expect(await page.evaluate(() => window.lab.scene.shading)).toBe('phong');
    await commit({ scene: { material: { alpha: 10 } } });
  });

  it('d switches on the difference map chosen last, and off', async () => {
    await page.evaluate(() => document.activeElement?.blur());
    await page.keyboard.press('d');
    expect(await page.evaluate(() => window.lab.view.difference)).toBe('Gouraud vs Phong'); // at first
    await page.keyboard.press('d');
    await openFolders();
    await (await control('difference map', 'select')).select('flat vs Phong');
    await page.evaluate(() => document.activeElement?.blur());
    await page.keyboard.press('d');
    expect(await page.evaluate(() => window.lab.view.difference)).toBe('off');
    await page.keyboard.press('d');
    expect(await page.evaluate(() => window.lab.view.difference)).toBe('flat vs Phong');
    await page.keyboard.press('d');
    await settled();
  });

  it('announces a change of mode or layout in the status region, and not every frame', async () => {
    await page.evaluate(() => document.activeElement?.blur());
    expect(await page.$eval('#status', (el) => [el.getAttribute('role'), el.getAttribute('aria-live')])).toEqual(['status', 'polite']);
    await page.keyboard.press('1');
    expect(await page.$eval('#status', (el) => el.textContent)).toBe('Flat shading.');
    await page.keyboard.press('v');
    expect(await page.$eval('#status', (el) => el.textContent)).toMatch(/^views: flat \| Gouraud\.$/);
    // An orbit redraws many frames and says nothing.
    const c = await page.evaluate(() => { const b = document.getElementById('view').getBoundingClientRect(); return { x: b.left + b.width / 2, y: b.top + b.height / 2 }; });
    const changes = await page.evaluate(() => { window.statusChanges = 0; new MutationObserver(() => { window.statusChanges++; }).observe(document.getElementById('status'), { childList: true, characterData: true, subtree: true }); });
    expect(changes).toBe(undefined);
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    await page.mouse.move(c.x + 80, c.y + 10, { steps: 8 });
    await page.mouse.up();
    await settled();
    expect(await page.evaluate(() => window.statusChanges)).toBe(0);
    await commit({ scene: { shading: 'phong' }, view: { layout: 'single' } });
  });

  it('closes the help, the probe, an error and picture-only mode with Escape, one at a time', async () => {
    await page.evaluate(() => document.activeElement?.blur());
    await page.keyboard.press('?');
    expect(await page.$eval('#help', (el) => el.hidden)).toBe(false);
    await page.keyboard.press('Escape');
    expect(await page.$eval('#help', (el) => el.hidden)).toBe(true);
    const c = await page.evaluate(() => { const b = document.getElementById('view').getBoundingClientRect(); return { x: b.left + b.width / 2, y: b.top + b.height / 2 }; });
    await page.mouse.click(c.x, c.y);
    await settled();
    expect(await page.$eval('#probe', (el) => el.hidden)).toBe(false);
    await page.keyboard.press('f');
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => window.lab.view.chrome)).toBe(true);
    expect(await page.$eval('#probe', (el) => el.hidden)).toBe(false);
    await page.keyboard.press('Escape');
    expect(await page.$eval('#probe', (el) => el.hidden)).toBe(true);
    await page.evaluate(() => window.lab.openSceneText('{"shading": "toon"}', 'toon.json'));
    expect(await page.$eval('#message', (el) => el.hidden)).toBe(false);
    await page.keyboard.press('Escape');
    expect(await page.$eval('#message', (el) => el.hidden)).toBe(true);
  });

  it('a link copied with a split layout, a difference map and two pitfalls reopens with identical pixels; Back restores the previous view', async () => {
    await page.evaluate(() => window.lab.loadPreset('lost-highlight'));
    await page.evaluate(() => window.lab.setSize(240, 180));
    await settled();
    await openFolders();
    await new Promise((r) => setTimeout(r, 400));
    // As a user: the views menu, the difference map menu, two pitfall boxes.
    await (await control('views', 'select')).select('flat | Gouraud | Phong');
    await settled();
    await (await control('difference map', 'select')).select('with pitfalls vs without');
    await settled();
    await (await control('no max(cos θ, 0)', 'input')).click();
    await settled();
    await new Promise((r) => setTimeout(r, 400)); // the URL is written a moment after a change
    const before = await picture();
    const beforeHash = await page.evaluate(() => location.hash);
    await (await control('no renormalization (Phong)', 'input')).click();
    await settled();
    await page.waitForFunction((h) => location.hash !== h, {}, beforeHash);
    const link = await page.evaluate(() => location.href);
    const mine = await picture();
    expect(mine.heat).not.toBe(null);
    const s = await state();
    expect([s.view.layout, s.view.difference, s.view.pitfalls.noMax, s.view.pitfalls.noRenormalize]).toEqual(['flat | Gouraud | Phong', 'with pitfalls vs without', true, true]);

    // A new page from the link: the same state, the same pixels (canvas and map).
    const other = await app.browser.newPage();
    await other.setViewport({ width: 1024, height: 700 });
    await openApp(other, link);
    await other.evaluate(() => window.lab.setSize(240, 180));
    await settled(other);
    const t = await state(other);
    expect(t.scene).toEqual(s.scene);
    for (const key of ['layout', 'difference', 'pitfalls', 'lightsOff', 'markers', 'wireframe', 'normalLines']) expect(t.view[key], key).toEqual(s.view[key]);
    const theirs = await picture(other);
    expect(theirs.data).toEqual(mine.data);
    expect(theirs.heat).toEqual(mine.heat);
    // The split layout comes back when the map is switched off, in both pages alike.
    await other.evaluate(() => window.lab.commit({ view: { difference: 'off' } }));
    await settled(other);
    expect(await other.$$eval('#captions .pane-caption', (els) => els.length)).toBe(3);
    await other.close();

    // Back: the view before the last change, and its pixels.
    await page.goBack();
    await page.waitForFunction(() => !window.lab.view.pitfalls.noRenormalize);
    await settled();
    expect(await page.evaluate(() => location.hash)).toBe(beforeHash);
    expect((await state()).view.pitfalls.noMax).toBe(true);
    const back = await picture();
    expect(back.heat).toEqual(before.heat);
    await page.goForward();
    await page.waitForFunction(() => window.lab.view.pitfalls.noRenormalize);
    await commit({ view: { difference: 'off', layout: 'single', pitfalls: { noMax: false, noRenormalize: false } } });
    await page.evaluate(() => window.lab.setSize(null));
  });

  it('names in each pane\'s caption what that pane draws, for each pitfall and each specular model: in its short line, and in its whole formula a click away', async () => {
    await page.evaluate(() => window.lab.loadPreset('lost-highlight'));
    await commit({ view: { layout: 'flat | Gouraud | Phong', wireframe: 'off', formulas: false } });
    await settled();
    // The short lines under the panes, and the whole formulas the first caption's click opens.
    const shorts = () => page.$$eval('#captions .pane-caption', (els) => els.map((e) => e.textContent));
    const whole = () => page.$$eval('#formulas .formula-entry', (els) => els.map((e) => e.textContent));
    await page.click('#captions .pane-caption');
    expect(await page.$eval('#formulas', (el) => el.hidden)).toBe(false);
    const PHRASES = {
      noRenormalize: [/n not renormalized/, /not renormalized/],
      modelMatrixNormals: [/normals by M, not M\^-T/, /normals by M, not M\^-T/],
      noMax: [/no max\(…, 0\)/, /no max\(…, 0\) on the diffuse term/],
      noSpecularGuard: [/no i·n > 0 guard/, /no i·n > 0 guard/],
    };
    for (const specular of ['phong', 'blinn-phong']) {
      await commit({ scene: { material: { specular } } });
      const [shortTerm, term] = specular === 'phong' ? [/specular \(r·v\)\^32/, /max\(r·v, 0\)\^32/] : [/specular \(n(_f)?·h\)\^32/, /max\(n(_f)?·h, 0\)\^32/];
      const [plainShort, plain] = [await shorts(), await whole()];
      for (const list of [plainShort, plain]) expect(list.map((c) => c.split(':')[0])).toEqual(['Flat', 'Gouraud', 'Phong']);
      for (const c of plainShort) { expect(c).toMatch(shortTerm); expect(c).not.toMatch(/pitfall/); }
      for (const c of plain) { expect(c).toMatch(term); expect(c).not.toMatch(/pitfall/); }
      if (specular === 'blinn-phong') for (const c of plain) expect(c).toMatch(/h = \(i \+ v\)\/\|i \+ v\|/);
      expect(plainShort.map((c) => c.split(':')[1].split('·')[0].trim())).toEqual(['one colour per face (n_f)', 'lit per vertex, colours interpolated', 'lit per pixel, n renormalized']);
      expect(plain[1]).toMatch(/lit at each vertex/);
      expect(plain[2]).toMatch(/renormalized; lit per pixel/);
      for (const [name, [shortPhrase, phrase]] of Object.entries(PHRASES)) {
        await commit({ view: { pitfalls: { [name]: true } } });
        const [cs, c] = [await shorts(), await whole()];
        // No renormalization exists only where something is interpolated and used per pixel: Phong.
        const panes = name === 'noRenormalize' ? [2] : [0, 1, 2];
        for (let k = 0; k < 3; k++) {
          if (panes.includes(k)) { expect(c[k], `${specular} ${name} pane ${k}`).toMatch(phrase); expect(cs[k], `${specular} ${name} short ${k}`).toMatch(shortPhrase); }
          else { expect(c[k], `${specular} ${name} pane ${k}`).not.toMatch(phrase); expect(cs[k], `${specular} ${name} short ${k}`).not.toMatch(/pitfall/); }
        }
        if (name === 'noRenormalize') expect(c[2]).not.toMatch(/interpolated and renormalized/);
        await commit({ view: { pitfalls: { [name]: false } } });
      }
    }
    await page.keyboard.press('Escape');
    expect(await page.$eval('#formulas', (el) => el.hidden)).toBe(true);
    // And the picture agrees with the captions: no renormalization changes the Phong pane only.
    await commit({ scene: { material: { specular: 'phong' } } });
    await settled();
    const a = await picture();
    await commit({ view: { pitfalls: { noRenormalize: true } } });
    await settled();
    const b = await picture();
    expect([paneDiff(a, b, 0, 3), paneDiff(a, b, 1, 3)]).toEqual([0, 0]);
    expect(paneDiff(a, b, 2, 3)).toBeGreaterThan(100);
    await commit({ view: { pitfalls: { noRenormalize: false }, layout: 'single' } });
  });

  it('the probe follows a mode change and an orbit, marks its pixel, and splits Gouraud\'s vertex colours', async () => {
    await page.evaluate(() => window.lab.loadPreset('lost-highlight'));
    await commit({ view: { layout: 'single', wireframe: 'off' }, scene: { shading: 'phong' } });
    await settled();
    const c = await page.evaluate(() => { const b = document.getElementById('view').getBoundingClientRect(); return { x: b.left + b.width * 0.55, y: b.top + b.height * 0.42, left: b.left, top: b.top }; });
    await page.mouse.click(c.x, c.y);
    await settled();
    const text = () => page.$eval('#probe-text', (el) => el.textContent);
    const phong = await text();
    expect(phong).toMatch(/^Phong, triangle \d+/);
    // The mark: opaque pixels of the overlay around the probed point.
    const marked = await page.evaluate(({ x, y, left, top }) => {
      const o = document.getElementById('overlay');
      const d = o.getContext('2d').getImageData(Math.round(x - left) - 8, Math.round(y - top) - 8, 17, 17).data;
      let n = 0; for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++;
      return n;
    }, c);
    expect(marked).toBeGreaterThan(20);
    await page.keyboard.press('2');
    await settled();
    const gouraud = await text();
    expect(gouraud).toMatch(/^Gouraud, triangle \d+/);
    for (const k of [1, 2, 3]) expect(gouraud).toMatch(new RegExp(`vertex ${k}: \\(.*\\) = ambient \\(.*\\) \\+ diffuse \\(.*\\) \\+ specular \\(`));
    expect(gouraud).toMatch(/The per-pixel terms below are what Phong would compute at this pixel/);
    // The probe's colour is the pixel's, within 3/255, before and after an orbit.
    const check = async () => {
      const r = await page.evaluate(() => window.lab.probe);
      const img = await picture();
      const v = await page.evaluate(() => window.lab.view.probe);
      const px = Math.floor(v.u * img.width), py = Math.floor(v.v * img.height);
      const o = (py * img.width + px) * 4;
      for (let k = 0; k < 3; k++) expect(Math.abs(img.data[o + k] - Math.min(1, r.color[k]) * 255)).toBeLessThanOrEqual(3);
    };
    await check();
    await page.mouse.move(c.x - 120, c.y + 60);
    await page.mouse.down();
    await page.mouse.move(c.x - 60, c.y + 40, { steps: 6 });
    await page.mouse.up();
    await settled();
    const orbited = await text();
    expect(orbited).toMatch(/^Gouraud/);
    expect(orbited).not.toBe(gouraud);
    await check();
    await page.keyboard.press('Escape');
  });

  it('a mode key, the shading menu or b in a split of fixed modes shows what was asked for; status, panel, caption and probe agree with the picture', async () => {
    await page.evaluate(() => window.lab.loadPreset('lost-highlight'));
    await commit({ view: { layout: 'single', wireframe: 'off', markers: false }, scene: { shading: 'flat' } });
    await page.evaluate(() => window.lab.setSize(300, 200));
    await settled();
    const flat = await picture();
    await commit({ scene: { shading: 'phong' }, view: { layout: 'flat | Gouraud | Phong' } });
    await settled();
    // Probe the middle of the left (flat) pane.
    const c = await page.evaluate(() => { const b = document.getElementById('view').getBoundingClientRect(); return { x: b.left + b.width / 6, y: b.top + b.height * 0.45 }; });
    await page.mouse.click(c.x, c.y);
    await settled();
    await page.evaluate(() => document.activeElement?.blur());
    await page.keyboard.press('1');
    await settled();
    const s = await state();
    expect([s.scene.shading, s.view.layout]).toEqual(['flat', 'single']);
    expect((await picture()).data).toEqual(flat.data); // the picture is the flat single view
    expect(await page.$eval('#status', (el) => el.textContent)).toMatch(/^Flat shading, views: single\.$/);
    expect(await page.$$eval('#captions .pane-caption', (els) => els.map((e) => e.textContent.split(':')[0]))).toEqual(['Flat']);
    expect(await page.$eval('#probe-text', (el) => el.textContent)).toMatch(/^Flat, triangle/);
    await openFolders();
    expect(await (await control('shading', 'select')).evaluate((el) => el.value)).toBe('flat');
    // The menu in a split: the note says what choosing does, and choosing does it.
    await commit({ view: { layout: 'Gouraud | Phong' } });
    await settled();
    expect(await page.$eval('#shading-note', (el) => !el.hidden && el.textContent)).toMatch(/each draw their own mode/);
    await (await control('shading', 'select')).select('gouraud');
    await settled();
    expect([(await state()).scene.shading, (await state()).view.layout]).toEqual(['gouraud', 'single']);
    expect(await page.$eval('#shading-note', (el) => el.hidden)).toBe(true);
    // A difference map between two fixed modes goes off for a mode key.
    await commit({ view: { difference: 'Gouraud vs Phong' } });
    await settled();
    await page.evaluate(() => document.activeElement?.blur());
    await page.keyboard.press('3');
    await settled();
    expect([(await state()).scene.shading, (await state()).view.difference]).toEqual(['phong', 'off']);
    // b in Phong | Blinn-Phong: the single view in the other model.
    await commit({ view: { layout: 'Phong | Blinn-Phong (4α)' }, scene: { material: { specular: 'phong' } } });
    await settled();
    await page.keyboard.press('b');
    await settled();
    const b = await state();
    expect([b.scene.material.specular, b.view.layout]).toEqual(['blinn-phong', 'single']);
    expect(await page.$eval('#formula', (el) => el.textContent)).toMatch(/n·h/);
    await commit({ view: { probe: null, markers: true }, scene: { material: { specular: 'phong' } } });
    await page.evaluate(() => window.lab.setSize(null));
  });

  it('does no needless main-thread work per commit: no drawing or readback while the worker computes, only the panel controllers that changed are rewritten', async () => {
    await page.evaluate(() => window.lab.loadPreset('several-lights'));
    await commit({ scene: { shading: 'gouraud' } });
    await page.evaluate(() => window.lab.setSize(480, 360));
    await settled();
    await openFolders();
    await new Promise((r) => setTimeout(r, 300));
    // Count the WebGL calls of the app's context: draws, and readbacks larger than the frame's 1 pixel.
    await page.evaluate(() => {
      const gl = document.getElementById('view').getContext('webgl');
      window.glCalls = { draws: 0, readbacks: 0 };
      for (const name of ['drawArrays', 'drawElements']) { const f = gl[name].bind(gl); gl[name] = (...a) => { window.glCalls.draws++; return f(...a); }; }
      const read = gl.readPixels.bind(gl);
      gl.readPixels = (x, y, w, h, ...rest) => { if (w * h > 1) window.glCalls.readbacks++; return read(x, y, w, h, ...rest); };
    });
    // The map on, then three changes while its first answer is computed (each a frame).
    const answered = await page.evaluate(() => window.lab.differenceAnswers);
    await commit({ view: { difference: 'mode vs exact reference' } });
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
    const first = await page.evaluate(() => ({ ...window.glCalls }));
    const t0 = Date.now();
    for (const alpha of [32, 34, 36]) {
      await commit({ scene: { material: { alpha } } });
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
    }
    const [during, answeredDuring] = await page.evaluate(() => [{ ...window.glCalls }, window.lab.differenceAnswers]);
    const loopMs = Date.now() - t0;
    await settled();
    const after = await page.evaluate(() => ({ ...window.glCalls }));
    const { referenceMs } = await page.evaluate(() => window.lab.heat);
    const busy = answeredDuring === answered; // no answer came back from the map on to the last commit
    console.log(`GL calls: first request ${JSON.stringify(first)}, after three commits in ${loopMs} ms (a reference takes ${referenceMs.toFixed(0)} ms; ${answeredDuring - answered} answers came back from the map on to the last commit) ${JSON.stringify(during)}, settled ${JSON.stringify(after)}`);
    expect(first.readbacks).toBe(1); // picture A for the first request
    if (busy) {
      expect(during).toEqual(first); // nothing drawn or read while the worker computes
      expect(after.readbacks).toBe(2); // and the newest state's picture once it is free: not one per commit
    }
    // Whatever the timing: up to the last commit, one readback for the first request and one per
    // answer the worker gave back since — never one per commit.
    expect(during.readbacks).toBeLessThanOrEqual(1 + answeredDuring - answered);
    expect(await page.evaluate(() => window.lab.heat.what)).toBe('|gouraud − exact|');
    await commit({ view: { difference: 'off' } });
    await settled();
    // The panel: a change of α rewrites the α controller, not the ~100 others.
    const touched = await page.evaluate(async () => {
      const changed = new Set();
      const observer = new MutationObserver((list) => { for (const m of list) { const c = (m.target.nodeType === 1 ? m.target : m.target.parentElement)?.closest('.lil-controller'); if (c) changed.add(c); } });
      observer.observe(document.getElementById('gui-host'), { subtree: true, attributes: true, childList: true, characterData: true });
      window.lab.commit({ scene: { material: { alpha: 40 } } });
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r())));
      observer.disconnect();
      return [...changed].map((c) => c.querySelector('.lil-name')?.textContent);
    });
    console.log(`controllers rewritten for a change of α: ${touched.join(', ')}`);
    expect(touched).toEqual(['α (shininess)']);
    await page.evaluate(() => window.lab.setSize(null));
  });

  it('computes the exact difference map in a worker: the page runs frames until its answer comes; progress shown, stale results dropped', async () => {
    // The torus's exact reference is a ray cast of its quartic, lit by four lights: heavy work,
    // which must not run on the page's thread. Counted, not timed (no test asserts a time): the
    // page's frames while the answer is on its way, and the worker that computes it.
    await page.evaluate(() => window.lab.loadPreset('several-lights'));
    await commit({ scene: { shading: 'gouraud' } });
    const [W, H] = [640, 480];
    await page.evaluate(([w, h]) => window.lab.setSize(w, h), [W, H]);
    await settled();
    const answered = await page.evaluate(() => window.lab.differenceAnswers);
    // The map asked for inside a frame, and the frames counted until its answer is in: a map
    // computed in the commit, on this thread, would be in before the next frame (0 frames).
    const frames = await page.evaluate((before) => new Promise((resolve) => {
      let n = 0;
      const step = () => { if (window.lab.differenceAnswers > before) resolve(n); else { n++; requestAnimationFrame(step); } };
      window.lab.commit({ view: { difference: 'mode vs exact reference' } });
      requestAnimationFrame(step);
    }), answered);
    const workers = page.workers().map((w) => w.url());
    console.log(`frames run while the exact map was computed: ${frames}; workers: ${workers.join(', ')}`);
    expect(frames).toBeGreaterThanOrEqual(3);
    expect(workers.some((u) => /reference-worker\.js/.test(u))).toBe(true);
    await commit({ view: { difference: 'off' } });
    await settled();

    // While it is computed the legend says so.
    await commit({ scene: { material: { alpha: 30 } } });
    await settled();
    await commit({ view: { difference: 'mode vs exact reference' } });
    const progress = await page.evaluate(() => !document.getElementById('heat-progress').hidden || window.lab.heat !== null);
    expect(progress).toBe(true);
    // Three changes in a row: the first two answers are stale when they come back.
    for (const alpha of [32, 34, 36]) await commit({ scene: { material: { alpha } } });
    await settled();
    const heat = await page.evaluate(() => ({ what: window.lab.heat.what, max: window.lab.heat.max, mean: window.lab.heat.mean, workerMs: window.lab.heat.workerMs, referenceMs: window.lab.heat.referenceMs }));
    console.log(`exact difference map at ${W}×${H}: reference ${heat.referenceMs.toFixed(0)} ms and map ${heat.workerMs.toFixed(0)} ms in the worker`);
    expect(heat.what).toBe('|gouraud − exact|');
    // What is shown is the answer for the last state: asking again for it gives the same map.
    await commit({ view: { difference: 'off' } });
    await settled();
    await commit({ view: { difference: 'mode vs exact reference' } });
    await settled();
    const again = await page.evaluate(() => ({ max: window.lab.heat.max, mean: window.lab.heat.mean }));
    expect(again).toEqual({ max: heat.max, mean: heat.mean });
    await commit({ view: { difference: 'off' } });
    await page.evaluate(() => window.lab.setSize(null));
  });

  it('logged no console error', () => {
    expect(app.problems).toEqual([]);
  });
});
