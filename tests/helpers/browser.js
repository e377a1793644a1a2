// Debian's Chromium and Firefox ESR, driven by puppeteer-core (puppeteer's own download cannot
// work here). Chromium's flags are the ones that work as root in a container with no GPU and
// no network: SwiftShader provides WebGL 1 in software. Firefox is driven over WebDriver BiDi
// (ESR 128 and later) and runs headful, on the X server npm test starts (xvfb-run): headless
// Firefox has no WebGL here, headful Firefox draws with Mesa's llvmpipe.
import { mkdtempSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

export const CHROMIUM_CANDIDATES = ['/usr/bin/chromium', '/usr/bin/chromium-browser', '/usr/bin/google-chrome'];

export function chromiumPath() {
  const found = [process.env.CHROMIUM_PATH, ...CHROMIUM_CANDIDATES].find((p) => p && existsSync(p));
  if (!found) throw new Error(`no Chromium found (tried ${CHROMIUM_CANDIDATES.join(', ')}): apt-get install -y chromium`);
  return found;
}

export const FIREFOX_CANDIDATES = ['/usr/lib/firefox-esr/firefox-esr', '/usr/bin/firefox-esr', '/usr/bin/firefox'];

export function firefoxPath() {
  const found = [process.env.FIREFOX_PATH, ...FIREFOX_CANDIDATES].find((p) => p && existsSync(p));
  if (!found) throw new Error(`no Firefox found (tried ${FIREFOX_CANDIDATES.join(', ')}): apt-get install -y firefox-esr`);
  return found;
}

/** launchBrowser({ browser: 'firefox' }) for Firefox ESR; Chromium by default. */
export async function launchBrowser({ browser: which = 'chrome' } = {}) {
  if (which === 'firefox') return launchFirefox();
  if (which !== 'chrome') throw new RangeError(`launchBrowser: browser must be "chrome" or "firefox", got ${which}`);
  const userDataDir = mkdtempSync(path.join(tmpdir(), 'shading-lab-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: chromiumPath(),
    headless: true,
    userDataDir,
    args: [
      '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
      '--disable-dev-shm-usage', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run', '--disable-quic', '--window-size=900,700',
    ],
  });
  const close = async () => {
    await browser.close();
    rmSync(userDataDir, { recursive: true, force: true });
  };
  return { browser, close };
}

async function launchFirefox() {
  if (!process.env.DISPLAY) throw new Error('Firefox runs headful (headless Firefox has no WebGL here): run it under an X server, e.g. xvfb-run -a (npm test does)');
  const userDataDir = mkdtempSync(path.join(tmpdir(), 'shading-lab-firefox-'));
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: firefoxPath(),
    headless: false,
    userDataDir,
    args: ['--width=900', '--height=700'],
    // No network at run time: no updates, telemetry, safe-browsing lists or first-run pages.
    extraPrefsFirefox: {
      'app.update.enabled': false, 'browser.safebrowsing.malware.enabled': false, 'browser.safebrowsing.phishing.enabled': false,
      'datareporting.policy.dataSubmissionEnabled': false, 'toolkit.telemetry.enabled': false, 'network.captive-portal-service.enabled': false,
      'browser.shell.checkDefaultBrowser': false, 'browser.aboutwelcome.enabled': false,
    },
  });
  const close = async () => {
    await browser.close();
    rmSync(userDataDir, { recursive: true, force: true });
  };
  return { browser, close };
}
