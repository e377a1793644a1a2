// The Practice page (practice.html) as a student uses it, in Chromium: paste the lab's solution
// and score full; type a known mistake and see it named, fix it and see it pass; a compile
// error marked at the student's own line while the last picture that drew stays; a 10^7-
// iteration loop stopped with a time-limit verdict while the page goes on answering clicks;
// work that survives a reload and a reset that asks first; the downloaded submission graded by
// `npm run grade` to the score the page showed; the JS exercises run in a worker; an axe-core
// scan. The expected texts, lines and scores come from the exercise files and the batch grader,
// not from the page. Each test starts from a fresh page at 1280×800 with nothing stored (see
// beforeEach), so one failure never fails the next. How long a verdict takes is not asserted
// here: `npm run bench -- practice` times it. Screenshots (1280×800, 390×844) land in
// $SCREENSHOT_DIR (default: a temporary folder, printed).
import { describe, it, expect, beforeAll, afterAll, beforeEach } from 'vitest';
import { readFileSync, mkdirSync, mkdtempSync, existsSync, readdirSync, rmSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { startApp, ROOT } from '../helpers/app-page.js';
import { loadExercises } from '../../src/grade/batch/exercise-files.js';

const SHOTS = process.env.SCREENSHOT_DIR ?? mkdtempSync(path.join(tmpdir(), 'shading-lab-practice-shots-'));
mkdirSync(SHOTS, { recursive: true });
const DOWNLOADS = mkdtempSync(path.join(tmpdir(), 'shading-lab-practice-downloads-'));
const read = (rel) => readFileSync(path.join(ROOT, rel), 'utf8');
// The solutions are the lab's own files; the starters are made from them (src/grade/core/exercise.js).
const DIFFUSE_SOLUTION = read('shaders/phong-reflection.glsl');
const DIFFUSE_STARTER = (await loadExercises()).find((e) => e.id === 'diffuse').starter['phong-reflection.glsl'];

let app, page, cdp;

beforeAll(async () => {
  app = await startApp({ width: 1280, height: 800 });
  page = app.page;
  cdp = await page.createCDPSession();
  await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: DOWNLOADS });
  console.log(`screenshots: ${SHOTS}`);
});

// A known state for every test: the desktop viewport, no stored work (the page keeps each
// exercise's text in localStorage), and the first exercise freshly loaded with its starter.
beforeEach(async () => {
  await page.goto('about:blank');
  await page.setViewport({ width: 1280, height: 800 });
  await cdp.send('Storage.clearDataForOrigin', { origin: new URL(app.url).origin, storageTypes: 'all' });
  await openPractice('diffuse');
  expect(await editorText()).toBe(DIFFUSE_STARTER);
});

afterAll(async () => {
  await app?.close();
});

// A real load (a hash change alone would not reload the page), then its first verdict.
async function openPractice(hash) {
  await page.goto('about:blank');
  await page.goto(`${app.url}practice.html#${hash}`, { waitUntil: 'load' });
  await page.waitForFunction(() => Boolean(window.practice?.ready), { timeout: 60_000 });
}

const verdicts = () => page.evaluate(() => window.practice.verdicts);
// The next verdict, for the text now in the editor.
const nextVerdict = (n, timeout = 30_000) => page.waitForFunction((k) => window.practice.verdicts > k && window.practice.settled(), { timeout }, n);
const summary = () => page.evaluate(() => {
  const s = document.getElementById('summary');
  return { score: Number(s.dataset.score), max: Number(s.dataset.max), reason: s.dataset.reason, text: s.textContent };
});
const scenes = () => page.evaluate(() => [...document.querySelectorAll('#results .scene')].map((s) => ({ pass: s.dataset.pass === 'true', mistake: s.dataset.mistake ?? null, stale: s.classList.contains('stale'), text: s.textContent })));
const editorText = () => page.evaluate(() => window.practice.editors[0].view.state.doc.toString());

// Replace the editor's text as a paste does (select all, then a paste event with the text).
async function paste(text) {
  await page.click('.cm-scroller'); // the middle of the editor's visible part
  await page.keyboard.down('Control');
  await page.keyboard.press('KeyA');
  await page.keyboard.up('Control');
  await page.evaluate((t) => {
    const dt = new DataTransfer();
    dt.setData('text/plain', t);
    document.querySelector('.cm-content').dispatchEvent(new ClipboardEvent('paste', { clipboardData: dt, bubbles: true, cancelable: true }));
  }, text);
}

// The lab's solution in the editor, graded: the start of the tests that edit it.
async function pasteSolution(text = DIFFUSE_SOLUTION) {
  const n = await verdicts();
  await paste(text);
  await nextVerdict(n);
  expect(await summary()).toMatchObject({ score: 10, reason: 'pass' });
}

// The known mistake typed into the solution (max(costheta, 0.0) -> costheta), graded.
async function typeNoMax() {
  const n = await verdicts();
  await select('max(costheta, 0.0)');
  await page.keyboard.type('costheta');
  await nextVerdict(n);
}

// Select the first (or last) occurrence of `what` in the editor (the selection only; the typing is the keyboard's).
async function select(what, { after = false, last = false } = {}) {
  const found = await page.evaluate((w, end, fromEnd) => {
    const v = window.practice.editors[0].view;
    const text = v.state.doc.toString();
    const at = fromEnd ? text.lastIndexOf(w) : text.indexOf(w);
    if (at < 0) return false;
    v.focus();
    v.dispatch({ selection: end ? { anchor: at + w.length } : { anchor: at, head: at + w.length }, scrollIntoView: true });
    return true;
  }, what, after, last);
  expect(found, `"${what}" is in the editor`).toBe(true);
}

// The pixels of scene k's picture `which` (0 yours, 1 reference, 2 difference).
const pixels = (k, which = 0) => page.evaluate((s, w) => {
  const c = document.querySelectorAll(`#results .scene[data-scene="${s}"] canvas`)[w];
  return Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data);
}, k, which);

describe('Practice page', () => {
  it('starts on the first exercise in lecture order with its text, and the lab\'s solution scores full on every scene', async () => {
    const list = await page.$$eval('#exercise-nav a', (as) => as.map((a) => a.dataset.id));
    const order = readdirSync(path.join(ROOT, 'exercises')).map((id) => [id, JSON.parse(read(`exercises/${id}/exercise.json`)).order]).sort((a, b) => a[1] - b[1]).map((x) => x[0]);
    expect(list).toEqual(order);
    const ex = JSON.parse(read('exercises/diffuse/exercise.json'));
    const text = await page.$eval('#exercise-text', (s) => s.textContent);
    expect(text).toContain(ex.title);
    expect(text).toContain(ex.lecture);
    expect(text).toContain(ex.task);
    expect(await editorText()).toBe(DIFFUSE_STARTER);
    // The starter does not pass.
    expect((await summary()).score).toBeLessThan(10);

    const n = await verdicts();
    await paste(DIFFUSE_SOLUTION);
    await nextVerdict(n);
    expect(await editorText()).toBe(DIFFUSE_SOLUTION);
    expect(await summary()).toMatchObject({ score: 10, max: 10, reason: 'pass' });
    const s = await scenes();
    expect(s.map((x) => x.pass)).toEqual(ex.scenes.map(() => true));
    // The picture is the reference's, pixel for pixel within the tolerance, and not blank.
    const [mine, ref] = [await pixels(0, 0), await pixels(0, 1)];
    let maxDelta = 0, lit = 0;
    for (let k = 0; k < mine.length; k += 4) {
      maxDelta = Math.max(maxDelta, Math.abs(mine[k] - ref[k]), Math.abs(mine[k + 1] - ref[k + 1]), Math.abs(mine[k + 2] - ref[k + 2]));
      if (mine[k] > 100) lit++;
    }
    expect(maxDelta).toBeLessThanOrEqual(ex.tolerance.pixel);
    expect(lit).toBeGreaterThan(100);
    await page.screenshot({ path: path.join(SHOTS, 'practice-1280-solution.png') });
  });

  it('typing a known mistake (max(costheta, 0.0) -> costheta) turns the verdict red and names it; fixing it turns it green', async () => {
    await pasteSolution();
    await typeNoMax();
    const latency = await page.evaluate(() => window.practice.lastLatencyMs);
    console.log(`keystroke to verdict (mistake): ${latency.toFixed(0)} ms (the page's debounce included; timed by npm run bench -- practice)`);
    const bad = await summary();
    expect(bad.reason).toBe('mistake');
    expect(bad.score).toBeLessThan(10);
    const s = await scenes();
    expect(s.every((x) => !x.pass)).toBe(true);
    expect(s.every((x) => x.mistake === 'noMax')).toBe(true);
    expect(s[0].text).toContain('Looks like a known mistake: no max(cos θ, 0).');
    expect(s[0].text).toContain('Diffuse Reflection ("Why use max(cos θ, 0)?")');
    expect(await page.$eval('#results .scene.fail .badge', (b) => getComputedStyle(b).backgroundColor)).toBe('rgb(168, 50, 50)');
    await page.screenshot({ path: path.join(SHOTS, 'practice-1280-mistake.png') });

    const n = await verdicts();
    // The last: the lab's file has the noMax pitfall's own `costheta;` line above the student's.
    await select('costheta;', { last: true });
    await page.keyboard.type('max(costheta, 0.0);');
    await nextVerdict(n);
    expect(await summary()).toMatchObject({ score: 10, reason: 'pass' });
    expect((await scenes()).every((x) => x.pass)).toBe(true);
  });

  it('a compile error shows inline at the student\'s own line, while the last picture that drew stays on screen', async () => {
    await pasteSolution();
    const before = await pixels(0, 0);
    const n = await verdicts();
    await select('max(costheta, 0.0)', { after: true });
    await page.keyboard.type(' + oops');
    await nextVerdict(n);
    // The line is counted in the text the test typed into, not taken from the page.
    const line = (await editorText()).split('\n').findIndex((l) => l.includes('oops')) + 1;
    expect(line).toBe(DIFFUSE_SOLUTION.split('\n').findIndex((l) => l.includes('max(costheta, 0.0);')) + 1);
    const s = await summary();
    expect(s.reason).toBe('compile');
    expect(s.score).toBe(0);
    expect(s.text).toContain(`phong-reflection.glsl:${line}: error: 'oops' : undeclared identifier`);
    await page.waitForSelector('.cm-lintRange-error');
    console.log(`the compile error as the page shows it: ${s.text}`);
    const marked = await page.evaluate(() => {
      const v = window.practice.editors[0].view;
      return [...document.querySelectorAll('.cm-lintRange-error')].map((el) => v.state.doc.lineAt(v.posAtDOM(el)).number);
    });
    expect(marked).toEqual([line]);
    expect(await page.$$eval('.cm-lint-marker-error', (m) => m.length)).toBe(1);
    // The pictures of the last version that drew are still there, marked as such.
    expect(await pixels(0, 0)).toEqual(before);
    expect((await scenes()).every((x) => x.stale)).toBe(true);
    expect(s.text).toContain('your last version that drew (10 / 10)');
    await page.hover('.cm-lintRange-error');
    await page.waitForSelector('.cm-tooltip-hover .cm-diagnostic', { timeout: 5000 }).catch(() => null);
    await page.screenshot({ path: path.join(SHOTS, 'practice-1280-compile-error.png') });
  });

  it('a constant loop of 10^7 iterations gets a time-limit verdict; meanwhile the page answers a click on another exercise, and the next version draws', async () => {
    // The solution, then the loop where the diffuse scenes' program runs it (SPECULAR is 0 there).
    await pasteSolution();
    await select('return Ra + Rd;\n#endif');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.type('for (int q = 0; q < 10000000; q++) { Ra.x += sin(float(q) + Ra.y) * 1e-9; } ');
    const loopText = await editorText();
    // Let the debounce send it: the worker is drawing it now.
    await page.waitForFunction(() => window.practice.busy, { timeout: 5000, polling: 5 });
    // From now on the loop runs (for seconds): the page's timers keep firing and a click is
    // handled while it does. Counted, not timed: ticks and a click seen while the worker is
    // still busy with the loop (a loop on the page's thread would let none through).
    await page.evaluate(() => {
      window.ticks = { total: 0, whileBusy: 0 };
      window.tickTimer = setInterval(() => { window.ticks.total++; if (window.practice.busy) window.ticks.whileBusy++; }, 16);
    });
    await page.click('#exercise-nav a[data-id="specular"]');
    const pick = await page.evaluate(() => ({ ...window.practice.lastPick, busy: window.practice.busy, title: document.getElementById('exercise-title').textContent }));
    console.log(`click on another exercise while the loop ran: waited ${pick.waitedMs.toFixed(1)} ms, took ${pick.tookMs.toFixed(1)} ms`);
    expect(pick.id).toBe('specular');
    expect(pick.title).toBe(JSON.parse(read('exercises/specular/exercise.json')).title);
    expect(pick.busy, 'the loop is still being drawn when the click has been handled').toBe(true);
    await page.waitForFunction(() => window.ticks.whileBusy >= 3, { timeout: 20_000 });
    // Back to the loop (kept in this browser): it is graded again and stopped.
    const t0 = Date.now();
    await page.click('#exercise-nav a[data-id="diffuse"]');
    expect(await editorText()).toBe(loopText);
    await page.waitForFunction(() => document.getElementById('summary')?.dataset.reason === 'timeout', { timeout: 20_000 });
    const verdictMs = Date.now() - t0;
    const s = await summary();
    console.log(`10^7-iteration loop: time-limit verdict ${verdictMs} ms after the click; ${s.text.split('\n')[0]}`);
    expect(s.score).toBe(0);
    expect(s.text).toMatch(/Time limit:/);
    expect(s.text).toMatch(/would take about \d+(\.\d)? s/);
    const ticks = await page.evaluate(() => { clearInterval(window.tickTimer); return window.ticks; });
    console.log(`the page's 16 ms timer meanwhile: ${ticks.total} ticks, ${ticks.whileBusy} while the loop was drawn`);
    // The loop did not leave the GPU stuck: the fixed version draws and passes.
    const n = await verdicts();
    await paste(DIFFUSE_SOLUTION);
    const t1 = Date.now();
    await nextVerdict(n, 30_000);
    console.log(`the next version's verdict: ${Date.now() - t1} ms`);
    expect(await summary()).toMatchObject({ score: 10, reason: 'pass' });
  });

  it('keeps the work through a reload, and resets to the starter only when asked twice', async () => {
    const progress = () => page.$eval('#exercise-nav a[data-id="diffuse"] .progress', (s) => s.textContent);
    // Opened, its starter untouched: no score in the list yet (not "0/10").
    expect(await progress()).toBe('');
    await pasteSolution();
    expect(await progress()).toBe(' ✓ 10/10');
    await typeNoMax();
    const typed = await editorText();
    expect(typed).not.toBe(DIFFUSE_SOLUTION);
    const score = (await summary()).score;
    await page.reload({ waitUntil: 'load' });
    await page.waitForFunction(() => Boolean(window.practice?.ready), { timeout: 60_000 });
    expect(await editorText()).toBe(typed);
    // The list shows each exercise's last score, kept through the reload.
    expect(await progress()).toBe(` ${score}/10`);
    expect((await scenes()).every((x) => x.mistake === 'noMax')).toBe(true);
    // Reset asks first: "Keep my work" keeps it.
    await page.click('#reset');
    await page.waitForSelector('#reset-dialog[open]');
    await page.click('#reset-dialog button[value="keep"]');
    await page.waitForSelector('#reset-dialog:not([open])');
    expect(await editorText()).toBe(typed);
    // "Reset" resets.
    const m = await verdicts();
    await page.click('#reset');
    await page.waitForSelector('#reset-dialog[open]');
    await page.click('#reset-confirm');
    await nextVerdict(m);
    expect(await editorText()).toBe(DIFFUSE_STARTER);
    await page.reload({ waitUntil: 'load' });
    await page.waitForFunction(() => Boolean(window.practice?.ready), { timeout: 60_000 });
    expect(await editorText()).toBe(DIFFUSE_STARTER);
  });

  it('the downloaded submission, graded by `npm run grade`, gets the score the page showed', async () => {
    await pasteSolution();
    await typeNoMax();
    const file = path.join(DOWNLOADS, 'diffuse-submission.json');
    rmSync(file, { force: true });
    await page.click('#download');
    for (let k = 0; k < 100 && !existsSync(file); k++) await new Promise((r) => setTimeout(r, 100));
    expect(existsSync(file)).toBe(true);
    const doc = JSON.parse(readFileSync(file, 'utf8'));
    expect(Object.keys(doc.files)).toEqual(['phong-reflection.glsl']);
    expect(doc.files['phong-reflection.glsl']).toContain('m.kd * Id * costheta;');
    const shown = doc.page.score;
    // noMax gains the lit side and breaks the side turned away: 0, no more than the untouched
    // starter (docs/exercises.md, The grading rule); the batch must say the same, naming it.
    expect(shown).toBe(0);
    const out = mkdtempSync(path.join(tmpdir(), 'shading-lab-practice-grades-'));
    const r = spawnSync(process.execPath, [path.join(ROOT, 'scripts', 'grade.mjs'), '--exercise', 'diffuse', file, '--out', out], { cwd: ROOT, encoding: 'utf8', timeout: 120_000 });
    expect(r.status, r.stderr).toBe(0);
    const results = JSON.parse(readFileSync(path.join(out, 'results.json'), 'utf8'));
    console.log(`page: ${shown}/10, npm run grade: ${results.score}/10`);
    expect(results.score).toBe(shown);
    expect(results.tests.every((t) => /no max\(cos θ, 0\)/.test(t.output))).toBe(true);
  });

  it('a JS exercise runs in a worker: the solution scores full, a known mistake is named, an endless loop gets a time limit', async () => {
    await openPractice('face-normals');
    let n = await verdicts();
    await paste(read('src/mesh/normals.js'));
    await nextVerdict(n);
    expect(await summary()).toMatchObject({ score: 10, reason: 'pass' });
    n = await verdicts();
    await select('const s = len > 0 ? 1 / len : 0;');
    await page.keyboard.type('const s = 1;');
    await nextVerdict(n);
    expect((await summary()).score).toBeLessThan(10);
    expect((await scenes()).some((x) => x.mistake === 'notNormalized')).toBe(true);
    await page.screenshot({ path: path.join(SHOTS, 'practice-1280-js.png') });
    n = await verdicts();
    await paste('export function faceNormals(positions, cells) { for (;;) {} }\n');
    await nextVerdict(n, 15_000);
    const s = await summary();
    console.log(`an endless JS loop: ${s.text}`);
    expect(s.reason).toBe('timeout');
    expect(s.text).toMatch(/did not finish within 2 s/);
    // A module that reaches for the network or the page finds nothing there.
    n = await verdicts();
    await paste('export function faceNormals(positions, cells) { fetch("/"); return new Float32Array(cells.length); }\n');
    await nextVerdict(n, 15_000);
    expect((await scenes())[0].text).toMatch(/'fetch' is not defined \(at line 1, column \d+\)/);
    await page.waitForSelector('.cm-lintRange-error');
  });

  it('a hostile shader gets its own clear verdict, as the batch gives it: NaN, infinity, discard, no main, #extension, #include out of the lab, a name the lab uses, 100 KB', async () => {
    await openPractice('phong');
    const solution = read('shaders/phong.frag');
    const colour = (expr) => solution.replace(/gl_FragColor = [^;]*;/, `gl_FragColor = ${expr};`);
    // [what, file text, the reason and the message the batch's hostile-submission test expects]
    const CASES = [
      ['NaN', colour('vec4(vec3(sqrt(-1.0 - abs(R.x))), 1.0)'), 'non-finite', /NaN or infinite/],
      ['infinity', colour('vec4(vec3(1.0 / (R.x - R.x)), 1.0)'), 'non-finite', /NaN or infinite/],
      ['discard everywhere', solution.replace(/gl_FragColor = [^;]*;/, 'if (v_position.z < 1e9) discard; gl_FragColor = vec4(1.0);'), 'differs', /leaves 100% of the surface undrawn/],
      ['a bare discard', solution.replace(/gl_FragColor = [^;]*;/g, 'discard;'), 'rejected', /never writes gl_FragColor/],
      ['no main', solution.replace('void main()', 'void notMain()'), 'rejected', /there is no void main\(\)/],
      ['#extension', `#extension GL_OES_standard_derivatives : enable\n${solution}`, 'rejected', /phong\.frag:1: #extension is not allowed/],
      ['#include out of the lab', `#include "../../../etc/passwd"\n${solution}`, 'compile', /no such shader file/],
      ['a name the lab uses', `${solution}\nuniform float u_material;\n`, 'compile', /redefinition|already|redeclar|overloaded|function|differ|mismatch|does not link/i],
      ['100 KB', `${solution}\n${'// padding\n'.repeat(10_000)}`, 'rejected', /phong\.frag is [\d,]+ bytes; a shader file may have at most 65,536/],
    ];
    const seen = [];
    for (const [what, text, reason, message] of CASES) {
      const n = await verdicts();
      await paste(text);
      await nextVerdict(n);
      const s = await summary();
      const cards = await scenes();
      seen.push(`${what}: ${reason} — ${(s.text + cards.map((c) => c.text).join(' ')).slice(0, 160).replace(/\s+/g, ' ')}`);
      expect(s.reason, what).toBe(reason);
      expect(s.score, what).toBe(0);
      expect(`${s.text} ${cards.map((c) => c.text).join(' ')}`, what).toMatch(message);
    }
    console.log(`hostile shaders in the page:\n${seen.join('\n')}`);
    // A #extension line is marked in the editor where it is.
    const n = await verdicts();
    await paste(CASES[5][1]);
    await nextVerdict(n);
    expect(await page.evaluate(() => {
      const v = window.practice.editors[0].view;
      return [...document.querySelectorAll('.cm-lintRange-error')].map((el) => v.state.doc.lineAt(v.posAtDOM(el)).number);
    })).toEqual([1]);
  });

  it('passes an axe-core scan with no serious or critical violation (an exercise graded, a compile error, the reset dialog)', async () => {
    await page.setBypassCSP(true); // axe-core's source is injected as an inline script
    await openPractice('diffuse');
    await page.addScriptTag({ content: read('node_modules/axe-core/axe.min.js') });
    const scan = () => page.evaluate(async () => {
      const r = await window.axe.run(document, { resultTypes: ['violations'] });
      return r.violations.map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.length, help: v.help, target: v.nodes[0]?.target?.join(' ') }));
    });
    const results = [...(await scan())];
    const n = await verdicts();
    await select('vec3 Ra = m.ka * Ia;', { after: true });
    await page.keyboard.type(' oops');
    await nextVerdict(n);
    results.push(...(await scan()));
    await page.click('#reset');
    await page.waitForSelector('#reset-dialog[open]');
    results.push(...(await scan()));
    await page.keyboard.press('Escape');
    console.log(`axe violations (any impact): ${JSON.stringify(results)}`);
    expect(results.filter((v) => v.impact === 'serious' || v.impact === 'critical')).toEqual([]);
  });

  it('on a 390×844 phone: one column, nothing wider than the screen, the verdict and pictures below the editor', async () => {
    await page.setViewport({ width: 390, height: 844, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
    await openPractice('specular');
    const box = await page.evaluate(() => {
      const r = (id) => { const b = document.getElementById(id).getBoundingClientRect(); return { top: b.top, bottom: b.bottom, left: b.left, right: b.right }; };
      return { scroll: document.documentElement.scrollWidth, vw: innerWidth, editor: r('editors'), results: r('results'), nav: r('exercise-nav') };
    });
    expect(box.scroll).toBeLessThanOrEqual(box.vw);
    expect(box.results.top).toBeGreaterThanOrEqual(box.editor.bottom);
    // The editor scrolls inside itself: the verdict starts less than a screen below its top
    // (once it was 1,600 px below the line being written).
    expect(box.results.top - box.editor.top).toBeLessThan(844);
    expect(box.nav.bottom).toBeLessThanOrEqual(box.editor.top);
    await page.screenshot({ path: path.join(SHOTS, 'practice-390-top.png') });
    await page.evaluate(() => document.getElementById('results').scrollIntoView());
    await page.screenshot({ path: path.join(SHOTS, 'practice-390-results.png') });
    // The list scrolls sideways; a tap picks an exercise.
    await page.tap('#exercise-nav a[data-id="gouraud"]');
    expect(await page.$eval('#exercise-title', (h) => h.textContent)).toBe(JSON.parse(read('exercises/gouraud/exercise.json')).title);
    // Opened from a link, the strip shows the current exercise, wherever it is in the list.
    await openPractice('spot');
    const strip = await page.evaluate(() => {
      const list = document.querySelector('.exercise-list').getBoundingClientRect();
      const cur = document.querySelector('a[aria-current="page"]').getBoundingClientRect();
      return { id: document.querySelector('a[aria-current="page"]').dataset.id, inside: cur.left >= list.left && cur.left < list.right - 40 };
    });
    expect(strip).toEqual({ id: 'spot', inside: true });
  });
});
