// report.html as an instructor reads it: it opens with the class (per exercise the score
// distribution, how many made each named mistake with the mistake's picture, how many did not
// compile or ran out of time), read back by an HTML parser from a small batch whose counts are
// known; nothing from a submission reaches the page as markup; and submissions whose names slug
// alike keep their own anchors, pictures and results files. grades.csv keeps its form.
import { describe, it, expect, beforeAll } from 'vitest';
import { mkdtempSync, readFileSync, existsSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { parse } from 'parse5';
import { writeOutputs } from '../../../src/grade/batch/report.js';

const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-report-'));

const picture = (r, g, b) => ({ width: 2, height: 2, data: new Uint8Array([r, g, b, 255, r, g, b, 255, r, g, b, 255, r, g, b, 255]), coverage: new Uint8Array(4).fill(1) });
const REF = picture(200, 200, 200);
const GLSL = {
  id: 'specular', title: 'The specular term', kind: 'glsl', tolerance: { pixel: 3, interior: 0.005, silhouette: 0.05 },
  scenes: [{ name: 'in front' }, { name: 'behind' }],
  mistakes: [{ id: 'noGuard', name: 'no guard' }, { id: 'reflectSign', name: 'r the wrong way' }, { id: 'neverMade', name: 'never made' }],
};
const JS = { id: 'face-normals', title: 'Face normals', kind: 'js', cases: [{ name: 'a' }], mistakes: [{ id: 'notNormalized', name: 'not normalized' }] };
const exercises = [GLSL, JS];
// neverMade does not show on the first scene (its picture there is the reference's).
const references = new Map([['specular', {
  mistakes: [{ id: 'noGuard', images: [picture(10, 0, 0), picture(20, 0, 0)] }, { id: 'reflectSign', images: [picture(0, 30, 0), picture(0, 40, 0)] }, { id: 'neverMade', images: [REF, picture(0, 0, 50)] }],
  invisible: [['neverMade'], []],
}]]);

const passed = { pass: true, score: 1, reason: null, diagnosis: null, message: 'as the reference' };
const failed = (reason, message, diagnosis = null, score = 0) => ({ pass: false, score, reason, diagnosis, message });
const test = (name, verdict, max) => ({ name, score: Math.round(verdict.score * max * 100) / 100, max, pass: verdict.pass, verdict, image: verdict.reason === 'compile' ? undefined : picture(90, 90, 90), reference: REF });
function sub(name, glslVerdicts, jsVerdict) {
  const tests = glslVerdicts.map((v, k) => test(GLSL.scenes[k].name, v, 5));
  const exs = [{ id: 'specular', title: GLSL.title, kind: 'glsl', score: tests.reduce((a, t) => a + t.score, 0), max: 10, tests }];
  if (jsVerdict) { const t = { ...test('a', jsVerdict, 10), image: undefined, reference: undefined }; exs.push({ id: 'face-normals', title: JS.title, kind: 'js', score: t.score, max: 10, tests: [t] }); }
  return { name, path: `/nowhere/${name}`, exercises: exs };
}
const noGuard = { id: 'noGuard', name: 'no guard' };
const reflectSign = { id: 'reflectSign', name: 'r the wrong way' };
const notNormalized = { id: 'notNormalized', name: 'not normalized' };
const HOSTILE = '<img src=x onerror=alert(1)>"\'&';
// Specular scores: 10, 10, 5 (noGuard on "behind"), 2.5 (noGuard twice), 0 (compile), 0 (timeout),
// 0.5 (reflectSign on "in front" only), 0 (hostile name: rejected); face-normals only for three.
const graded = [
  sub('Ann.Lee', [passed, passed], { ...passed }),
  sub('ann-lee', [passed, passed], failed('mistake', 'Looks like a known mistake: not normalized', notNormalized, 0.4)),
  sub('carol', [passed, failed('mistake', `Looks like a known mistake: no guard ${HOSTILE}`, noGuard)]),
  sub('dan', [failed('mistake', 'no guard', noGuard, 0.25), failed('mistake', 'no guard', noGuard, 0.25)]),
  sub('eve', [failed('compile', `does not compile: ${HOSTILE}`), failed('compile', 'does not compile')], failed('timeout', 'did not finish')),
  sub('frank', [failed('timeout', 'took longer than 10 s'), failed('timeout', 'took longer than 10 s')]),
  sub('grace', [failed('mistake', 'r', reflectSign, 0.1), failed('differs', 'too dark')]),
  sub(HOSTILE, [failed('rejected', `#extension is not allowed ${HOSTILE}`), failed('rejected', 'no')]),
];

// parse5's tree, walked: elements matching `pred`, in document order.
const all = (node, pred, out = []) => {
  if (node.tagName && pred(node)) out.push(node);
  for (const c of node.childNodes ?? []) all(c, pred, out);
  if (node.content) all(node.content, pred, out);
  return out;
};
const attr = (n, name) => n.attrs.find((a) => a.name === name)?.value;
const text = (n) => (n.nodeName === '#text' ? n.value : (n.childNodes ?? []).map(text).join(''));

let doc, html, out;
beforeAll(async () => {
  out = path.join(tmp, 'out');
  await writeOutputs(out, graded, exercises, { references });
  html = readFileSync(path.join(out, 'report.html'), 'utf8');
  doc = parse(html);
});

describe('report.html opens with the class', () => {
  const section = (id) => all(doc, (n) => n.tagName === 'section' && attr(n, 'data-exercise') === id)[0];

  it('comes before the first submission, one section per exercise', () => {
    expect(html.indexOf('data-exercise="specular"')).toBeGreaterThan(0);
    expect(html.indexOf('data-exercise="specular"')).toBeLessThan(html.indexOf('<h2 id="ann-lee"'));
    expect(section('specular')).toBeTruthy();
    expect(section('face-normals')).toBeTruthy();
  });

  it('the score distribution: 0, tenths of the points below full, full', () => {
    const bins = all(section('specular'), (n) => attr(n, 'data-bin') !== undefined).map((n) => Number(attr(n, 'data-count')));
    // 0: eve, frank, hostile; 0.5 in the first tenth (grace); 2.5 (dan) in the third; 5 (carol) in the sixth; 10 twice.
    expect(bins).toEqual([3, 1, 0, 1, 0, 0, 1, 0, 0, 0, 0, 2]);
    const js = all(section('face-normals'), (n) => attr(n, 'data-bin') !== undefined).map((n) => Number(attr(n, 'data-count')));
    expect(js).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1]);
    expect(text(section('specular'))).toMatch(/8 submissions; mean 3\.5, median 1\.5 of 10/);
  });

  it('how many made each named mistake, each with its picture on a scene it was named on', () => {
    const rows = all(section('specular'), (n) => n.tagName === 'tr' && attr(n, 'data-mistake'));
    expect(rows.map((r) => [attr(r, 'data-mistake'), Number(attr(r, 'data-count'))])).toEqual([['noGuard', 2], ['reflectSign', 1], ['neverMade', 0]]);
    // noGuard was first named on "behind" (carol), reflectSign on "in front" (grace).
    expect(text(rows[0])).toContain('behind');
    expect(text(rows[1])).toContain('in front');
    const js = all(section('face-normals'), (n) => n.tagName === 'tr' && attr(n, 'data-mistake'));
    expect(js.map((r) => Number(attr(r, 'data-count')))).toEqual([1]);
    expect(all(js[0], (n) => n.tagName === 'img')).toHaveLength(0);
  });

  it('the mistake pictures are the mistakes\' own, on the scene named', async () => {
    const { PNG } = await import('pngjs');
    const rows = all(section('specular'), (n) => n.tagName === 'tr' && attr(n, 'data-mistake'));
    const first = (r) => [...PNG.sync.read(readFileSync(path.join(out, attr(all(r, (n) => n.tagName === 'img')[0], 'src')))).data.subarray(0, 3)];
    expect(first(rows[0])).toEqual([20, 0, 0]);
    expect(first(rows[1])).toEqual([0, 30, 0]);
    // A mistake nobody made: its picture on the first scene it shows on.
    expect(first(rows[2])).toEqual([0, 0, 50]);
    expect(text(rows[2])).toContain('behind');
  });

  it('how many did not compile, ran out of time, or were stopped otherwise', () => {
    const stopped = (id) => Object.fromEntries(all(section(id), (n) => n.tagName === 'li').map((n) => [attr(n, 'data-reason'), Number(attr(n, 'data-count'))]));
    expect(stopped('specular')).toEqual({ compile: 1, timeout: 1, rejected: 1 });
    expect(stopped('face-normals')).toEqual({ compile: 0, timeout: 1 });
    expect(text(section('specular'))).toMatch(/did not compile: 1/);
    expect(text(section('specular'))).toMatch(/ran out of time: 1/);
  });

  it('has no script, and escapes every text from a submission', () => {
    expect(all(doc, (n) => n.tagName === 'script')).toHaveLength(0);
    // The one element whose attributes hold the hostile text is none: it is all text.
    const handlers = all(doc, (n) => n.attrs.some((a) => /^on/i.test(a.name)));
    expect(handlers).toHaveLength(0);
    expect(all(doc, (n) => n.tagName === 'img').every((n) => /^images\/[a-z0-9-]+\.png$/.test(attr(n, 'src')))).toBe(true);
    expect(text(doc)).toContain(HOSTILE);
    expect(html).not.toContain('<img src=x');
  });
});

describe('names that slug alike', () => {
  it('keep their own anchor, pictures and results file', () => {
    const ids = all(doc, (n) => n.tagName === 'h2' && attr(n, 'id')).map((n) => attr(n, 'id'));
    expect(new Set(ids).size).toBe(ids.length);
    const links = all(doc, (n) => n.tagName === 'a' && attr(n, 'href')?.startsWith('#'));
    const byName = Object.fromEntries(links.map((a) => [text(a), attr(a, 'href').slice(1)]));
    expect(byName['Ann.Lee']).not.toBe(byName['ann-lee']);
    for (const [name, anchor] of Object.entries(byName)) {
      const h2 = all(doc, (n) => n.tagName === 'h2' && attr(n, 'id') === anchor);
      expect(h2.map(text), name).toEqual([name]);
    }
    const dirs = readdirSync(path.join(out, 'submissions'));
    expect(dirs).toHaveLength(graded.length);
    for (const [name, anchor] of Object.entries(byName)) {
      const own = JSON.parse(readFileSync(path.join(out, 'submissions', anchor, 'results.json'), 'utf8'));
      expect(own.tests.length, name).toBe(graded.find((g) => g.name === name).exercises.reduce((a, e) => a + e.tests.length, 0));
    }
    // ann-lee's face-normals failed, Ann.Lee's passed: told apart in their own files.
    expect(JSON.parse(readFileSync(path.join(out, 'submissions', byName['ann-lee'], 'results.json'), 'utf8')).score).toBe(14);
    expect(JSON.parse(readFileSync(path.join(out, 'submissions', byName['Ann.Lee'], 'results.json'), 'utf8')).score).toBe(20);
    const srcs = all(doc, (n) => n.tagName === 'img').map((n) => attr(n, 'src'));
    for (const s of srcs) expect(existsSync(path.join(out, s)), s).toBe(true);
  });

  it('grades.csv keeps its form: a row per submission, a column per exercise, total and max', () => {
    const csv = readFileSync(path.join(out, 'grades.csv'), 'utf8').trim().split('\n');
    expect(csv[0]).toBe('submission,specular,face-normals,total,max');
    expect(csv).toHaveLength(graded.length + 1);
    expect(csv[1]).toBe('Ann.Lee,10,10,20,20');
    expect(csv[2]).toBe('ann-lee,10,4,14,20');
  });
});
