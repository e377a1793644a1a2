// The grader's files in the output folder: results.json (Gradescope's format; with several
// submissions also submissions/<name>/results.json each), grades.csv, and report.html with its
// pictures in images/. The report opens with the class: per exercise the score distribution,
// how many made each named mistake (with the mistake's picture), how many did not compile or
// ran out of time; then per submission and exercise the reference, the student's picture, the
// difference map and the verdict. Every text from a submission is escaped; the page has no
// script. Names become file names and anchors through slugs made unique after slugging, so
// `Ann.Lee` and `ann-lee` keep their own.
import { mkdir, writeFile, rm } from 'node:fs/promises';
import path from 'node:path';
import { PNG } from 'pngjs';
import { gradescopeResults, gradesCsv, submissionResults } from '../core/gradescope.js';
import { differenceImage } from '../core/grade-images.js';
import { uniqueNames } from './read-submission.js';
import { roundPoints } from '../core/points.js';

const esc = (s) => String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
const slug = (s) => String(s).toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '').slice(0, 60) || 'x';

function png({ width, height, data }) {
  const p = new PNG({ width, height });
  p.data = Buffer.from(data.buffer, data.byteOffset, data.byteLength);
  // The pictures are small and many: deflate level 1 and one filter (Sub, good on smooth
  // shading), not pngjs's default of trying all five on every row.
  return PNG.sync.write(p, { deflateLevel: 1, filterType: 1 });
}

/**
 * Write results.json, grades.csv and report.html into `out`. Returns the files written.
 * `references` (the grader's: exercise id -> { mistakes: [{ id, images }] }) gives the report
 * each mistake's picture.
 */
export async function writeOutputs(out, graded, exercises, { executionTime, report = true, references = null } = {}) {
  await mkdir(out, { recursive: true });
  const written = [];
  // The files are written side by side, not one after another: thousands of small ones.
  const writes = [];
  const put = (name, data) => {
    const f = path.join(out, name);
    written.push(f);
    writes.push(mkdir(path.dirname(f), { recursive: true }).then(() => writeFile(f, data)));
  };
  const slugs = uniqueNames(graded.map((s) => slug(s.name)));
  put('results.json', `${JSON.stringify(gradescopeResults(graded, exercises, { executionTime }), null, 2)}\n`);
  if (graded.length > 1) {
    for (const [k, sub] of graded.entries()) put(path.join('submissions', slugs[k], 'results.json'), `${JSON.stringify(submissionResults(sub, exercises), null, 2)}\n`);
  }
  put('grades.csv', gradesCsv(graded, exercises));
  if (report) put('report.html', await reportHtml(out, graded, exercises, slugs, references));
  await Promise.all(writes);
  return written;
}

// What stopped a submission's exercise before its output could be compared, as the summary
// names it; a reason not here is shown as it is.
const STOPPED = {
  compile: 'did not compile', timeout: 'ran out of time', rejected: 'refused before compiling', 'non-finite': 'NaN or infinite colours',
  crash: 'crashed', threw: 'threw', refused: 'refused by the sandbox', missing: 'file missing', file: 'file unreadable', submission: 'submission unreadable',
};
const COMPARED = new Set(['differs', 'mistake', 'size', 'type', 'length']);
const BINS = 10;

/**
 * The class summary of `graded` for exercise `ex`: the scores in bins (0, then tenths of the
 * points below full, then full), the submissions each listed mistake was named for (and the
 * first scene it was named on), and the submissions stopped for each reason (any scene).
 */
function classSummary(graded, ex) {
  const mine = graded.map((s) => s.exercises.find((e) => e.id === ex.id)).filter(Boolean);
  const bins = Array(BINS + 2).fill(0);
  for (const e of mine) bins[e.score <= 0 ? 0 : e.score >= e.max ? BINS + 1 : 1 + Math.min(BINS - 1, Math.floor((e.score / e.max) * BINS))]++;
  const mistakes = ex.mistakes.map((m) => ({ id: m.id, name: m.name, count: 0, scene: null }));
  const stopped = new Map([['compile', 0], ['timeout', 0]]);
  for (const e of mine) {
    for (const m of mistakes) {
      const k = e.tests.findIndex((t) => t.verdict.diagnosis?.id === m.id);
      if (k < 0) continue;
      m.count++;
      if (m.scene === null) m.scene = k;
    }
    const reasons = new Set(e.tests.map((t) => t.verdict.reason).filter((r) => r && !COMPARED.has(r)));
    for (const r of reasons) stopped.set(r, (stopped.get(r) ?? 0) + 1);
  }
  const scores = mine.map((e) => e.score).sort((a, b) => a - b);
  const median = scores.length ? (scores.length % 2 ? scores[(scores.length - 1) / 2] : (scores[scores.length / 2 - 1] + scores[scores.length / 2]) / 2) : null;
  const mean = scores.length ? scores.reduce((a, x) => a + x, 0) / scores.length : null;
  return { id: ex.id, n: mine.length, max: mine[0]?.max ?? null, bins, mean, median, mistakes, stopped: [...stopped].map(([reason, count]) => ({ reason, count })) };
}


function summaryHtml(graded, exercises, references, image) {
  const parts = ['<h2 id="class">The class</h2>'];
  for (const [xi, ex] of exercises.entries()) {
    const c = classSummary(graded, ex);
    if (!c.n) continue;
    const top = Math.max(...c.bins);
    const label = (k) => {
      if (k === 0) return '0';
      if (k === BINS + 1) return 'full';
      return `${roundPoints(((k - 1) * c.max) / BINS)}–${roundPoints((k * c.max) / BINS)}`;
    };
    const bars = c.bins.map((n, k) => `<td class="bin" data-bin="${k}" data-count="${n}" title="${label(k)}: ${n}"><div class="bar" style="height:${Math.round((n / top) * 60)}px"></div>${n}</td>`).join('');
    parts.push(`<section class="exercise" data-exercise="${esc(ex.id)}"><h3>${esc(ex.title)} <span class="small">(${esc(ex.id)}, ${c.n} submission${c.n === 1 ? '' : 's'}; mean ${roundPoints(c.mean)}, median ${roundPoints(c.median)} of ${c.max})</span></h3>`);
    parts.push(`<table class="histogram"><tr>${bars}</tr><tr>${c.bins.map((_, k) => `<th>${label(k)}</th>`).join('')}</tr></table>`);
    const ref = references?.get?.(ex.id);
    const rows = [];
    for (const [mi, m] of c.mistakes.entries()) {
      const images = ref?.mistakes?.find((r) => r.id === m.id)?.images;
      // Where it was named; for a mistake nobody made, the first scene it shows on.
      const shows = ex.kind === 'glsl' ? ex.scenes.findIndex((_, j) => !(ref?.invisible?.[j] ?? []).includes(m.id)) : -1;
      const k = m.scene ?? Math.max(0, shows);
      const pic = images?.[k] ? `<img alt="${esc(m.name)}" src="${image(`mistake-${xi + 1}-${mi + 1}.png`, images[k])}"><br><span class="small">${esc(ex.scenes[k].name)}</span>` : '';
      rows.push(`<tr data-mistake="${esc(m.id)}" data-count="${m.count}"><td>${esc(m.name)}</td><td>${m.count}</td>${ex.kind === 'glsl' ? `<td>${pic}</td>` : ''}</tr>`);
    }
    if (rows.length) parts.push(`<table class="mistakes"><tr><th>named mistake</th><th>submissions</th>${ex.kind === 'glsl' ? '<th>its picture</th>' : ''}</tr>${rows.join('')}</table>`);
    parts.push(`<ul class="stopped">${c.stopped.map((s) => `<li data-reason="${esc(s.reason)}" data-count="${s.count}">${esc(STOPPED[s.reason] ?? s.reason)}: ${s.count}</li>`).join('')}</ul></section>`);
  }
  return parts.join('\n');
}

async function reportHtml(out, graded, exercises, slugs, references) {
  const dir = path.join(out, 'images');
  await rm(dir, { recursive: true, force: true });
  await mkdir(dir, { recursive: true });
  const refNames = new Map();
  const pictures = [];
  const image = (name, img) => { pictures.push(writeFile(path.join(dir, name), png(img))); return `images/${name}`; };
  const byId = new Map(exercises.map((e) => [e.id, e]));
  const exSlugs = new Map(uniqueNames(exercises.map((e) => slug(e.id))).map((x, k) => [exercises[k].id, x]));
  const parts = [];
  parts.push(`<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Shading lab: grades</title><style>
body{font:14px/1.4 system-ui,sans-serif;margin:2em;color:#222}h2{margin-top:2em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:.5em 0 1.5em}td,th{border:1px solid #ddd;padding:.3em .5em;vertical-align:top;text-align:left}
img{width:128px;height:128px;image-rendering:pixelated;background:#000}.pass{color:#17692b}.fail{color:#a4161a}pre{white-space:pre-wrap;margin:0;font:12px/1.35 ui-monospace,monospace}
.name{font-weight:600}.small{color:#666;font-size:12px}
.histogram td,.histogram th{border:0;text-align:center;vertical-align:bottom;font-size:12px;min-width:2.5em}.bar{background:#4a6fa5;width:1.6em;margin:0 auto 2px}
.mistakes img{width:64px;height:64px}.stopped{margin-top:0}</style></head><body>
<h1>Shading lab: grades</h1><p>${graded.length} submission${graded.length === 1 ? '' : 's'}, ${exercises.length} exercise${exercises.length === 1 ? '' : 's'}. Difference maps: black is within tolerance (the surface a faint grey), red to yellow to white is how far off a pixel is (white at 64/255), blue a pixel one picture covers and the other does not.</p>`);
  parts.push(summaryHtml(graded, exercises, references, image));
  parts.push(`<h2>Submissions</h2><table class="scores"><tr><th>submission</th>${exercises.map((e) => `<th>${esc(e.id)}</th>`).join('')}<th>total</th></tr>
${graded.map((s, i) => `<tr><td><a href="#${esc(slugs[i])}">${esc(s.name)}</a></td>${exercises.map((x) => s.exercises.find((e) => e.id === x.id)).map((e) => (e ? `<td class="${e.score >= e.max ? 'pass' : 'fail'}">${e.score}/${e.max}</td>` : '<td></td>')).join('')}<td>${roundPoints(s.exercises.reduce((a, e) => a + e.score, 0))}</td></tr>`).join('\n')}</table>`);
  for (const [i, s] of graded.entries()) {
    parts.push(`<h2 id="${esc(slugs[i])}">${esc(s.name)}</h2>`);
    for (const e of s.exercises) {
      const ex = byId.get(e.id);
      parts.push(`<h3>${esc(ex.title)} <span class="small">(${esc(e.id)}: ${e.score}/${e.max})</span></h3><table><tr><th>${ex.kind === 'glsl' ? 'scene' : 'case'}</th>${ex.kind === 'glsl' ? '<th>reference</th><th>submission</th><th>difference</th>' : ''}<th>verdict</th></tr>`);
      for (const [k, t] of e.tests.entries()) {
        let cells = '';
        if (ex.kind === 'glsl') {
          const rk = `${e.id}/${k}`;
          if (t.reference && !refNames.has(rk)) refNames.set(rk, image(`ref-${exSlugs.get(e.id)}-${k + 1}.png`, t.reference));
          const ref = refNames.get(rk);
          let mine = '', diff = '';
          if (t.image && !t.pass) {
            const base = `${slugs[i]}-${exSlugs.get(e.id)}-${k + 1}`;
            mine = `<img alt="submission" src="${image(`${base}.png`, t.image)}">`;
            diff = `<img alt="difference" src="${image(`${base}-diff.png`, differenceImage(t.image, t.reference, { tolerance: ex.tolerance }))}">`;
          } else if (t.pass) {
            mine = '<span class="small">(as the reference)</span>';
          }
          cells = `<td>${ref ? `<img alt="reference" src="${ref}">` : ''}</td><td>${mine}</td><td>${diff}</td>`;
        }
        parts.push(`<tr><td class="name">${esc(t.name)}<br><span class="small">${t.score}/${t.max}</span></td>${cells}<td class="${t.pass ? 'pass' : 'fail'}"><pre>${esc(t.verdict.message)}</pre></td></tr>`);
      }
      parts.push('</table>');
    }
  }
  parts.push('</body></html>\n');
  await Promise.all(pictures);
  return parts.join('\n');
}
