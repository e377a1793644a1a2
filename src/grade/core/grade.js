// One grading core for the batch (src/grade/batch/batch.js) and the Practice page (src/practice/grade-*.js):
// an exercise's scenes and cases, its references (the lab's pictures and values, each known
// mistake's and the untouched starter's), the verdicts and the entries with their totals. The
// transports pass in the runners and nothing here knows where code runs:
//
//   draw(files, scenes) -> { images } | { error }        the lab's shaders, `files` over them
//   runJs(modules, calls) -> { outcomes, failure }       calls [{ file, name, args }]
//
// and draw the student's GLSL themselves (checked and tagged, src/grade/core/glsl-text.js), handing
// glslTests the pictures or the failure.
import { gradeImages, invisibleMistakes } from './grade-images.js';
import { sameValues } from './grade-values.js';
import { labCase, concatOutcomes, invisibleCases, stoppedOutcome, notRun, stoppedIn, caseVerdicts } from './js-exercise.js';
import { explainLog, formatMessages } from './glsl-text.js';
import { pointsEach, gradedFiles } from './exercise.js';
import { nameMistakes } from './diagnosis.js';
import { regionBody, replaceRegion } from './regions.js';
import { roundPoints } from './points.js';

const countOf = (ex) => (ex.kind === 'glsl' ? ex.scenes.length : ex.cases.length);
const namesOf = (ex) => (ex.kind === 'glsl' ? ex.scenes.map((s) => s.name) : ex.cases.map((c) => c.name));

/** What a GLSL exercise's scenes are drawn with: `extra` (coverage, pitfalls) on each. */
export const scenesOf = (ex, extra = {}) => ex.scenes.map((s) => ({ scene: s.scene, width: s.width, height: s.height, ...extra }));

/**
 * One scene's (or case's) test: the score in hundredths as shown, and `exact`, the unrounded
 * points that totals add (the sum of exact values is rounded, not the sum of rounded ones).
 */
export function entryOf(ex, name, verdict, extra = {}) {
  const each = ex.points / countOf(ex);
  return { exercise: ex.id, name, score: roundPoints(verdict.score * each), exact: verdict.score * each, max: pointsEach(ex), exactMax: each, pass: verdict.pass, verdict, ...extra };
}

/** The total of tests (or of exercises' totals): { score, max, exact, exactMax }, rounded once. */
export function totalOf(tests) {
  const exact = tests.reduce((a, t) => a + (t.exact ?? t.score), 0);
  const exactMax = tests.reduce((a, t) => a + (t.exactMax ?? t.max), 0);
  return { score: roundPoints(exact), max: roundPoints(exactMax), exact, exactMax };
}

/** Every scene (case) of `ex` failed with one reason: a missing file, a compile error, a time limit. */
export function failAll(ex, reason, message) {
  return namesOf(ex).map((n) => entryOf(ex, n, { pass: false, score: 0, reason, diagnosis: null, message }));
}

// The hint a failing verdict gets: a hint linked to an unwritten region or a blank answer when
// the answer is one, else to the mistake the answer is nearest, else to where it is wrong; else
// the first hint linked to nothing. An answer that still draws the starter's picture has no
// mistake or place of its own (what it is nearest is the starter's), so it gets neither kind.
// ex.hintFor[k] is hint k's links ({ mistakes, where, unwritten, blank }; see exercise.js).
export function hintOf(ex, verdict) {
  if (verdict.pass || verdict.diagnosis || !ex.hints?.length) return null;
  if (!['differs', 'unwritten', 'as-starter'].includes(verdict.reason)) return null;
  const links = ex.hints.map((_, k) => ex.hintFor?.[k] ?? {});
  const pick = (when, test) => { if (!when) return null; const k = links.findIndex(test); return k >= 0 ? ex.hints[k] : null; };
  const near = verdict.nearest?.id;
  return pick(verdict.asStarter, (l) => l.unwritten)
    ?? pick(verdict.asBlank, (l) => l.blank)
    ?? pick(near && !verdict.asBlank && !verdict.asStarter, (l) => l.mistakes?.includes(near))
    ?? pick(verdict.where?.region && !verdict.asStarter, (l) => l.where?.includes(verdict.where.region))
    ?? pick(true, (l) => !l.mistakes && !l.where && !l.unwritten && !l.blank);
}

// A failing verdict completed for the student: the starter's picture (or numbers) says the
// region is not written yet and scores 0, and the hint chosen by what is wrong is appended.
function finish(ex, v, unchanged) {
  let out = v;
  if (!v.pass && v.asStarter) {
    const what = unchanged
      ? `Not written yet: the region "${ex.region ?? ex.id}" is still the starter's, so this ${ex.kind === 'glsl' ? 'scene' : 'case'} scores 0.`
      : `This is what the untouched starter gives: what you wrote in the region "${ex.region ?? ex.id}" does not change it yet, so it scores 0.`;
    out = { ...v, score: 0, reason: unchanged ? 'unwritten' : 'as-starter', diagnosis: null, matches: [], message: `${what} ${v.what}` };
  } else if (!v.pass && v.asBlank) {
    out = { ...v, message: `What you wrote gives nothing here: this is the picture of the region "${ex.region ?? ex.id}" with its value 0 everywhere (a condition that is never true, or a direction the wrong way round, does this). ${v.what}` };
  }
  const hint = hintOf(ex, out);
  return hint ? { ...out, hint, message: `${out.message}\nHint: ${hint}` } : out;
}

const sameFiles = (a, b) => Object.keys(b).every((f) => a[f] === b[f]);

// Failing tests' messages, with the earlier regions whose markers are gone (gradedFiles' lost):
// the student's own code there was drawn or run.
function withLost(entries, ex, files) {
  const { lost } = gradedFiles(ex, files);
  if (!lost.length) return entries;
  const note = lost.map(({ file, id }) => `Note: the markers of region "${id}" in ${file} are not all there, so your own code there is drawn with this exercise, as you wrote it (with them, the lab's is). Put back its "---- YOUR CODE (${id})" and "---- END OF YOUR CODE (${id})" lines.`).join('\n');
  return entries.map((e) => (e.pass ? e : { ...e, verdict: { ...e.verdict, message: `${e.verdict.message}\n${note}` } }));
}

// Files as they are graded: the regions of the exercises before this one in the same file put
// back from the lab (exercise.js gradedFiles), so a starter is drawn as a student's answer is.
const graded = (ex, files) => gradedFiles(ex, files).files;

// A blank answer besides the untouched starter: its region's decimal numbers (outside comments)
// at 0.0, the region contributing nothing where the stub is a value ("float f = 1.0;" becomes
// "f = 0.0": a spot that lights nothing). A mistake that draws what a blank answer draws cannot
// be told from any other answer that gives nothing (a comparison never true, a reversed axis).
export function blankFiles(ex) {
  const out = {};
  for (const [f, text] of Object.entries(ex.starter)) {
    const body = regionBody(text, ex.id, f);
    out[f] = body === null ? text : replaceRegion(text, ex.id, body.split('\n').map((line) => {
      const at = line.indexOf('//');
      const code = at < 0 ? line : line.slice(0, at);
      return code.replace(/(?<![\w.])(\d+\.\d*|\.\d+)(?![\w.])/g, '0.0') + (at < 0 ? '' : line.slice(at));
    }).join('\n'), f);
  }
  return out;
}

/**
 * A GLSL exercise's references, drawn with `draw`: { images (with coverage), starter, blank,
 * mistakes: [{ ...mistake, images }], invisible, likeStarter } (per scene, the ids of the
 * mistakes whose picture passes as the reference, and those whose picture is a blank answer's:
 * the starter's or `blank`'s, null when blankFiles changes nothing or does not draw). Throws
 * when the lab's own programs, the starter or a mistake do not draw.
 */
export async function glslReferences(ex, draw) {
  const failed = (r, files) => r.error.message ?? formatMessages(explainLog(r.error.log, r.error.source, Object.keys(files)));
  const blankOnes = blankFiles(ex);
  const [lab, starter, blank, ...drawn] = await Promise.all([
    draw({}, scenesOf(ex, { coverage: true })),
    draw(graded(ex, ex.starter), scenesOf(ex, { coverage: true })),
    sameFiles(blankOnes, ex.starter) ? null : draw(graded(ex, blankOnes), scenesOf(ex, { coverage: true })),
    ...ex.mistakes.map((m) => draw(m.variant ? m.files : {}, scenesOf(ex, m.pitfall ? { pitfalls: { [m.pitfall]: true } } : {}))),
  ]);
  if (lab.error) throw new Error(`exercise ${ex.id}: the lab's own shaders did not draw its scenes: ${failed(lab, {})}`);
  lab.images.forEach((img, k) => {
    if (img.nonFinite) throw new Error(`exercise ${ex.id}, scene "${ex.scenes[k].name}": the reference has NaN pixels`);
    if (!img.coverage.some((c) => c)) throw new Error(`exercise ${ex.id}, scene "${ex.scenes[k].name}": the surface covers no pixel`);
  });
  if (starter.error) throw new Error(`exercise ${ex.id}: the starter did not draw: ${failed(starter, ex.starter)}`);
  const mistakes = ex.mistakes.map((m, j) => {
    if (drawn[j].error) throw new Error(`exercise ${ex.id}: mistake ${m.id} did not draw: ${failed(drawn[j], m.files)}`);
    return { ...m, images: drawn[j].images };
  });
  const blankImages = blank?.images && !blank.images.some((img) => img.nonFinite) ? blank.images : null;
  return { images: lab.images, starter: starter.images, blank: blankImages, mistakes, ...glslIndexes(ex, lab.images, starter.images, blankImages, mistakes) };
}

/**
 * Per scene, whether the starter passes it (`starterPasses`), the mistakes that do not show
 * (`invisible`) and those that draw a blank answer's picture (`likeStarter`).
 */
function glslIndexes(ex, images, starter, blank, mistakes) {
  const m = ex.tolerance.match ?? {};
  const asMatch = { pixel: m.pixel ?? 4, interior: m.fraction ?? 0.01, silhouette: m.fraction ?? 0.01 };
  const like = (img, other) => gradeImages(img, other, [], { tolerance: asMatch }).pass;
  return {
    starterPasses: starter.map((img, k) => gradeImages(img, images[k], [], { tolerance: ex.tolerance }).pass),
    invisible: images.map((img, k) => invisibleMistakes(img, mistakes.map((x) => ({ id: x.id, image: x.images[k] })), { tolerance: ex.tolerance })),
    likeStarter: starter.map((img, k) => mistakes.filter((x) => like(x.images[k], img) || (blank && like(x.images[k], blank[k]))).map((x) => x.id)),
  };
}

/**
 * The tests of a GLSL answer: `drawn` is { images } (the student's pictures, one per scene) or
 * { reason, message } (it did not draw: a check, a compile error, a time limit). `files` are the
 * student's, to tell an untouched starter from an answer that draws as it does.
 */
export function glslTests(ex, refs, drawn, files = {}) {
  if (!drawn.images) return failAll(ex, drawn.reason, drawn.message);
  const unchanged = sameFiles(files, ex.starter);
  const verdicts = ex.scenes.map((s, k) => gradeImages(drawn.images[k], refs.images[k], refs.mistakes.map((m) => ({ ...m, image: m.images[k] })), {
    tolerance: ex.tolerance, partialCredit: ex.partialCredit, starter: refs.starter[k], blank: refs.blank?.[k] ?? null,
  }));
  return withLost(nameMistakesOf(ex, verdicts, refs, unchanged).map((v, k) => entryOf(ex, ex.scenes[k].name, v, { image: drawn.images[k], reference: refs.images[k] })), ex, files);
}

// The mistakes named across scenes, and each verdict finished. A scene the starter already
// passes (the specular term's light from behind, where Rs = 0 is right) measures no progress of
// its own: while the answer is the starter's on every scene the starter fails and passes where
// the starter passes, those scenes score 0 too, as not written yet.
function nameMistakesOf(ex, verdicts, refs, unchanged) {
  const passes = refs.starterPasses ?? [];
  const noProgress = passes.some((p) => !p) && verdicts.every((v, k) => (passes[k] ? v.pass : v.asStarter));
  const named = nameMistakes(verdicts, refs.invisible ?? [], refs.likeStarter ?? []);
  return named.map((v, k) => finish(ex, noProgress && passes[k] ? { ...v, pass: false, asStarter: true, what: 'Its picture is the reference\'s only because this scene needs nothing from the region: the starter passes it too.' } : v, unchanged));
}

/**
 * Run `calls` ([{ file, name, args, ... }]) of `modules` with `runJs`, a run that stops (a call
 * that hangs, crashes, floods) charged to the call it stopped in, the other calls of the same
 * function marked not run, and the rest run again in a fresh run. Returns a Map call -> outcome.
 */
export async function runCalls(runJs, modules, calls, what = (c) => `${c.name}`) {
  const outcomes = new Map();
  let pending = calls;
  while (pending.length) {
    const run = await runJs(modules, pending.map(({ file, name, args }) => ({ file, name, args })));
    run.outcomes.forEach((o, i) => { if (o) outcomes.set(pending[i], o); });
    if (!run.failure) break;
    const at = run.failure.call;
    const culprit = at !== null && at !== undefined ? pending[at] : null;
    const failed = stoppedOutcome(run.failure, culprit ? what(culprit) : `loading ${run.failure.loading ?? 'the module'}`);
    const next = [];
    for (const c of pending) {
      if (outcomes.has(c)) continue;
      if (c === culprit || (culprit && c.name === culprit.name && c.file === culprit.file) || (!culprit && c.file === (run.failure.loading ?? c.file))) outcomes.set(c, c === culprit || !culprit ? { ...failed } : notRun(failed));
      else next.push(c);
    }
    if (next.length === pending.length) { for (const c of next) outcomes.set(c, failed); break; }
    pending = next;
  }
  for (const c of calls) if (!outcomes.has(c)) outcomes.set(c, { error: 'not run', harness: true });
  return outcomes;
}

/** The calls of `ex`'s cases on `file`: [{ file, name, args, ex, ci, k }]. */
export const jsCalls = (ex, cases, file = ex.files[0]) => cases.flatMap((c, ci) => c.calls.map((args, k) => ({ file, name: ex.fn.name, args, ex, ci, k })));

/** Per case of `ex`, the outcome of its calls as one. */
export const perCase = (ex, cases, calls, outcomes) => cases.map((_, ci) => concatOutcomes(calls.filter((c) => c.ex === ex && c.ci === ci).sort((a, b) => a.k - b.k).map((c) => outcomes.get(c))));

/**
 * A JS exercise's references: { cases (the lab's answers), starter (its outcomes per case),
 * mistakes: [{ ...mistake, outcomes }], invisible, likeStarter }. The starter and the mistakes
 * are run with `runJs`. Throws when the lab's function, the starter or a mistake does not run.
 */
export async function jsReferences(ex, runJs) {
  let cases;
  try {
    cases = ex.cases.map((spec) => labCase(ex, spec));
  } catch (err) {
    throw new Error(`exercise ${ex.id}${/^case /.test(err.message) ? ', ' : ': '}${err.message}`);
  }
  // The starter and every mistake in one run, each module under a folder of its own (no
  // mistake id begins with _).
  const who = [{ key: '_starter', files: graded(ex, ex.starter), what: 'the starter' }, ...ex.mistakes.map((m) => ({ key: m.id, files: m.files, what: `the known mistake "${m.name}"` }))];
  const modules = {};
  const calls = who.map((w) => {
    for (const [f, text] of Object.entries(w.files)) modules[`${w.key}/${f}`] = text;
    return jsCalls(ex, cases, `${w.key}/${ex.files[0]}`);
  });
  const got = await runCalls(runJs, modules, calls.flat());
  const [starter, ...outcomes] = who.map((w, j) => {
    const bad = calls[j].map((c) => got.get(c)).find((o) => o.harness);
    if (bad) throw new Error(`exercise ${ex.id}: ${w.what} did not run: ${bad.error}`);
    return perCase(ex, cases, calls[j], got);
  });
  const mistakes = ex.mistakes.map((m, j) => ({ ...m, outcomes: outcomes[j] }));
  return { cases, starter, mistakes, ...jsIndexes(ex, cases, starter, mistakes) };
}

/** Per case, whether the starter passes, the mistakes that do not show there and those that answer as the starter does. */
function jsIndexes(ex, cases, starter, mistakes) {
  const same = (a, b) => (a.error !== undefined && b.error !== undefined) || sameValues(a, b, ex.tolerance);
  const passes = (o, c) => (c.expect === 'throws' ? o.error !== undefined : sameValues(o, c.reference, ex.tolerance));
  return { starterPasses: cases.map((c, ci) => passes(starter[ci], c)), invisible: invisibleCases(ex, cases, mistakes), likeStarter: cases.map((_, ci) => mistakes.filter((m) => same(m.outcomes[ci], starter[ci])).map((m) => m.id)) };
}

/** The tests of a JS answer: `studentOf(ci)` its outcome on case ci; `files` the student's. */
export function jsTests(ex, refs, studentOf, files = {}) {
  const unchanged = sameFiles(files, ex.starter);
  return withLost(nameMistakesOf(ex, caseVerdicts(ex, refs, studentOf), refs, unchanged).map((v, ci) => entryOf(ex, refs.cases[ci].spec.name, v)), ex, files);
}

/** How a stopped run names the call it stopped in. */
export const stoppedAt = (c) => stoppedIn(c.ex, c.ex.cases[c.ci].name);

/**
 * The scores of the untouched starter, of each known mistake and of the solution on `ex`:
 * { starter, mistakes: [{ id, name, score }], solution, max }. `solutionTests` are the graded
 * solution's (the transport draws or runs it as a student's).
 */
export function scoreTable(ex, refs, solutionTests) {
  const score = (tests) => totalOf(tests).score;
  const testsOf = (what) => (ex.kind === 'glsl'
    ? glslTests(ex, refs, { images: what === 'starter' ? refs.starter : what.images }, what === 'starter' ? ex.starter : {})
    : jsTests(ex, refs, (ci) => (what === 'starter' ? refs.starter[ci] : what.outcomes[ci]), what === 'starter' ? ex.starter : {}));
  return {
    starter: score(testsOf('starter')),
    mistakes: refs.mistakes.map((m) => ({ id: m.id, name: m.name, score: score(testsOf(m)) })),
    solution: score(solutionTests),
    max: totalOf(solutionTests).max,
  };
}

/** `npm run grade -- --table`'s markdown: a row per exercise, from grader.table()'s rows. */
export function scoreTableMarkdown(rows) {
  const lines = ['| exercise | untouched starter | each listed mistake | solution |', '| --- | --- | --- | --- |'];
  for (const r of rows) lines.push(`| \`${r.id}\` | ${r.starter} | ${r.mistakes.map((m) => `${m.id} ${m.score}`).join('; ') || '—'} | ${r.solution} / ${r.max} |`);
  return `${lines.join('\n')}\n`;
}
