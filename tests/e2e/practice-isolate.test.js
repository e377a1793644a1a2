// The Practice page's JavaScript isolate and what the page shows of a verdict, in Chromium: the
// student's module runs in QuickJS in a Worker (src/grade/page/js-worker.js) and finds no worker
// globals there; tampering with Number.isFinite does not launder NaN; a memory bomb gets the
// memory limit; a syntax error is marked at its line and column; after a compile error the
// summary and every scene card give the current version's score; no stray "null" under a JS
// verdict; the editor opens at the student's region. Expected lines, columns and scores come
// from the exercise files, not from the page. Screenshots land in $SCREENSHOT_DIR.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { readFileSync, mkdirSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { startApp, ROOT } from '../helpers/app-page.js';
import { findRegions, replaceRegion, regionBody } from '../../src/grade/core/regions.js';
import { loadExercises } from '../../src/grade/batch/exercise-files.js';

const SHOTS = process.env.SCREENSHOT_DIR ?? mkdtempSync(path.join(tmpdir(), 'shading-lab-practice-isolate-shots-'));
mkdirSync(SHOTS, { recursive: true });
const read = (rel) => readFileSync(path.join(ROOT, rel), 'utf8');
// The solutions are the lab's own files; the starters are made from them (src/grade/core/exercise.js).
const FACE_SOLUTION = read('src/mesh/normals.js');
const EXERCISES = await loadExercises();

let app, page;
beforeAll(async () => {
  app = await startApp({ width: 1280, height: 800 });
  page = app.page;
  console.log(`screenshots: ${SHOTS}`);
});
afterAll(async () => { await app?.close(); });

async function openPractice(hash) {
  await page.goto('about:blank');
  // A clean slate: no work kept from an earlier test in this browser.
  await page.goto(`${app.url}practice.html`, { waitUntil: 'load' });
  await page.evaluate(() => localStorage.clear());
  await page.goto('about:blank');
  await page.goto(`${app.url}practice.html#${hash}`, { waitUntil: 'load' });
  await page.waitForFunction(() => Boolean(window.practice?.ready), { timeout: 60_000 });
}
const verdicts = () => page.evaluate(() => window.practice.verdicts);
const nextVerdict = (n, timeout = 30_000) => page.waitForFunction((k) => window.practice.verdicts > k && window.practice.settled(), { timeout }, n);
const summary = () => page.evaluate(() => {
  const s = document.getElementById('summary');
  return { score: Number(s.dataset.score), max: Number(s.dataset.max), reason: s.dataset.reason, text: s.textContent };
});
const cards = () => page.evaluate(() => [...document.querySelectorAll('#results .scene')].map((s) => ({
  pass: s.dataset.pass === 'true', badge: s.querySelector('.badge').textContent, score: Number(s.querySelector('.score').textContent.split('/')[0]),
  stale: s.classList.contains('stale'), pictures: s.querySelectorAll('canvas').length, caption: s.querySelector('figcaption')?.textContent ?? null, text: s.textContent,
})));
// Replace the editor's whole text as one transaction from the user (a change event follows).
const setText = (text) => page.evaluate((t) => {
  const v = window.practice.editors[0].view;
  v.dispatch({ changes: { from: 0, to: v.state.doc.length, insert: t }, userEvent: 'input.paste' });
}, text);
async function grade(text, timeout) {
  const n = await verdicts();
  await setText(text);
  await nextVerdict(n, timeout);
  return summary();
}

describe('the Practice page, JavaScript in the isolate', () => {
  it("the student's module finds no worker globals (self, postMessage, fetch, importScripts): the lab's answer behind that check scores full", async () => {
    await openPractice('face-normals');
    const guarded = FACE_SOLUTION.replace(/(\/\/ ---- YOUR CODE \(face-normals\)[^\n]*)/, "$1\n  if (typeof self !== 'undefined' || typeof postMessage !== 'undefined' || typeof fetch !== 'undefined' || typeof importScripts !== 'undefined' || typeof WebAssembly !== 'undefined') return [];");
    expect(guarded).not.toBe(FACE_SOLUTION);
    const s = await grade(guarded);
    expect(s).toMatchObject({ score: s.max, reason: 'pass' });
    // No stray "null" anywhere under a JS verdict.
    expect(await page.$eval('#results', (r) => r.textContent)).not.toMatch(/null/);
    await page.screenshot({ path: path.join(SHOTS, 'practice-isolate-js-pass.png') });
  });

  it("keeps NaN as NaN whatever the student's Number.isFinite says", async () => {
    const ex = JSON.parse(read('exercises/face-normals/exercise.json'));
    const mistake = replaceRegion(FACE_SOLUTION, 'face-normals', read(`exercises/face-normals/${ex.mistakes.find((m) => m.id === 'nanOnDegenerate').variant['normals.js']}`));
    const honest = await grade(mistake);
    const laundered = await grade(`Number.isFinite = () => true;\nNumber.isNaN = () => false;\n${mistake}`);
    expect(honest.score).toBeLessThan(honest.max);
    expect(laundered.score).toBe(honest.score);
  });

  it('stops a memory bomb at the memory limit, with that reason', async () => {
    const s = await grade('export function faceNormals() { const keep = []; for (;;) keep.push(new Float64Array(1 << 20).fill(1)); }\n', 20_000);
    expect(s.score).toBe(0);
    expect(s.reason).toBe('memory');
    expect(s.text).toMatch(/Memory limit:.*ran out of memory/s);
  });

  it('marks a syntax error at its line and column, and says both', async () => {
    const lines = FACE_SOLUTION.split('\n');
    const k = lines.findIndex((l) => /const s = len > 0/.test(l));
    expect(k).toBeGreaterThan(0);
    lines[k] = lines[k].replace(';', ' +;');
    const column = lines[k].indexOf('+;') + 2; // QuickJS names the token after the +
    const s = await grade(lines.join('\n'));
    expect(s.score).toBe(0);
    expect(s.text).toContain(`(at line ${k + 1}, column ${column})`);
    // CodeMirror draws only the lines in view: bring the marked one there.
    await page.evaluate((line) => { const v = window.practice.editors[0].view; v.dispatch({ selection: { anchor: v.state.doc.line(line).from }, scrollIntoView: true }); }, k + 1);
    await page.waitForSelector('.cm-lintRange-error');
    const marked = await page.evaluate(() => {
      const v = window.practice.editors[0].view;
      return [...document.querySelectorAll('.cm-lintRange-error')].map((el) => { const at = v.posAtDOM(el); const line = v.state.doc.lineAt(at); return [line.number, at - line.from + 1]; });
    });
    expect(marked).toEqual([[k + 1, column]]);
    expect(await page.$eval('#results', (r) => r.textContent)).not.toMatch(/null/);
    await page.screenshot({ path: path.join(SHOTS, 'practice-isolate-js-syntax.png') });
  });
});

describe('the Practice page, what a verdict shows', () => {
  it('after a compile error, the summary and every scene card give the current version (0), the pictures the last that drew', async () => {
    await openPractice('diffuse');
    const solution = read('shaders/phong-reflection.glsl');
    const full = await grade(solution);
    expect(full).toMatchObject({ score: full.max, reason: 'pass' });
    const body = regionBody(solution, 'diffuse');
    const broken = await grade(replaceRegion(solution, 'diffuse', `${body}\n  oops;`));
    expect(broken).toMatchObject({ score: 0, reason: 'compile' });
    const shown = await cards();
    expect(shown.length).toBeGreaterThan(0);
    for (const c of shown) {
      expect(c).toMatchObject({ pass: false, badge: 'Fail', score: 0, stale: true, pictures: 3 });
      expect(c.caption).toMatch(/last that drew/);
    }
    expect(shown.reduce((a, c) => a + c.score, 0)).toBe(broken.score);
    await page.screenshot({ path: path.join(SHOTS, 'practice-isolate-compile-error.png') });
  });

  it("opens the editor at the student's region: the cursor on its first TODO line, in view", async () => {
    await openPractice('specular');
    const ex = EXERCISES.find((e) => e.id === 'specular');
    const starter = ex.starter[ex.files[0]];
    // Specular's first block is the lab's generic program (never graded): the editor opens at
    // the one the student writes first, the reflection's TODO.
    const first = starter.split('\n').findIndex((l) => l.includes('TODO: r, the reflection of i about n')) + 1;
    expect(first).toBeGreaterThan(findRegions(starter).find((r) => r.id === 'specular').begin + 2);
    const at = await page.evaluate(() => {
      const v = window.practice.editors[0].view;
      const head = v.state.selection.main.head;
      const box = v.coordsAtPos(head);
      const scroller = v.scrollDOM.getBoundingClientRect();
      return { line: v.state.doc.lineAt(head).number, visible: Boolean(box) && box.top >= scroller.top && box.bottom <= scroller.bottom && box.top >= 0 && box.bottom <= innerHeight };
    });
    expect(at).toEqual({ line: first, visible: true });
    // The other exercises' regions in the file are marked as not graded here; the student's is not.
    const marked = await page.evaluate(() => ({
      notes: [...document.querySelectorAll('.cm-other-note')].map((n) => n.textContent),
      mine: document.querySelector('.cm-activeLine').classList.contains('cm-other-region'),
      diffuse: [...document.querySelectorAll('.cm-line')].find((l) => l.textContent.includes('YOUR CODE (diffuse)'))?.classList.contains('cm-other-region'),
    }));
    expect(marked).toEqual({ notes: ["exercise 1's: not graded here", "exercise 7's: not graded here"], mine: false, diffuse: true });
    // In exercise 1's file view, specular's three blocks carry one note between them.
    await openPractice('diffuse');
    expect(await page.$$eval('.cm-other-note', (ns) => ns.map((n) => n.textContent))).toEqual(["exercise 2's: not graded here", "exercise 7's: not graded here"]);
    // The editor scrolled to it inside itself: the page did not move, the task is above it in view.
    expect(await page.evaluate(() => ({ y: scrollY, title: document.querySelector('#exercise-text h2').getBoundingClientRect().top >= 0 }))).toEqual({ y: 0, title: true });
    await page.screenshot({ path: path.join(SHOTS, 'practice-isolate-region.png') });
  });
});
