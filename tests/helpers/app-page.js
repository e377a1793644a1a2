// The app for the end-to-end tests: the Vite dev server (without HMR: a file edited while a
// test runs must not reload the page) and a browser page on it (Chromium, or Firefox with
// browser: 'firefox') that records every console error and page error in `problems`.
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createServer } from 'vite';
import { launchBrowser } from './browser.js';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

export async function startApp({ width = 900, height = 650, deviceScaleFactor = 1, browser: which = 'chrome' } = {}) {
  const server = await createServer({ root: ROOT, configFile: path.join(ROOT, 'vite.config.js'), logLevel: 'error', server: { port: 0, strictPort: false, host: '127.0.0.1', hmr: false } });
  await server.listen();
  let launched;
  try {
    launched = await launchBrowser({ browser: which });
  } catch (err) {
    await server.close();
    throw err;
  }
  const { browser, close: closeBrowser } = launched;
  const page = await browser.newPage();
  await page.setViewport({ width, height, deviceScaleFactor });
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console.error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  const url = server.resolvedUrls.local[0];
  return {
    server, browser, page, problems, url,
    /**
     * A known page state for each test (call it in beforeEach): the viewport startApp was given,
     * nothing stored for the origin (the app keeps settings, the Practice page work, in
     * storage), and `path` (default the app) loaded afresh; for the app, its first mesh drawn.
     */
    async reset(path = '') {
      await page.goto('about:blank');
      await page.setViewport({ width, height, deviceScaleFactor });
      const cdp = await page.createCDPSession();
      try {
        await cdp.send('Storage.clearDataForOrigin', { origin: new URL(url).origin, storageTypes: 'all' });
      } finally {
        await cdp.detach();
      }
      if (path === '') await openApp(page, url);
      else await page.goto(`${url}${path}`, { waitUntil: 'load' });
    },
    async close() { await closeBrowser(); await server.close(); },
  };
}

/** Load `url` and wait until the app's first mesh is on screen. */
export async function openApp(page, url) {
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => Boolean(window.lab && window.lab.ready)); // a Promise would be awaited
  await page.evaluate(() => window.lab.ready);
}
