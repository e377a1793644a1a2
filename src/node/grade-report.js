// The grader's files in the output folder: results.json (Gradescope's format; with several
// submissions also <name>/results.json each), grades.csv, and report.html with its pictures
// in images/: per submission and exercise, the reference, the student's picture and the
// difference map, and the verdict. Every text from a submission is escaped; the page has no
// script.
import { mkdir, writeFile, rm } from 'node:fs/promises';
import path from 'node:path';
import { PNG } from 'pngjs';
import { gradescopeResults, gradesCsv, submissionResults } from '../grade/gradescope.js';
import { differenceImage } from '../grade/images.js';

const esc = (s) => String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
const slug = (s) => String(s).toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '').slice(0, 60) || 'x';

function png({ width, height, data }) {
  const p = new PNG({ width, height });
  p.data = Buffer.from(data.buffer, data.byteOffset, data.byteLength);
  // Level 1: the pictures are small and many; the time goes to deflate at higher levels.
  return PNG.sync.write(p, { deflateLevel: 1 });
}

/** Write results.json, grades.csv and report.html into `out`. Returns the files written. */
export async function writeOutputs(out, graded, exercises, { executionTime, report = true } = {}) {
  await mkdir(out, { recursive: true });
  const written = [];
  const put = async (name, data) => { const f = path.join(out, name); await mkdir(path.dirname(f), { recursive: true }); await writeFile(f, data); written.push(f); };
  await put('results.json', `${JSON.stringify(gradescopeResults(graded, exercises, { executionTime }), null, 2)}\n`);
  if (graded.length > 1) {
    for (const sub of graded) await put(path.join('submissions', slug(sub.name), 'results.json'), `${JSON.stringify(submissionResults(sub, exercises), null, 2)}\n`);
  }
  await put('grades.csv', gradesCsv(graded, exercises));
  if (report) await put('report.html', await reportHtml(out, graded, exercises));
  return written;
}

async function reportHtml(out, graded, exercises) {
  const dir = path.join(out, 'images');
  await rm(dir, { recursive: true, force: true });
  await mkdir(dir, { recursive: true });
  const refNames = new Map();
  const image = async (name, img) => { await writeFile(path.join(dir, name), png(img)); return `images/${name}`; };
  const byId = new Map(exercises.map((e) => [e.id, e]));
  const parts = [];
  parts.push(`<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Shading lab: grades</title><style>
body{font:14px/1.4 system-ui,sans-serif;margin:2em;color:#222}h2{margin-top:2em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:.5em 0 1.5em}td,th{border:1px solid #ddd;padding:.3em .5em;vertical-align:top;text-align:left}
img{width:128px;height:128px;image-rendering:pixelated;background:#000}.pass{color:#17692b}.fail{color:#a4161a}pre{white-space:pre-wrap;margin:0;font:12px/1.35 ui-monospace,monospace}
.name{font-weight:600}.small{color:#666;font-size:12px}</style></head><body>
<h1>Shading lab: grades</h1><p>${graded.length} submission${graded.length === 1 ? '' : 's'}, ${exercises.length} exercise${exercises.length === 1 ? '' : 's'}. Difference maps: black is within tolerance (the surface a faint grey), red to yellow to white is how far off a pixel is (white at 64/255), blue a pixel one picture covers and the other does not.</p>
<table><tr><th>submission</th>${exercises.map((e) => `<th>${esc(e.id)}</th>`).join('')}<th>total</th></tr>
${graded.map((s) => `<tr><td><a href="#${esc(slug(s.name))}">${esc(s.name)}</a></td>${s.exercises.map((e) => `<td class="${e.score >= e.max ? 'pass' : 'fail'}">${e.score}/${e.max}</td>`).join('')}<td>${Math.round(s.exercises.reduce((a, e) => a + e.score, 0) * 100) / 100}</td></tr>`).join('\n')}</table>`);
  for (const s of graded) {
    parts.push(`<h2 id="${esc(slug(s.name))}">${esc(s.name)}</h2>`);
    for (const e of s.exercises) {
      const ex = byId.get(e.id);
      parts.push(`<h3>${esc(ex.title)} <span class="small">(${esc(e.id)}: ${e.score}/${e.max})</span></h3><table><tr><th>${ex.kind === 'glsl' ? 'scene' : 'case'}</th>${ex.kind === 'glsl' ? '<th>reference</th><th>submission</th><th>difference</th>' : ''}<th>verdict</th></tr>`);
      for (const t of e.tests) {
        let cells = '';
        if (ex.kind === 'glsl') {
          const rk = `${e.id}/${t.name}`;
          if (t.reference && !refNames.has(rk)) refNames.set(rk, await image(`ref-${slug(e.id)}-${slug(t.name)}.png`, t.reference));
          const ref = refNames.get(rk);
          let mine = '', diff = '';
          if (t.image && !t.pass) {
            const base = `${slug(s.name)}-${slug(e.id)}-${slug(t.name)}`;
            mine = `<img alt="submission" src="${await image(`${base}.png`, t.image)}">`;
            diff = `<img alt="difference" src="${await image(`${base}-diff.png`, differenceImage(t.image, t.reference, { tolerance: ex.tolerance }))}">`;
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
  return parts.join('\n');
}
