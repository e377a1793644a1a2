// The grading rule for pictures, in pure code (no gl, no Node): the batch grader and the page
// make the same call, gradeImages(student, reference, mistakes, { tolerance }) -> verdict. The
// rule (wrong pixels, silhouette and interior, progress from the starter, a mistake named when
// the picture is within tolerance.match of its) is written out in docs/exercises.md, "The
// grading rule". Images are { width, height, data } RGBA bytes, row 0 at the top
// (src/gpu/pixels.js), with `coverage`, `nonFinite` and `firstNonFinite` where drawn.
import { pixelDelta, silhouetteMask } from '../../reference/errors.js';
import { withDiagnosis, progressScore } from './diagnosis.js';

const DEFAULT_TOLERANCE = Object.freeze({
  pixel: 3,          // 8-bit levels a pixel may be off: float rounding, operation order, interpolation
  neighbourhood: 1,  // 1: or off by more, but within `pixel` of a value the reference takes half a pixel away
  interior: 0.005,   // fraction of the interior that may be wrong
  silhouette: 0.05,  // fraction of the silhouette that may be wrong (coverage rounds either way there)
  // How close to a mistake's picture is "that mistake": within `pixel` on all but `fraction` of the
  // surface, leaving at most `unexplained` of the student's wrong pixels unexplained.
  match: Object.freeze({ pixel: 4, fraction: 0.01, unexplained: 0.1 }),
});

/** The tolerance with `t`'s fields over the defaults (match merged too). */
function toleranceOf(t = {}) {
  return { ...DEFAULT_TOLERANCE, ...t, match: { ...DEFAULT_TOLERANCE.match, ...(t.match ?? {}) } };
}

// Coverage of a GPU image that has none: every pixel not the background colour (give or take a
// level), as errors.js decides it.
function coverageOf(image, reference) {
  if (image.coverage) return image.coverage;
  const n = image.width * image.height;
  const out = new Uint8Array(n);
  const bg = reference.background ?? [0, 0, 0];
  const D = image.data;
  for (let k = 0; k < n; k++) {
    const o = k * 4;
    out[k] = Math.abs(D[o] - bg[0]) > 1 || Math.abs(D[o + 1] - bg[1]) > 1 || Math.abs(D[o + 2] - bg[2]) > 1 ? 1 : 0;
  }
  return out;
}

/**
 * Distance (in pixels, 3-4 chamfer / 3) from each covered pixel to the nearest uncovered one:
 * how deep inside the surface a pixel is. Uncovered pixels are 0.
 */
export function depthInside(coverage, width, height) {
  const INF = 1e9;
  const d = new Float64Array(width * height);
  for (let k = 0; k < d.length; k++) d[k] = coverage[k] ? INF : 0;
  const at = (x, y) => (x < 0 || y < 0 || x >= width || y >= height ? 0 : d[y * width + x]);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const k = y * width + x;
      if (!d[k]) continue;
      d[k] = Math.min(d[k], at(x - 1, y) + 3, at(x, y - 1) + 3, at(x - 1, y - 1) + 4, at(x + 1, y - 1) + 4);
    }
  }
  for (let y = height - 1; y >= 0; y--) {
    for (let x = width - 1; x >= 0; x--) {
      const k = y * width + x;
      if (!d[k]) continue;
      d[k] = Math.min(d[k], at(x + 1, y) + 3, at(x, y + 1) + 3, at(x + 1, y + 1) + 4, at(x - 1, y + 1) + 4);
    }
  }
  for (let k = 0; k < d.length; k++) d[k] /= 3;
  return d;
}

function summarize(delta, mask, wrong) {
  const hist = new Float64Array(256);
  let pixels = 0, bad = 0, sum = 0, max = 0;
  for (let k = 0; k < delta.length; k++) {
    if (!mask[k]) continue;
    const v = delta[k];
    pixels++; hist[v]++; sum += v;
    if (v > max) max = v;
    if (wrong[k]) bad++;
  }
  let p99 = 0;
  if (pixels) {
    const rank = Math.ceil(0.99 * pixels);
    for (let acc = 0, v = 0; v < 256; v++) { acc += hist[v]; if (acc >= rank) { p99 = v; break; } }
  }
  return { pixels, wrong: bad, max, mean: pixels ? sum / pixels : 0, p99 };
}

// Whether the student's colour at pixel k lies within `tol` of the values the reference takes
// up to half a pixel away (between its own value and the midpoints to its covered 4-neighbours),
// channel by channel, with `radius` 1 (0: no such allowance). Float differences of the same
// formula in another form (normalizing before interpolating, another order of operations)
// move a steep highlight by a fraction of a pixel, and such a pixel is right.
function nearNeighbour(S, R, rc, width, height, k, tol, radius) {
  if (radius < 1) return false;
  const x = k % width, y = (k - x) / width, o = k * 4;
  const around = [x > 0 ? k - 1 : -1, x < width - 1 ? k + 1 : -1, y > 0 ? k - width : -1, y < height - 1 ? k + width : -1];
  for (let c = 0; c < 3; c++) {
    let lo = R[o + c], hi = lo;
    for (const j of around) {
      if (j < 0 || rc[j] !== 1) continue;
      const mid = (R[o + c] + R[j * 4 + c]) / 2;
      if (mid < lo) lo = mid;
      if (mid > hi) hi = mid;
    }
    if (S[o + c] < lo - tol || S[o + c] > hi + tol) return false;
  }
  return true;
}

// The per-pixel comparison both the grade and a mistake match use.
function compare(student, reference, studentCoverage, pixelTolerance, edge, radius = 0) {
  const n = reference.width * reference.height;
  const delta = pixelDelta(student, reference);
  const rc = reference.coverage;
  const interior = new Uint8Array(n), silhouette = new Uint8Array(n), wrong = new Uint8Array(n);
  let uncovered = 0, extra = 0;
  for (let k = 0; k < n; k++) {
    const r = rc[k] === 1, a = studentCoverage[k] === 1;
    if (!r && !a) continue;
    if (edge[k] || r !== a) silhouette[k] = 1; else interior[k] = 1;
    if (r !== a) { wrong[k] = 1; if (r) uncovered++; else extra++; } else if (delta[k] > pixelTolerance && !(radius > 0 && nearNeighbour(student.data, reference.data, rc, reference.width, reference.height, k, pixelTolerance, radius))) wrong[k] = 1;
  }
  return { delta, interior, silhouette, wrong, uncovered, extra };
}

// The reference's silhouette and depth, the same for every answer: kept with its coverage.
const referenceMasks = new WeakMap();
function masksOf(reference) {
  let m = referenceMasks.get(reference.coverage);
  if (!m) {
    const { width, height, coverage } = reference;
    m = { edge: silhouetteMask(coverage, width, height), depth: null };
    referenceMasks.set(coverage, m);
  }
  return m;
}
const depthOf = (reference) => {
  const m = masksOf(reference);
  m.depth ??= depthInside(reference.coverage, reference.width, reference.height);
  return m.depth;
};

// The starter's wrong pixels on a scene, the same for every answer: kept with the starter's picture.
const starterMasks = new WeakMap();
function starterWrongMask(starter, reference, t, edge) {
  const kept = starterMasks.get(starter);
  if (kept && kept.reference === reference && kept.pixel === t.pixel && kept.neighbourhood === t.neighbourhood) return kept.wrong;
  const { wrong } = compare(starter, reference, coverageOf(starter, reference), t.pixel, edge, t.neighbourhood);
  starterMasks.set(starter, { reference, pixel: t.pixel, neighbourhood: t.neighbourhood, wrong });
  return wrong;
}

// Whether the student's picture is `other`'s (the starter's, a blank answer's) within tolerance.match.
function within(student, sc, other, reference, t, edge) {
  const same = compare(student, { ...other, coverage: coverageOf(other, reference) }, sc, t.match.pixel, edge);
  let differ = 0, covered = 0;
  for (let k = 0; k < same.wrong.length; k++) { if (same.interior[k] || same.silhouette[k]) covered++; if (same.wrong[k]) differ++; }
  return differ <= t.match.fraction * Math.max(1, covered);
}

const passes = (m, t) => m.interior.wrong <= t.interior * m.interior.pixels && m.silhouette.wrong <= t.silhouette * m.silhouette.pixels;

const pct = (x) => (x >= 0.995 ? '100%' : x >= 0.1 ? `${Math.round(x * 100)}%` : x >= 0.001 ? `${(x * 100).toFixed(1)}%` : `${(x * 100).toFixed(2)}%`);

// Where the wrong pixels are, in words, from the masks of compare().
function describeWhere(c, student, reference, depth) {
  const n = c.wrong.length;
  let wrongInterior = 0, wrongSilhouette = 0, rim = 0, brighter = 0, darker = 0, deltaSum = 0, deltaMax = 0, maxDepth = 0;
  for (let k = 0; k < n; k++) if (depth[k] > maxDepth) maxDepth = depth[k];
  // The rim: the outer fifth of the surface's depth (at least two pixels).
  const rimDepth = Math.max(2, 0.2 * maxDepth);
  const S = student.data, R = reference.data;
  for (let k = 0; k < n; k++) {
    if (!c.wrong[k]) continue;
    if (c.silhouette[k]) wrongSilhouette++; else wrongInterior++;
    if (c.silhouette[k] || depth[k] <= rimDepth) rim++;
    const o = k * 4;
    const d = (S[o] + S[o + 1] + S[o + 2] - R[o] - R[o + 1] - R[o + 2]) / 3;
    if (d > 0) brighter++; else if (d < 0) darker++;
    deltaSum += c.delta[k];
    if (c.delta[k] > deltaMax) deltaMax = c.delta[k];
  }
  const wrong = wrongInterior + wrongSilhouette;
  if (!wrong) return { region: 'none', text: 'no pixel is off by more than the tolerance', rimFraction: 0 };
  const rimFraction = rim / wrong;
  const region = wrongSilhouette > wrongInterior ? 'silhouette' : rimFraction > 0.8 ? 'rim' : 'interior';
  const tone = brighter > 2 * darker ? 'too bright' : darker > 2 * brighter ? 'too dark' : 'off (brighter in places, darker in others)';
  const regionText = region === 'silhouette'
    ? 'on the silhouette (the outline of the surface)'
    : region === 'rim' ? 'near the silhouette (the rim of the surface)' : 'in the interior of the surface';
  return {
    region,
    rimFraction,
    brighter, darker,
    text: `mostly ${regionText}, ${tone} by up to ${deltaMax}/255 (mean ${(deltaSum / wrong).toFixed(1)}/255 where wrong)`,
  };
}

/**
 * Grade one picture. Returns a plain, JSON-ready verdict:
 * { pass, score, reason, message, diagnosis, where, measures }.
 */
export function gradeImages(student, reference, mistakes = [], { tolerance, partialCredit = true, starter = null, blank = null } = {}) {
  const t = toleranceOf(tolerance);
  if (!reference.coverage) throw new Error('gradeImages: the reference has no coverage');
  if (student.width !== reference.width || student.height !== reference.height) {
    return {
      pass: false, score: 0, reason: 'size', diagnosis: null, where: null, measures: null,
      message: `the picture is ${student.width}x${student.height}, the reference ${reference.width}x${reference.height}`,
    };
  }
  const { edge } = masksOf(reference);
  const sc = coverageOf(student, reference);
  const c = compare(student, reference, sc, t.pixel, edge, t.neighbourhood);
  const interior = summarize(c.delta, c.interior, c.wrong);
  const silhouette = summarize(c.delta, c.silhouette, c.wrong);
  const surface = interior.pixels + silhouette.pixels;
  const wrong = interior.wrong + silhouette.wrong;
  const measures = {
    surface, wrong, wrongFraction: surface ? wrong / surface : 0,
    interior, silhouette, uncovered: c.uncovered, extra: c.extra, nonFinite: student.nonFinite ?? 0,
  };
  const pass = passes({ interior, silhouette }, t) && !(student.nonFinite > 0);
  const right = surface ? 1 - wrong / surface : 1;
  if (student.nonFinite > 0) {
    const at = student.firstNonFinite ? ` (the first at x = ${student.firstNonFinite[0]}, y = ${student.firstNonFinite[1]} from the top left)` : '';
    return {
      pass: false, score: 0, reason: 'non-finite', diagnosis: null, where: null, measures,
      message: `the shader's colour is NaN or infinite at ${student.nonFinite} pixel${student.nonFinite === 1 ? '' : 's'}${at}: a division by zero, the square root or pow of a negative number, or normalize of a zero vector. Such a colour has no defined 8-bit value, so this scene scores 0.`,
    };
  }
  if (pass) {
    return {
      pass: true, score: 1, reason: null, diagnosis: null, where: null, measures,
      message: `matches the reference: ${pct(right)} of the surface within ${t.pixel}/255`,
    };
  }

  // A failing scene: its progress from the starter, over every pixel either picture or the reference covers.
  let starterWrong = 0, gained = 0, broken = 0, asStarter = false;
  if (starter) {
    const sw = starterWrongMask(starter, reference, t, edge);
    for (let k = 0; k < sw.length; k++) {
      if (sw[k]) { starterWrong++; if (!c.wrong[k]) gained++; } else if (c.wrong[k]) broken++;
    }
    asStarter = within(student, sc, starter, reference, t, edge);
  } else {
    starterWrong = surface; gained = surface - wrong;
  }
  measures.progress = { starterWrong, gained, broken };
  const asBlank = !asStarter && Boolean(blank) && within(student, sc, blank, reference, t, edge);

  // The known mistakes whose pictures the student's matches: within tolerance.match of it, and
  // explaining (matching there too) nearly all of the pixels where the student is wrong.
  const matches = [];
  let nearest = null;
  for (const m of mistakes) {
    if (!m.image) continue;
    const mc = compare(student, m.image.coverage ? m.image : { ...m.image, coverage: reference.coverage }, sc, t.match.pixel, edge);
    const mi = summarize(mc.delta, mc.interior, mc.wrong);
    const ms = summarize(mc.delta, mc.silhouette, mc.wrong);
    const fraction = (mi.wrong + ms.wrong) / Math.max(1, mi.pixels + ms.pixels);
    let unexplained = 0;
    for (let k = 0; k < c.wrong.length; k++) if (c.wrong[k] && mc.wrong[k]) unexplained++;
    // The nearest mistake (for the hint): the closest of those that explain most of the error.
    if (unexplained <= 0.5 * wrong && (!nearest || fraction < nearest.fraction)) nearest = { id: m.id, fraction };
    if (fraction > t.match.fraction) continue;
    if (unexplained > t.match.unexplained * wrong) continue;
    const mean = (mi.mean * mi.pixels + ms.mean * ms.pixels) / Math.max(1, mi.pixels + ms.pixels);
    matches.push({ id: m.id, name: m.name, slide: m.slide ?? null, explain: m.explain ?? null, fraction, mean });
  }
  matches.sort((a, b) => a.fraction - b.fraction || a.mean - b.mean);

  const where = describeWhere(c, student, reference, depthOf(reference));
  const covered = reference.coverage.reduce((a, b) => a + b, 0);
  const coverageNote = c.uncovered > 0.5 * covered
    ? ` Your shader leaves ${pct(c.uncovered / Math.max(1, covered))} of the surface undrawn (a discard, or a gl_Position off the screen).`
    : c.uncovered ? ` ${c.uncovered} pixel${c.uncovered === 1 ? '' : 's'} of the surface ${c.uncovered === 1 ? 'is' : 'are'} not drawn.` : '';
  const extraNote = c.extra ? ` ${c.extra} pixel${c.extra === 1 ? '' : 's'} outside the surface ${c.extra === 1 ? 'is' : 'are'} drawn.` : '';
  const what = `Wrong on ${pct(measures.wrongFraction)} of the surface (${wrong} of ${surface} pixels off by more than ${t.pixel}/255), ${where.text}.${coverageNote}${extraNote}`;
  return withDiagnosis({
    pass: false,
    score: partialCredit ? progressScore(gained, broken, starterWrong) : 0,
    reason: 'differs',
    asStarter, asBlank, nearest,
    diagnosis: null, matches, where, measures, what,
  }, asStarter || asBlank ? null : matches[0] ?? null);
}

/**
 * The ids of the mistakes whose picture would pass as the reference on this scene (where a
 * mistake does not show): for nameMistakes on the scenes a student passes.
 */
export function invisibleMistakes(reference, mistakes, { tolerance } = {}) {
  const t = toleranceOf(tolerance);
  return mistakes.filter((m) => m.image && gradeImages(m.image, reference, [], { tolerance: t }).pass).map((m) => m.id);
}

/**
 * The difference map of a graded picture: black where right, red to yellow to white with Δ
 * (white at `scale`, default 64 levels), and blue where one picture covers a pixel the other
 * does not. An image { width, height, data }.
 */
export function differenceImage(student, reference, { scale = 64, tolerance } = {}) {
  const t = toleranceOf(tolerance);
  const n = reference.width * reference.height;
  const sc = coverageOf(student, reference);
  const rc = reference.coverage;
  const { delta, wrong } = compare(student, reference, sc, t.pixel, new Uint8Array(n), t.neighbourhood);
  const data = new Uint8Array(n * 4);
  for (let k = 0; k < n; k++) {
    const o = k * 4;
    data[o + 3] = 255;
    if ((rc[k] === 1) !== (sc[k] === 1)) { data[o] = 40; data[o + 1] = 90; data[o + 2] = 255; continue; }
    if (!wrong[k]) {
      // Within tolerance: a faint grey where the surface is, so its shape stays visible.
      if (rc[k]) { data[o] = 24; data[o + 1] = 24; data[o + 2] = 24; }
      continue;
    }
    const u = Math.min(delta[k] / scale, 1) * 3;
    data[o] = Math.round(255 * Math.min(Math.max(u, 0.35), 1));
    data[o + 1] = Math.round(255 * Math.min(Math.max(u - 1, 0), 1));
    data[o + 2] = Math.round(255 * Math.min(Math.max(u - 2, 0), 1));
  }
  return { width: reference.width, height: reference.height, data };
}
