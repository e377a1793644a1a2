// An exercise's description (exercises/<id>/exercise.json), checked and completed in pure code:
// the batch grader reads it from disk, the page from its bundle, and both get the same object.
// A bad field stops with a message that names it, as the scene reader's do.
import { readScene } from '../../scene/scene.js';
import { PITFALL_NAMES } from '../../shading/program-features.js';
import { findRegions, replaceRegion, withLabRegions } from './regions.js';
import { roundPoints } from './points.js';

const KEYS = ['title', 'order', 'lecture', 'kind', 'files', 'region', 'task', 'hints', 'points', 'partialCredit', 'tolerance', 'scenes', 'function', 'cases', 'mistakes'];
const ID = /^[a-z0-9][a-z0-9-]*$/;

export class ExerciseError extends Error {
  constructor(source, field, message) {
    super(`${source}${field ? `: ${field}` : ''}: ${message}`);
    this.name = 'ExerciseError';
    this.field = field;
  }
}

function suggest(key, allowed) {
  const k = key.toLowerCase();
  return allowed.find((a) => a.toLowerCase() === k || a.toLowerCase().startsWith(k.slice(0, 4))) ?? null;
}

// The checks every part of the reader shares: `fail` throws the error naming the field, `text`
// returns a non-empty string (or '' where optional).
function checker(source) {
  const fail = (field, message) => { throw new ExerciseError(source, field, message); };
  const text = (v, field, optional = false) => {
    if (v === undefined && optional) return '';
    if (typeof v !== 'string' || !v.trim()) fail(field, 'expected a non-empty string');
    return v;
  };
  return { source, fail, text };
}

// exercise.json, as readExercise reads it:
// {
//   "title": "The diffuse term",            shown to the student
//   "order": 1,                             lecture order (--list sorts by it)
//   "lecture": "Phong Reflection Model: Diffuse Reflection",   the section it practises
//   "kind": "glsl" | "js",
//   "files": ["phong-reflection.glsl"],     what the student writes: the lab's shaders/<file> or src/<file>
//   "region": "diffuse",                    the region of those files the student writes (default: the id)
//   "task": "...",                          what to write, in a few sentences
//   "hints": ["...", { "text": "...", "mistakes": ["id"], "where": ["rim"], "unwritten": true }],
//   "points": 10,                           split evenly over the scenes (or cases)
//   "partialCredit": true,                  a failing scene earns its progress from the starter (src/grade/core/grade-images.js)
//   "tolerance": { "pixel": 3, ... },       see src/grade/core/grade-images.js (GLSL) or grade-values.js (JS)
//   GLSL: "scenes": [{ "name", "why", "scene": { a scene file's JSON }, "width", "height" }]
//   JS:   "function": { "name": "faceNormals", "args": "mesh" | "camera", "item": 3, "per": "triangle" },
//         "cases": [{ "name", "why", ...see js-cases.js }]
//   "mistakes": [{ "id", "name", "slide", "explain", and "pitfall": "noMax" (a pitfall program of the
//                  renderer) and/or "variant": { "file": "mistakes/x.glsl" } (that region's body) }]
// }
// Beside it, stub/<file> holds the starter's body of the region (exerciseTexts below).
/**
 * Check and complete an exercise.json object. `id` is its folder's name. Returns a new object
 * { id, title, order, lecture, kind, files, task, hints, hintFor, points, partialCredit, tolerance,
 *   scenes | (fn, cases), mistakes }.
 */
export function readExercise(raw, { id, source = `exercises/${id}/exercise.json` } = {}) {
  const c = checker(source);
  const { fail, text } = c;
  if (!ID.test(id ?? '')) fail(null, `the folder name "${id}" is not an exercise id (lower-case letters, digits and -)`);
  if (raw === null || typeof raw !== 'object' || Array.isArray(raw)) fail(null, 'expected a JSON object');
  for (const key of Object.keys(raw)) {
    if (!KEYS.includes(key)) { const s = suggest(key, KEYS); fail(key, `unknown key${s ? ` (did you mean "${s}"?)` : ''}; allowed: ${KEYS.join(', ')}`); }
  }
  const kind = raw.kind;
  if (kind !== 'glsl' && kind !== 'js') fail('kind', `expected "glsl" or "js", got ${JSON.stringify(kind)}`);
  if (!Array.isArray(raw.files) || raw.files.length === 0) fail('files', 'expected a list of the file names the student writes');
  raw.files.forEach((f, k) => {
    if (typeof f !== 'string' || !/^[A-Za-z0-9][A-Za-z0-9._-]*$/.test(f) || f.includes('..')) fail(`files[${k}]`, `"${f}" is not a plain file name (no folders)`);
    if (kind === 'js' && !/\.m?js$/.test(f)) fail(`files[${k}]`, `a JS exercise's file ends in .js or .mjs, got "${f}"`);
  });
  const points = raw.points === undefined ? 10 : raw.points;
  if (typeof points !== 'number' || !(points > 0) || !Number.isFinite(points)) fail('points', `expected a positive number, got ${JSON.stringify(raw.points)}`);
  const order = raw.order === undefined ? 1000 : raw.order;
  if (typeof order !== 'number' || !Number.isFinite(order)) fail('order', 'expected a number');
  const tolerance = raw.tolerance ?? {};
  if (typeof tolerance !== 'object' || Array.isArray(tolerance)) fail('tolerance', 'expected an object');
  for (const [k, v] of Object.entries(tolerance)) {
    if (k === 'match') continue;
    if (typeof v !== 'number' || !(v >= 0)) fail(`tolerance.${k}`, `expected a number >= 0, got ${JSON.stringify(v)}`);
  }
  const region = raw.region === undefined ? id : raw.region;
  if (typeof region !== 'string' || !ID.test(region)) fail('region', `expected the id of a region of the lab's files (lower-case letters, digits and -), got ${JSON.stringify(raw.region)}`);
  const { hints, hintFor } = readHints(raw, c);

  const out = {
    id,
    title: text(raw.title, 'title'),
    order,
    lecture: text(raw.lecture, 'lecture'),
    kind,
    files: [...raw.files],
    region,
    task: text(raw.task, 'task'),
    hints,
    hintFor,
    points,
    partialCredit: raw.partialCredit === undefined ? true : Boolean(raw.partialCredit),
    tolerance: { ...tolerance },
  };
  if (kind === 'glsl') out.scenes = readScenes(raw.scenes, c);
  else Object.assign(out, readFunction(raw, c));
  out.mistakes = readMistakes(raw.mistakes ?? [], kind, out.files, c);
  return out;
}

// A hint is its text, or { text, mistakes, where, unwritten, blank }: shown with a failing
// verdict whose answer is nearest one of `mistakes`, wrong mostly `where` (silhouette, rim,
// interior), still the starter's (`unwritten`), or one that gives nothing (`blank`: the region
// at 0, src/grade/core/grade.js blankFiles); a plain hint is shown when no linked one fits.
function readHints(raw, { fail, text }) {
  const rawHints = raw.hints ?? [];
  if (!Array.isArray(rawHints)) fail('hints', 'expected a list of hints (strings, or { "text", "mistakes", "where", "unwritten", "blank" })');
  const mistakeIds = Array.isArray(raw.mistakes) ? raw.mistakes.map((m) => m?.id) : [];
  const hintFor = rawHints.map((h, k) => {
    const f = `hints[${k}]`;
    if (typeof h === 'string') return {};
    if (h === null || typeof h !== 'object' || Array.isArray(h)) fail(f, 'expected a string or { "text", "mistakes", "where", "unwritten", "blank" }');
    for (const key of Object.keys(h)) if (!['text', 'mistakes', 'where', 'unwritten', 'blank'].includes(key)) fail(`${f}.${key}`, 'unknown key; allowed: text, mistakes, where, unwritten, blank');
    text(h.text, `${f}.text`);
    const out = {};
    if (h.mistakes !== undefined) {
      if (!Array.isArray(h.mistakes) || !h.mistakes.length) fail(`${f}.mistakes`, 'expected a list of mistake ids');
      h.mistakes.forEach((id, j) => { if (!mistakeIds.includes(id)) fail(`${f}.mistakes[${j}]`, `no mistake "${id}" in this exercise (${mistakeIds.join(', ') || 'it has none'})`); });
      out.mistakes = [...h.mistakes];
    }
    if (h.where !== undefined) {
      if (!Array.isArray(h.where) || !h.where.length || h.where.some((w) => !['silhouette', 'rim', 'interior'].includes(w))) fail(`${f}.where`, 'expected a list of "silhouette", "rim", "interior"');
      out.where = [...h.where];
    }
    for (const flag of ['unwritten', 'blank']) {
      if (h[flag] === undefined) continue;
      if (typeof h[flag] !== 'boolean') fail(`${f}.${flag}`, 'expected true or false');
      if (h[flag]) out[flag] = true;
    }
    return out;
  });
  return { hints: rawHints.map((h) => (typeof h === 'string' ? h : h.text)), hintFor };
}

// A GLSL exercise's scenes, each read by the scene reader and named once.
function readScenes(scenes, { source, fail, text }) {
  if (!Array.isArray(scenes) || scenes.length < 1) fail('scenes', 'expected a list of the scenes the exercise is graded on');
  const names = new Set();
  return scenes.map((s, k) => {
    const f = `scenes[${k}]`;
    if (s === null || typeof s !== 'object') fail(f, 'expected an object');
    for (const key of Object.keys(s)) if (!['name', 'why', 'scene', 'width', 'height'].includes(key)) fail(`${f}.${key}`, 'unknown key; allowed: name, why, scene, width, height');
    const name = text(s.name, `${f}.name`);
    if (names.has(name)) fail(`${f}.name`, `"${name}" is used twice`);
    names.add(name);
    let scene;
    try {
      scene = readScene(s.scene, { source: `${source}: ${f}.scene` });
    } catch (err) {
      throw new ExerciseError(source, `${f}.scene`, err.reason ? `${err.field}: ${err.reason}` : err.message);
    }
    if (scene.mesh.obj) fail(`${f}.scene.mesh`, 'exercise scenes use the lab\'s shapes (sphere, cube, torus, ellipsoid, teapot), not OBJ files');
    const size = (v, field) => {
      if (v === undefined) return 96;
      if (!Number.isInteger(v) || v < 8 || v > 1024) fail(field, `expected an integer from 8 to 1024, got ${JSON.stringify(v)}`);
      return v;
    };
    return { name, why: text(s.why, `${f}.why`, true), scene, width: size(s.width, `${f}.width`), height: size(s.height, `${f}.height`) };
  });
}

// A JS exercise's function and cases: { fn, cases }.
function readFunction(raw, { fail, text }) {
  const fn = raw.function;
  if (!fn || typeof fn !== 'object') fail('function', 'expected { "name", "args": "mesh" | "camera", "item", "per" }');
  if (typeof fn.name !== 'string' || !/^[A-Za-z_$][\w$]*$/.test(fn.name)) fail('function.name', 'expected the exported function\'s name');
  if (!['mesh', 'camera'].includes(fn.args)) fail('function.args', `expected "mesh" (called with positions, cells) or "camera" (eye, at, up), got ${JSON.stringify(fn.args)}`);
  if (!Number.isInteger(fn.item) || fn.item < 1) fail('function.item', 'expected how many numbers make one result (3 for a normal, 16 for a matrix)');
  if (!Array.isArray(raw.cases) || raw.cases.length < 1) fail('cases', 'expected a list of cases');
  const names = new Set();
  const cases = raw.cases.map((c, k) => {
    const f = `cases[${k}]`;
    if (c === null || typeof c !== 'object') fail(f, 'expected an object');
    const name = text(c.name, `${f}.name`);
    if (names.has(name)) fail(`${f}.name`, `"${name}" is used twice`);
    names.add(name);
    if (c.expect !== undefined && c.expect !== 'throws') fail(`${f}.expect`, 'the only expectation to write down is "throws"');
    return { ...c, why: c.why ?? '' };
  });
  return { fn: { name: fn.name, args: fn.args, item: fn.item, per: typeof fn.per === 'string' ? fn.per : 'result' }, cases };
}

// The known mistakes, each drawn by a pitfall program (GLSL) and/or a variant of the region.
function readMistakes(raw, kind, files, { fail, text }) {
  if (!Array.isArray(raw)) fail('mistakes', 'expected a list');
  const ids = new Set();
  return raw.map((m, k) => {
    const f = `mistakes[${k}]`;
    if (m === null || typeof m !== 'object') fail(f, 'expected an object');
    for (const key of Object.keys(m)) if (!['id', 'name', 'slide', 'explain', 'pitfall', 'variant'].includes(key)) fail(`${f}.${key}`, 'unknown key; allowed: id, name, slide, explain, pitfall, variant');
    if (typeof m.id !== 'string' || !/^[A-Za-z][\w-]*$/.test(m.id)) fail(`${f}.id`, 'expected an identifier');
    if (ids.has(m.id)) fail(`${f}.id`, `"${m.id}" is used twice`);
    ids.add(m.id);
    if (m.pitfall !== undefined) {
      if (kind !== 'glsl') fail(`${f}.pitfall`, 'pitfall programs exist for GLSL exercises only');
      if (!PITFALL_NAMES.includes(m.pitfall)) fail(`${f}.pitfall`, `expected one of ${PITFALL_NAMES.join(', ')}, got ${JSON.stringify(m.pitfall)}`);
    }
    if (m.variant !== undefined) {
      if (typeof m.variant !== 'object' || Array.isArray(m.variant) || !Object.keys(m.variant).length) fail(`${f}.variant`, 'expected { "<file the student writes>": "mistakes/<file>" }');
      for (const [file, body] of Object.entries(m.variant)) {
        if (!files.includes(file)) fail(`${f}.variant`, `"${file}" is not one of the exercise's files (${files.join(', ')})`);
        if (typeof body !== 'string' || !/^mistakes\/[A-Za-z0-9._-]+$/.test(body)) fail(`${f}.variant.${file}`, 'expected a path "mistakes/<file>"');
      }
    }
    if (m.pitfall === undefined && m.variant === undefined) fail(f, 'a mistake needs a "pitfall" or a "variant" that draws it');
    return { id: m.id, name: text(m.name, `${f}.name`), slide: text(m.slide, `${f}.slide`, true), explain: text(m.explain, `${f}.explain`, true), pitfall: m.pitfall ?? null, variant: m.variant ? { ...m.variant } : null };
  });
}

/** Points of each scene (or case): the exercise's points split evenly, in hundredths. */
export function pointsEach(exercise) {
  const n = exercise.kind === 'glsl' ? exercise.scenes.length : exercise.cases.length;
  return roundPoints(exercise.points / n);
}

// The lab's JS modules an exercise may grade, by the name a student hands in.
const LAB_MODULES = { 'normals.js': 'src/mesh/normals.js', 'camera.js': 'src/camera/camera.js' };

/** Where the lab keeps a file an exercise grades: its shaders, or its JS modules. */
export function labPath(kind, file) {
  return kind === 'glsl' ? `shaders/${file}` : LAB_MODULES[file] ?? `src/${file}`;
}

/**
 * The texts of exercises, made from the lab's own files by their regions (src/grade/core/regions.js):
 *   solution: { file: text }  the lab's file (a full-score submission)
 *   starter:  { file: text }  the lab's file with EVERY region stubbed: this exercise's with its
 *                             stub, the others with theirs, so that no starter shows another
 *                             exercise's answer
 *   given:    [region]        the other regions of its files whose exercises come before it in
 *                             lecture order: the grader puts the lab's code back there (gradedFiles)
 *   mistakes[k].files         the lab's file with this exercise's region replaced by the variant
 * `parts`: [{ exercise (readExercise's), source, stubs: { file: body }, variants: { mistakeId:
 * { file: body } } }]; `lab`: { "shaders/x" | "src/x": text }; `stubs`: { region: { file: body } }
 * and `orders`: { region: order } for regions no exercise in `parts` writes (a course's folder
 * beside the lab's exercises).
 * Returns the exercises, completed, in lecture order. Throws an ExerciseError naming the file.
 */
export function exerciseTexts(parts, lab, { stubs: extra = {}, orders = {} } = {}) {
  const stubOf = new Map();
  const orderOf = new Map(Object.entries(orders));
  for (const { exercise: ex } of parts) orderOf.set(ex.region, ex.order);
  const give = (region, file, body) => { if (!stubOf.has(`${region}|${file}`)) stubOf.set(`${region}|${file}`, body); };
  for (const { exercise: ex, source, stubs } of parts) {
    for (const f of Object.keys(stubs)) if (!ex.files.includes(f)) throw new ExerciseError(source, `stub/${f}`, `"${f}" is not one of the exercise's files (${ex.files.join(', ')}): a stub is the starter's body of the region in one of them`);
    ex.files.forEach((f, k) => { if (typeof stubs[f] !== 'string') throw new ExerciseError(source, `files[${k}]`, `no stub/${f}: the starter's body of the region "${ex.region}" in ${f} (a TODO that compiles is enough)`); });
  }
  for (const { exercise: ex, stubs } of parts) for (const f of ex.files) give(ex.region, f, stubs[f]);
  for (const [region, files] of Object.entries(extra)) for (const [f, body] of Object.entries(files)) give(region, f, body);

  const out = parts.map(({ exercise: ex, source, stubs, variants }) => {
    ex.starter = {};
    ex.solution = {};
    const given = new Set();
    ex.files.forEach((f, k) => {
      const where = labPath(ex.kind, f);
      const text = lab[where];
      if (typeof text !== 'string') throw new ExerciseError(source, `files[${k}]`, `the lab has no ${where} to make the exercise's ${f} from`);
      const regions = findRegions(text, where);
      if (!regions.some((r) => r.id === ex.region)) throw new ExerciseError(source, ex.region === ex.id ? `files[${k}]` : 'region', `the lab's ${where} has no region "${ex.region}" (a "// ---- YOUR CODE (${ex.region})" line and its "// ---- END OF YOUR CODE (${ex.region}) ----")`);
      let starter = text;
      for (const id of [...new Set(regions.map((r) => r.id))]) {
        const body = id === ex.region ? stubs[f] : stubOf.get(`${id}|${f}`);
        if (id !== ex.region && orderOf.get(id) < ex.order) given.add(id);
        if (body === undefined) throw new ExerciseError(source, `files[${k}]`, `the lab's ${where} has a region "${id}" that no exercise gives a stub for (exercises/${id}/stub/${f}), so the starter would show its answer`);
        try {
          starter = replaceRegion(starter, id, body, where);
        } catch (err) {
          throw new ExerciseError(source, id === ex.region ? `stub/${f}` : `files[${k}]`, `${id === ex.region ? '' : `the stub of region "${id}": `}${err.message}`);
        }
      }
      ex.solution[f] = text;
      ex.starter[f] = starter;
    });
    ex.given = [...given];
    for (const [k, m] of ex.mistakes.entries()) {
      m.files = {};
      for (const [f, body] of Object.entries(variants[m.id] ?? {})) {
        try {
          m.files[f] = replaceRegion(ex.solution[f], ex.region, body, labPath(ex.kind, f));
        } catch (err) {
          throw new ExerciseError(source, `mistakes[${k}].variant.${f}`, `${m.variant[f]}: ${err.message}`);
        }
      }
    }
    return ex;
  });
  return out.sort((a, b) => a.order - b.order || (a.id < b.id ? -1 : 1));
}

/**
 * What the grader draws or runs for exercise `ex` from a student's `files` ({ name: text }):
 * each of the exercise's files with the regions of the exercises before it (ex.given) put back
 * as the lab has them (regions.js withLabRegions), so that the student is graded on this
 * exercise's region, their starter's stubs of the earlier ones cost nothing, and no later
 * exercise's answer is theirs to call (face-normals cannot call the lab's vertexNormals). The
 * exercises' scenes never run a later exercise's region (tests/grade/exercises.test.js: the
 * lab's answer written into the starter scores full). Apply it to every file drawn as the
 * student's, the starter's too; the solution and the mistakes' files come out unchanged.
 * Returns { files, lines, lost }: lines[name][k] is the student's line (1-based) of line k + 1 of
 * files[name] (their region's marker line for a line put back from the lab): a compiler's or a
 * stack trace's line goes through it, e.g. as the line tagFiles writes into each line's tag;
 * lost, [{ file, id }], the earlier regions left as the student wrote them for want of markers.
 */
export function gradedFiles(ex, files) {
  const out = { ...files };
  const lines = {};
  const lost = [];
  for (const f of ex.files) {
    if (typeof files[f] !== 'string' || typeof ex.solution?.[f] !== 'string') continue;
    const r = withLabRegions(files[f], ex.solution[f], ex.given ?? []);
    out[f] = r.text;
    lines[f] = r.lines;
    for (const id of r.lost) lost.push({ file: f, id });
  }
  return { files: out, lines, lost };
}
