// npm run bench -- practice [--edits=N]
// The Practice page's keystroke -> verdict latency, in Chromium (Debian's, through
// tests/helpers/app-page.js: the Vite dev server and puppeteer-core), for a GLSL exercise
// (diffuse: its scenes drawn by the GPU worker and compared with the reference). The lab's
// solution is pasted, then N single keystrokes alternate one digit of max(costheta, 0.0) between
// 0 and 5 (a wrong answer, then the right one again), each waited for until its verdict is on
// screen. The page measures each (window.practice.lastLatencyMs: from the text's change to the
// verdict drawn), so the figure leaves out the DevTools round trips.
// Goal: at most 300 ms from the keystroke to the verdict on screen, by the median over the edits;
// that includes the page's wait for a pause in the typing (window.practice.debounceMs, owned by
// src/practice/practice.js), shown apart.
import os from 'node:os';
import path from 'node:path';
import { readFileSync } from 'node:fs';
import { startApp, ROOT } from '../tests/helpers/app-page.js';
import { writeResult, table } from './lib.mjs';

const GOAL_MS = 300; // keystroke -> verdict, the debounce included
const arg = process.argv.find((a) => a.startsWith('--edits='));
const EDITS = arg ? Number(arg.slice(8)) : process.argv.includes('--quick') ? 5 : 21;
if (!(Number.isInteger(EDITS) && EDITS >= 1)) throw new Error(`--edits must be a positive integer, got ${arg}`);
const out = (s) => process.stdout.write(`${s}\n`);
const SOLUTION = readFileSync(path.join(ROOT, 'shaders', 'phong-reflection.glsl'), 'utf8'); // the lab's file is the solution
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2; };

const app = await startApp({ width: 1280, height: 800 });
const { page } = app;
try {
  await page.goto(`${app.url}practice.html#diffuse`, { waitUntil: 'load' });
  await page.waitForFunction(() => Boolean(window.practice?.ready), { timeout: 60_000 });
  const version = await app.browser.version();
  const DEBOUNCE_MS = await page.evaluate(() => window.practice.debounceMs);
  const verdicts = () => page.evaluate(() => window.practice.verdicts);
  const next = (n) => page.waitForFunction((k) => window.practice.verdicts > k && window.practice.settled(), { timeout: 60_000 }, n);
  const summary = () => page.evaluate(() => document.getElementById('summary').dataset.reason);
  // The solution, as one transaction (a paste), graded.
  let n = await verdicts();
  await page.evaluate((t) => { const v = window.practice.editors[0].view; v.dispatch({ changes: { from: 0, to: v.state.doc.length, insert: t } }); }, SOLUTION);
  await next(n);
  if (await summary() !== 'pass') throw new Error(`the solution did not pass: ${await summary()}`);
  const at = SOLUTION.indexOf('max(costheta, 0.0)') + 'max(costheta, 0.'.length; // the last 0
  if (at < 'max(costheta, 0.'.length) throw new Error('max(costheta, 0.0) is not in the solution');
  const rows = [], latencies = [];
  for (let k = 0; k < EDITS; k++) {
    const key = k % 2 ? '0' : '5';
    await page.evaluate((p) => { const v = window.practice.editors[0].view; v.focus(); v.dispatch({ selection: { anchor: p, head: p + 1 } }); }, at);
    n = await verdicts();
    await page.keyboard.type(key);
    await next(n);
    const [ms, reason] = await page.evaluate(() => [window.practice.lastLatencyMs, document.getElementById('summary').dataset.reason]);
    if ((reason === 'pass') !== (key === '0')) throw new Error(`edit ${k + 1} (max(costheta, 0.${key})): verdict ${reason}, expected ${key === '0' ? 'pass' : 'a failing one'}`);
    latencies.push(ms);
  }
  const m = median(latencies);
  const after = m - DEBOUNCE_MS;
  const met = m <= GOAL_MS;
  rows.push({
    exercise: 'diffuse (GLSL)', edits: EDITS,
    'median ms': m.toFixed(0), 'min ms': Math.min(...latencies).toFixed(0), 'max ms': Math.max(...latencies).toFixed(0),
    [`after the ${DEBOUNCE_MS} ms debounce (median)`]: `${after.toFixed(0)} ms`, goal: `<= ${GOAL_MS} ms in all`, met: met ? 'yes' : 'NO',
  });
  out(`${version}; machine: ${os.cpus().length} cores, load average ${os.loadavg().map((x) => x.toFixed(2)).join(' ')}`);
  out(`keystroke -> verdict, each: ${latencies.map((x) => x.toFixed(0)).join(', ')} ms`);
  out(`\n${table(rows, Object.keys(rows[0]))}`);
  const file = writeResult('practice', { browser: version, loadAverage: os.loadavg(), debounceMs: DEBOUNCE_MS, goalMs: GOAL_MS, latencies, medianMs: m });
  out(`results: ${path.relative(ROOT, file)}`);
  process.exitCode = met ? 0 : 1;
} finally {
  await app.close();
}
