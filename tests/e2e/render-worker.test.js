// The page's GPU worker (src/grade/page/render-worker.js, through render-client.js) in Chromium,
// given a student's raw files as the Practice page now passes them: the text an editor writes
// draws what the plain file draws, and what must not reach WebGL is refused in the worker with
// the batch's own reason and line.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { startApp } from '../helpers/app-page.js';
import { file, solution, scenes, ANCHOR, at } from '../helpers/diffuse-job.js';


let app;
beforeAll(async () => {
  app = await startApp();
  await app.page.goto(`${app.url}practice.html`, { waitUntil: 'load' });
  // The client as the page's own module (an import() in the test's code would be the test
  // runner's; the page's policy allows no inline script).
  await app.page.addScriptTag({ type: 'module', url: `${app.url}tests/e2e/render-worker-page.js` });
  await app.page.waitForFunction(() => Boolean(window.testRenderClient));
}, 120_000);
afterAll(async () => { await app?.close(); });

// Each of `variants` (name -> file text) drawn in the page's worker: { name: { same } | { error } }.
const drawInPage = (variants) => app.page.evaluate(async (files, scenesIn, plain, name) => {
  const gpu = window.testRenderClient({ limitMs: 10_000 });
  try {
    const ref = await gpu.render({ files: { [name]: plain }, scenes: scenesIn });
    if (ref.error) return { ref: ref.error };
    const out = {};
    for (const [k, text] of Object.entries(files)) {
      const r = await gpu.render({ files: { [name]: text }, scenes: scenesIn });
      out[k] = r.error ? { error: r.error } : { same: r.images.every((img, s) => img.data.every((v, p) => v === ref.images[s].data[p])) };
    }
    return out;
  } finally { gpu.close(); }
}, variants, scenes, solution, file);

describe("the page's GPU worker takes the student's raw files", () => {
  it('draws a BOM, CRLF and comments holding any characters as the plain file', async () => {
    const r = await drawInPage({
      bom: `\uFEFF${solution}`,
      crlf: solution.replace(/\n/g, '\r\n'),
      apostrophe: at(`${ANCHOR}\n  if (costheta > 2.0) {// the light's in front\n    costheta = 2.0;\n  }`),
      nonAscii: at(`// θ — “cos θ” ≥ 0 ✓ 漢字 😀 ' " \\ @ $ \`\n  ${ANCHOR}`),
    });
    expect(r.ref).toBeUndefined();
    for (const [k, v] of Object.entries(r)) expect(v, k).toEqual({ same: true });
  }, 120_000);

  it('refuses what must not reach WebGL, with its line', async () => {
    const line = (text, what) => text.split('\n').findIndex((l) => l.includes(what)) + 1;
    const cases = {
      formFeed: [`#\fextension GL_OES_standard_derivatives : enable\n${solution}`, /#extension is not allowed/, '#\f'],
      continued: [at(`${ANCHOR}\n#ext\\\nension GL_OES_standard_derivatives : enable`), /#extension is not allowed/, '#ext\\'],
      version: [`#version 100\n${solution}`, /#version is not allowed/, '#version'],
      whileTrue: [at(`${ANCHOR} while (true) { costheta += 0.0001; }`), /while loop is not allowed/, 'while'],
      bomb: [`/*x${'/*x'.repeat(21_000)}`, /never closed/, '/*x'],
    };
    const r = await drawInPage(Object.fromEntries(Object.entries(cases).map(([k, [text]]) => [k, text])));
    for (const [k, [text, reason, where]] of Object.entries(cases)) {
      expect(r[k].error, k).toMatchObject({ kind: 'rejected', file, line: line(text, where) });
      expect(r[k].error.message, k).toMatch(reason);
    }
  }, 120_000);
});
