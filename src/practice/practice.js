// The Practice page: pick an exercise, write its code, and see it graded as you type — the same
// grading as `npm run grade`, on the same scenes, with the same verdicts (src/grade). A
// student's shader is drawn in a Worker on an OffscreenCanvas (render-worker.js) and their JS is
// run in a Worker of its own (js-worker.js), each with a time limit, so nothing a student writes
// can stall this page: the editor and the pictures on screen stay live while it runs.
import { bundledExercises } from './exercises.js';
import { createRenderClient } from '../grade/page/render-client.js';
import { prepareReferences, gradeGlsl, totalOf } from '../grade/page/grade-glsl.js';
import { prepareJsReferences, gradeJs } from '../grade/page/grade-js.js';
import { createEditor } from './editor.js';
import { findRegions } from '../grade/core/regions.js';
import { loadWork, saveWork, clearWork, loadScore, saveScore } from './storage.js';
import { submissionJson, download } from './submission.js';
import { renderList, markCurrent, markScore, renderText, renderResults, renderPending, el } from './practice-views.js';

const DEBOUNCE_MS = 150; // a pause in the typing: the verdict follows within the 300 ms goal (npm run bench -- practice)
const STUDENT_LIMIT_MS = 2000; // a 64x64 scene draws in a few ms: 2 s is a loop gone wrong

const $ = (id) => document.getElementById(id);
const nav = $('exercise-nav');
const text = $('exercise-text');
const editors = $('editors');
const results = $('results');
const status = $('status');
const saved = $('saved');

const lab = { ready: false, verdicts: 0, lastLatencyMs: null, latencies: [], current: null, editors: [], restarts: 0, debounceMs: DEBOUNCE_MS };
window.practice = lab; // for the end-to-end tests: read only

let exercises;
try {
  exercises = bundledExercises();
} catch (err) {
  renderPending(results, `The exercises could not be read: ${err.message}`);
  throw err;
}
const byId = new Map(exercises.map((e) => [e.id, e]));
const gpu = createRenderClient({ limitMs: STUDENT_LIMIT_MS, onRestart: () => { lab.restarts++; } });
Object.defineProperty(lab, 'busy', { get: () => gpu.busy }); // a shader being drawn now
// Whether the verdict on screen is for the text in the editor (nothing waiting to be graded).
lab.settled = () => Boolean(current && !current.timer && lab.gradedFiles === JSON.stringify(filesOf(current)));
const references = new Map(); // id -> Promise<refs>

let current = null; // { ex, editors: [{ file, editor }], timer, seq, lastDrawn, changedAt }
let seq = 0;

function referencesOf(ex) {
  let r = references.get(ex.id);
  if (!r) {
    r = ex.kind === 'glsl' ? prepareReferences(gpu, ex) : prepareJsReferences(ex);
    r.catch(() => references.delete(ex.id)); // tried again on the next visit
    references.set(ex.id, r);
  }
  return r;
}

// The first line the student writes: the one after the "YOUR CODE" marker of the exercise's
// first block with a TODO in the starter (specular's first block is the lab's generic program,
// never graded), or the top, in a file whose markers the student has taken out or broken.
function regionStart(fileText, starterText, id) {
  try {
    const blocks = (text) => findRegions(text).filter((r) => r.id === id);
    const starterLines = starterText.split('\n');
    const todo = blocks(starterText).findIndex((r) => starterLines.slice(r.begin + 1, r.end).some((l) => l.includes('TODO')));
    const mine = blocks(fileText);
    const region = mine[Math.max(0, todo)] ?? mine[0];
    return region ? region.begin + 2 : 1;
  } catch {
    return 1;
  }
}

// What another exercise's region in the file is here: graded with its own exercise only (an
// earlier one's is drawn as the lab has it, a later one's is not run by these scenes).
function otherRegionNote(id) {
  const k = exercises.findIndex((e) => e.region === id);
  return k < 0 ? 'another exercise\'s: not graded here' : `exercise ${k + 1}'s: not graded here`;
}

const filesOf = (c) => Object.fromEntries(c.editors.map(({ file, editor }) => [file, editor.text]));

function showSaved(problem) {
  saved.textContent = problem ?? 'Your work is kept in this browser.';
  saved.classList.toggle('problem', Boolean(problem));
}

function open(id) {
  const ex = byId.get(id) ?? exercises[0];
  if (current?.ex === ex) return;
  if (current) {
    clearTimeout(current.timer);
    for (const { editor } of current.editors) editor.destroy();
  }
  const work = loadWork(ex.id, ex.files) ?? {};
  const c = { ex, editors: [], timer: null, lastDrawn: null, changedAt: null };
  current = c;
  lab.current = ex.id;
  lab.gradedFiles = null;
  lab.ready = false; // until this exercise's first verdict is on screen
  markCurrent(nav, ex.id);
  renderText(text, ex);
  window.scrollTo(0, 0); // the new exercise's task first; its editor opens at the region below it
  editors.replaceChildren();
  for (const file of ex.files) {
    const label = el('h3', { class: 'file-name', id: `file-${file.replace(/[^A-Za-z0-9]/g, '-')}`, text: file });
    const host = el('div', { class: 'editor-host', 'data-file': file });
    editors.append(label, host);
    const editor = createEditor(host, {
      text: work[file] ?? ex.starter[file],
      language: ex.kind === 'js' ? 'js' : 'glsl',
      label: `${file}, the file you write (${ex.kind === 'js' ? 'JavaScript' : 'GLSL'})`,
      region: ex.region,
      noteOf: otherRegionNote,
      onChange: () => changed(c),
    });
    c.editors.push({ file, editor });
    editor.reveal(regionStart(editor.text, ex.starter[file], ex.region));
  }
  lab.editors = c.editors.map((x) => x.editor);
  showSaved(null);
  document.title = `Practice: ${ex.title} — shading lab`;
  if (location.hash !== `#${ex.id}`) history.replaceState(null, '', `#${ex.id}`);
  renderPending(results, ex.kind === 'glsl' ? 'Drawing the reference pictures and the known mistakes…' : 'Computing the lab\'s results…');
  grade(c);
}

function changed(c) {
  c.changedAt = c.changedAt ?? performance.now();
  showSaved(saveWork(c.ex.id, filesOf(c)));
  clearTimeout(c.timer);
  c.timer = setTimeout(() => grade(c), DEBOUNCE_MS);
}

async function grade(c) {
  const mine = ++seq;
  c.timer = null;
  const files = filesOf(c);
  const changedAt = c.changedAt;
  c.changedAt = null;
  let refs;
  try {
    refs = await referencesOf(c.ex);
  } catch (err) {
    if (c === current) renderPending(results, `This exercise cannot be graded in this browser: ${err.message}. \`npm run check\` grades it on your machine.`);
    return;
  }
  if (c !== current || mine !== seq) return;
  const graded = c.ex.kind === 'glsl'
    ? await gradeGlsl(gpu, c.ex, refs, files, { limitMs: STUDENT_LIMIT_MS })
    : await gradeJs(c.ex, refs, files, { limitMs: STUDENT_LIMIT_MS });
  // A newer text is on its way (or another exercise is open): this verdict is not for what is on screen.
  if (graded.superseded || c !== current || mine !== seq) return;
  graded.total = totalOf(graded.tests);
  if (graded.drawn) c.lastDrawn = graded;
  for (const { file, editor } of c.editors) editor.setMessages(graded.messages.filter((m) => (m.file ?? c.ex.files[0]) === file));
  renderResults(results, c.ex, graded, c.lastDrawn ?? graded);
  c.graded = graded;
  const pass = graded.tests.every((t) => t.pass);
  status.textContent = `${pass ? 'Pass' : graded.drawn ? 'Not yet' : 'Not graded'}: ${graded.total.score} of ${graded.total.max} points.${graded.drawn ? '' : ` ${graded.message.split('\n')[0]}`}`;
  // The list shows each exercise's last score, kept with the work (a student's progress); an
  // exercise only opened, its starter untouched, has none.
  const progress = graded.tests.every((t) => t.verdict?.reason === 'unwritten') ? null : graded.total;
  saveScore(c.ex.id, progress);
  markScore(nav, c.ex.id, progress);
  lab.verdicts++;
  lab.gradedFiles = JSON.stringify(files);
  if (changedAt !== null) {
    lab.lastLatencyMs = performance.now() - changedAt;
    lab.latencies.push(lab.lastLatencyMs);
  }
  lab.ready = true;
}

// How long a click on the list waited for the main thread, and took: the e2e tests read it.
renderList(nav, exercises, (id, event) => {
  const t0 = performance.now();
  open(id);
  lab.lastPick = { id, waitedMs: t0 - event.timeStamp, tookMs: performance.now() - t0 };
});
for (const ex of exercises) markScore(nav, ex.id, loadScore(ex.id));
window.addEventListener('hashchange', () => open(location.hash.slice(1)));

$('reset').addEventListener('click', () => {
  $('reset-what').textContent = current.ex.files.join(', ');
  $('reset-dialog').showModal();
});
$('reset-dialog').addEventListener('close', () => {
  if ($('reset-dialog').returnValue !== 'reset' || !current) return;
  clearWork(current.ex.id);
  for (const { file, editor } of current.editors) editor.setText(current.ex.starter[file]);
  showSaved(null);
  current.changedAt = performance.now();
  grade(current);
});
$('download').addEventListener('click', () => {
  const c = current;
  download(`${c.ex.id}-submission.json`, submissionJson(c.ex, filesOf(c), c.graded ? { score: c.graded.total.score, max: c.graded.total.max } : {}));
});

open(location.hash.slice(1));
