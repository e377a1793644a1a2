// Robust in a real browser: lost contexts, links that hold the view, Back and Forward, keyboard
// shortcuts, the screenshot, a shader that stops compiling, and a browser without WebGL. Each
// test starts from the app freshly loaded (beforeEach).
import { describe, it, expect, beforeAll, afterAll, beforeEach } from 'vitest';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { chromiumPath } from '../helpers/browser.js';
import { startApp, openApp } from '../helpers/app-page.js';

let app, page, url;

beforeAll(async () => {
  app = await startApp({ width: 800, height: 600 });
  ({ page, url } = app);
});

// Each test from the app freshly loaded (app.reset) with the markers off at 200 x 150, so one
// failure never fails the next.
beforeEach(async () => {
  await app.reset();
  await page.evaluate(() => { window.lab.commit({ view: { markers: false } }); window.lab.setSize(200, 150); });
});

afterAll(async () => {
  await app?.close();
});

async function open(where) {
  await openApp(page, where);
  await page.evaluate(() => { window.lab.commit({ view: { markers: false } }); window.lab.setSize(200, 150); });
}
const snapshot = () => page.evaluate(() => { const s = window.lab.snapshot(); return { width: s.width, height: s.height, data: Array.from(s.data) }; });
const frames = (n = 2) => page.evaluate((k) => new Promise((r) => { const step = (i) => (i ? requestAnimationFrame(() => step(i - 1)) : r()); step(k); }), n);
const same = (a, b) => a.data.every((v, i) => v === b.data[i]);

describe('robustness in Chromium', () => {
  it('survives 100 context losses and restores with the same picture', async () => {
    const before = await snapshot();
    const result = await page.evaluate(async () => {
      const canvas = document.getElementById('view');
      const gl = canvas.getContext('webgl');
      const ext = gl.getExtension('WEBGL_lose_context');
      if (!ext) return { error: 'no WEBGL_lose_context' };
      let losses = 0, restores = 0;
      canvas.addEventListener('webglcontextlost', () => { losses++; });
      canvas.addEventListener('webglcontextrestored', () => { restores++; });
      for (let k = 0; k < 100; k++) {
        const restored = new Promise((r) => canvas.addEventListener('webglcontextrestored', r, { once: true }));
        ext.loseContext();
        await new Promise((r) => setTimeout(r, 0));
        ext.restoreContext();
        await restored;
      }
      return { losses, restores };
    });
    expect(result).toEqual({ losses: 100, restores: 100 });
    await frames();
    expect(same(before, await snapshot())).toBe(true);
  });

  it('keeps the view in the URL: a copied link reopens it, Back and Forward step through views', async () => {
    await page.evaluate(() => window.lab.commit({ scene: { shading: 'gouraud', material: { alpha: 33 } } }));
    await page.waitForFunction(() => location.hash.startsWith('#scene='));
    await new Promise((r) => setTimeout(r, 1100)); // the next change is a new history entry
    const gouraudLink = await page.evaluate(() => location.href);
    const gouraud = await snapshot();
    await page.evaluate(() => window.lab.commit({ scene: { shading: 'flat' } }));
    await page.waitForFunction((u) => location.href !== u, {}, gouraudLink);
    const flat = await snapshot();
    expect(same(gouraud, flat)).toBe(false);
    await page.goBack();
    await page.waitForFunction(() => window.lab.scene.shading === 'gouraud');
    await frames();
    expect(same(gouraud, await snapshot())).toBe(true);
    await page.goForward();
    await page.waitForFunction(() => window.lab.scene.shading === 'flat');
    // A fresh page from the link: the same view.
    await open(gouraudLink);
    expect(await page.evaluate(() => [window.lab.scene.shading, window.lab.scene.material.alpha])).toEqual(['gouraud', 33]);
    expect(same(gouraud, await snapshot())).toBe(true);
  });

  it('says what is wrong with a bad link and shows the default scene', async () => {
    await open(`${url}#scene=eyJzaGFkaW5nIjoidG9vbiJ9`); // {"shading":"toon"}
    expect(await page.$eval('#message', (el) => el.hidden)).toBe(false);
    expect(await page.$eval('#message-text', (el) => el.textContent)).toMatch(/link: shading: expected one of "flat", "gouraud", "phong", got "toon"/);
    expect(await page.evaluate(() => window.lab.scene.mesh.shape)).toBe('teapot');
  });

  it('says what is wrong with a bad link opened in a new tab, and keeps saying it after the page has loaded', async () => {
    const b64 = (o) => Buffer.from(typeof o === 'string' ? o : JSON.stringify(o)).toString('base64url');
    const good = b64({ shading: 'gouraud' });
    const cases = [
      [`#scene=${b64({ lights: [{ type: 'point', position: [0, 0, 'x'] }] })}`, /lights\[0\]\.position/],
      ['#scene=eyJtZXNoIjp7', /not valid JSON/],
      [`#scene=${good}&view=${b64({ layout: 'everything' })}`, /view\.layout/],
    ];
    for (const [hash, says] of cases) {
      const tab = await app.browser.newPage();
      await tab.setViewport({ width: 800, height: 600 });
      await openApp(tab, `${url}${hash}`);
      await tab.evaluate(() => window.lab.settled());
      await new Promise((r) => setTimeout(r, 300));
      const shown = await tab.evaluate(() => ({ hidden: document.getElementById('message').hidden, text: document.getElementById('message-text').textContent, title: document.getElementById('message-title').textContent, mesh: window.lab.scene.mesh.shape }));
      expect(shown.hidden, `${hash}: the message is shown`).toBe(false);
      expect(shown.title, hash).toMatch(/link/);
      expect(shown.text, hash).toMatch(says);
      expect(shown.mesh, hash).toBe('teapot');
      await tab.close();
    }
  });

  it('switches modes and toggles from the keyboard, and lists the shortcuts in a help overlay', async () => {
    await open(url);
    for (const [key, mode] of [['1', 'flat'], ['2', 'gouraud'], ['3', 'phong']]) {
      await page.keyboard.press(key);
      expect(await page.evaluate(() => window.lab.scene.shading)).toBe(mode);
    }
    await page.keyboard.press('b');
    expect(await page.evaluate(() => window.lab.scene.material.specular)).toBe('blinn-phong');
    await page.keyboard.press('b');
    await page.keyboard.press('v');
    expect(await page.evaluate(() => window.lab.view.layout)).toBe('flat | Gouraud');
    await page.keyboard.press('?');
    expect(await page.$eval('#help', (el) => el.hidden)).toBe(false);
    expect(await page.$$eval('#help-list kbd', (els) => els.map((e) => e.textContent))).toEqual(['1', '2', '3', 'b', 'v', 'd', 'm', 'w', 'g', 'c', 'f', 'r', 's', '?', 'Esc', '← → ↑ ↓', '+ −']);
    await page.keyboard.press('?');
    expect(await page.$eval('#help', (el) => el.hidden)).toBe(true);
  });

  it('saves the canvas as a PNG of the drawn picture', async () => {
    const png = await page.evaluate(() => new Promise((resolve) => {
      const orig = URL.createObjectURL;
      URL.createObjectURL = (blob) => {
        URL.createObjectURL = orig;
        blob.arrayBuffer().then((b) => resolve({ type: blob.type, size: b.byteLength, magic: Array.from(new Uint8Array(b, 0, 4)) }));
        return orig(blob);
      };
      window.lab.saveScreenshot();
    }));
    expect(png.type).toBe('image/png');
    expect(png.magic).toEqual([0x89, 0x50, 0x4e, 0x47]);
    expect(png.size).toBeGreaterThan(1000); // a picture, not an empty canvas
  });

  it('shows a shader compile error with its log and numbered source, and keeps drawing with the last good program', async () => {
    await open(url);
    const good = await snapshot();
    await page.evaluate(() => {
      const files = window.lab.renderer.files;
      window.lab.setShaderFile('phong.frag', files['phong.frag'].replace('vec3 n = normalize(v_normal);', 'vec3 n = normalize(v_normal) * notDeclared;'));
      window.lab.renderNow();
    });
    expect(await page.$eval('#message-title', (el) => el.textContent)).toMatch(/did not compile/);
    const text = await page.$eval('#message-text', (el) => el.textContent);
    expect(text).toMatch(/fragment shader phong\.frag failed to compile/);
    expect(text).toMatch(/notDeclared/);
    expect(text).toMatch(/\n\s*\d+ \| /);
    expect(same(good, await snapshot())).toBe(true);
    await page.evaluate(() => { window.lab.resetShaders(); window.lab.renderNow(); });
    expect(await page.$eval('#message', (el) => el.hidden)).toBe(true);
    expect(same(good, await snapshot())).toBe(true);
  });

  it('does not draw while the tab is hidden', async () => {
    const drawn = await page.evaluate(async () => {
      Object.defineProperty(document, 'hidden', { configurable: true, get: () => true });
      let frames = 0;
      const orig = window.lab.renderer.draw;
      window.lab.renderer.draw = (...a) => { frames++; return orig(...a); };
      window.lab.commit({ scene: { shading: 'flat' } });
      await new Promise((r) => setTimeout(r, 200));
      window.lab.renderer.draw = orig;
      delete document.hidden;
      return { frames };
    });
    expect(drawn.frames).toBe(0);
  });

  it('follows the window size and devicePixelRatio', async () => {
    await page.evaluate(() => window.lab.setSize(null));
    await page.setViewport({ width: 640, height: 480, deviceScaleFactor: 2 });
    await frames(3);
    // The canvas fills the picture area (the window's width on a narrow screen, less the text
    // under it and the controls' sheet), its drawing buffer that size times devicePixelRatio.
    const size = await page.evaluate(() => { const c = document.getElementById('view'); return [c.width, c.height, c.clientWidth, c.clientHeight]; });
    expect(size[2]).toBe(640);
    expect(size[3]).toBeGreaterThan(150);
    expect(size.slice(0, 2)).toEqual([2 * size[2], 2 * size[3]]);
    await page.setViewport({ width: 500, height: 400, deviceScaleFactor: 1 });
    await frames(3);
    const small = await page.evaluate(() => { const c = document.getElementById('view'); return [c.width, c.height, c.clientWidth, c.clientHeight]; });
    expect(small[2]).toBe(500);
    expect(small.slice(0, 2)).toEqual(small.slice(2));
  });

  it('opens an OBJ file from the picker, and from a drop: the mesh appears with its counts', async () => {
    const { writeFileSync } = await import('node:fs');
    const file = path.join(mkdtempSync(path.join(tmpdir(), 'shading-lab-obj-')), 'pyramid.obj');
    writeFileSync(file, 'v 0 1 0\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 2\nf 2 5 4 3\n');
    const before = await snapshot();
    const input = await page.$('#file');
    await input.uploadFile(file);
    await page.waitForFunction(() => window.lab.scene.mesh.obj === 'pyramid.obj');
    await frames();
    expect(await page.$eval('#stats', (el) => el.textContent)).toMatch(/^6 triangles, 5 vertices/);
    expect(same(before, await snapshot())).toBe(false);
    // Dropped onto the page.
    await page.evaluate(() => {
      const dt = new DataTransfer();
      dt.items.add(new File(['v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n'], 'tetra.obj'));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    });
    await page.waitForFunction(() => window.lab.scene.mesh.obj === 'tetra.obj');
    await frames();
    expect(await page.$eval('#stats', (el) => el.textContent)).toMatch(/^4 triangles, 4 vertices/);
  });

  it('says which line of a bad OBJ file is wrong, keeps the previous model, and refuses files over the limit', async () => {
    // The previous model: a good file, dropped.
    await page.evaluate(() => {
      const dt = new DataTransfer();
      dt.items.add(new File(['v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n'], 'tetra.obj'));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    });
    await page.waitForFunction(() => window.lab.scene.mesh.obj === 'tetra.obj');
    await frames();
    const before = await snapshot();
    await page.evaluate(() => {
      const dt = new DataTransfer();
      dt.items.add(new File(['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n'], 'broken.obj'));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    });
    await page.waitForFunction(() => !document.getElementById('message').hidden);
    expect(await page.$eval('#message-title', (el) => el.textContent)).toBe('Cannot load broken.obj');
    expect(await page.$eval('#message-text', (el) => el.textContent)).toMatch(/^broken\.obj: line 4: .*7/);
    expect(await page.evaluate(() => window.lab.scene.mesh.obj)).toBe('tetra.obj');
    expect(same(before, await snapshot())).toBe(true);
    // Over the limit: refused before reading, with the sizes.
    await page.evaluate(() => window.lab.openFile({ name: 'huge.obj', size: 80 * 1048576, text: () => { throw new Error('must not be read'); } }));
    expect(await page.$eval('#message-text', (el) => el.textContent)).toMatch(/huge\.obj is 80\.0 MB; the largest OBJ file the lab reads is 64 MB/);
    // The file's text never becomes markup.
    await page.evaluate(() => {
      const dt = new DataTransfer();
      dt.items.add(new File(['v 0 0 0\nf <img src=x onerror=alert(1)>\n'], 'evil.obj'));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    });
    await page.waitForFunction(() => document.getElementById('message-title').textContent === 'Cannot load evil.obj');
    expect(await page.$$eval('#message img', (els) => els.length)).toBe(0);
    await page.click('#message-close');
  });

  it('logged no console error in the whole run', () => {
    // The shader test's ShaderError is shown in the page, not logged.
    expect(app.problems).toEqual([]);
  });
});

describe('a browser without WebGL', () => {
  it('gets a clear message, not a blank page', async () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'shading-lab-nogl-'));
    const b = await puppeteer.launch({
      executablePath: chromiumPath(), headless: true, userDataDir: dir,
      args: ['--no-sandbox', '--disable-gpu', '--disable-3d-apis', '--disable-webgl', '--disable-dev-shm-usage', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
    });
    try {
      const p = await b.newPage();
      const errors = [];
      p.on('pageerror', (e) => errors.push(e.message));
      await p.goto(url, { waitUntil: 'load' });
      await p.waitForFunction(() => !document.getElementById('message').hidden);
      expect(await p.$eval('#message-title', (el) => el.textContent)).toBe('This browser has no WebGL');
      expect(await p.$eval('#mode-name', (el) => el.textContent)).toBe('No WebGL');
      expect(errors).toEqual([]);
    } finally {
      await b.close();
      rmSync(dir, { recursive: true, force: true });
    }
  });
});

describe('the production build', () => {
  it('runs from `vite build` under its Content-Security-Policy with no console error', async () => {
    const { build, preview } = await import('vite');
    const { ROOT } = await import('../helpers/app-page.js');
    const outDir = mkdtempSync(path.join(tmpdir(), 'shading-lab-dist-'));
    await build({ root: ROOT, configFile: path.join(ROOT, 'vite.config.js'), logLevel: 'error', build: { outDir, emptyOutDir: true } });
    const server = await preview({ root: ROOT, configFile: path.join(ROOT, 'vite.config.js'), logLevel: 'error', build: { outDir }, preview: { port: 0, host: '127.0.0.1', strictPort: false } });
    const p = await app.browser.newPage();
    const errors = [];
    p.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    p.on('pageerror', (e) => errors.push(e.message));
    try {
      const html = await (await fetch(server.resolvedUrls.local[0])).text();
      expect(html).toMatch(/Content-Security-Policy/);
      expect(html).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/); // no inline script
      await openApp(p, server.resolvedUrls.local[0]);
      const lit = await p.evaluate(() => { const s = window.lab.snapshot(); let n = 0; for (let i = 0; i < s.data.length; i += 4) if (s.data[i] > 30) n++; return n; });
      expect(lit).toBeGreaterThan(1000);
      // The difference map's worker is bundled and allowed by the policy (worker-src 'self').
      await p.evaluate(() => window.lab.commit({ view: { difference: 'mode vs exact reference' } }));
      await p.waitForFunction(() => window.lab.heat !== null || !document.getElementById('message').hidden, { timeout: 60000 });
      const heat = await p.evaluate(() => window.lab.heat && { max: window.lab.heat.max, what: window.lab.heat.what });
      expect(heat?.what).toBe('|phong − exact|');
      expect(heat.max).toBeGreaterThan(0);
      expect(errors).toEqual([]);
    } finally {
      await p.close();
      await new Promise((r) => server.httpServer.close(r));
      rmSync(outDir, { recursive: true, force: true });
    }
  });
});
