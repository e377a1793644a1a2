// A submission as the batch grader reads it from disk: a folder (or a .json file of its files,
// what the page's Practice mode downloads), and the names the batch gives each one.
//
// Students upload their files in the layouts they have at hand: at the top of the folder, inside
// one folder (a zipped folder: alice/phong.frag), or under shaders/ and src/ as in the lab's
// repository (shaders/phong.frag, src/mesh/normals.js), or one folder down and then shaders/ or src/.
// Each file is looked for in all the places its layout allows; the same file in two of them is
// an error naming both, since grading either would be a guess.
import { lstat, readFile, readdir } from 'node:fs/promises';
import path from 'node:path';
import { JS_SIZE_LIMIT } from '../core/js-exercise.js';
import { SHADER_SIZE_LIMIT } from '../core/glsl-text.js';
import { labPath } from '../core/exercise.js';

const JSON_SUBMISSION_LIMIT = 4 * 1024 * 1024;

// The repository's own folders: a file may sit at the top or in one of these.
const LAB_FOLDERS = ['shaders', 'src'];
// What archivers and editors add beside a student's files: never the folder that holds them.
const JUNK = (name) => name.startsWith('.') || name === '__MACOSX';

/**
 * The folder a submission's files are in: `where` itself, or the one folder it holds when it
 * holds nothing else of use (no file sought, no shaders/ or src/ beside it).
 */
async function rootOf(where, names) {
  const entries = (await readdir(where, { withFileTypes: true })).filter((e) => !JUNK(e.name));
  if (entries.some((e) => names.includes(e.name) || LAB_FOLDERS.includes(e.name))) return where;
  const dirs = entries.filter((e) => e.isDirectory());
  if (dirs.length === 1 && entries.every((e) => e.isDirectory() || !/\.(glsl|vert|frag|m?js)$/.test(e.name))) return path.join(where, dirs[0].name);
  return where;
}

async function readOne(file, n) {
  const f = await lstat(file).catch(() => null);
  const limit = n.endsWith('.js') || n.endsWith('.mjs') ? JS_SIZE_LIMIT : SHADER_SIZE_LIMIT;
  if (f.isSymbolicLink()) return { problem: `${n} is a symbolic link; submit the file itself` };
  if (!f.isFile()) return { problem: `${n} is not a file` };
  if (f.size > limit) return { problem: `${n} is ${f.size.toLocaleString('en-US')} bytes; a submitted file may have at most ${limit.toLocaleString('en-US')}` };
  const buf = await readFile(file);
  const t = buf.toString('utf8');
  return t.includes('\uFFFD') && !buf.includes(Buffer.from('\uFFFD')) ? { problem: `${n} is not UTF-8 text` } : { text: t.replace(/\r\n/g, '\n') };
}

/**
 * Read the files a submission may hold: `where` is a folder, or a .json file
 * { "files": { "name": "text" } }. Only `names` are read; each is { text, at } (at: where it
 * was found, relative to `where`) or { problem } (missing, found twice, a link, too large, not
 * text).
 */
export async function readSubmission(where, names) {
  const files = {};
  const s = await lstat(where).catch(() => null);
  if (!s) throw new Error(`no submission at ${where}`);
  if (s.isFile() && where.endsWith('.json')) {
    if (s.size > JSON_SUBMISSION_LIMIT) throw new Error(`${where} is ${s.size} bytes; a submission file may have at most ${JSON_SUBMISSION_LIMIT}`);
    let doc;
    try { doc = JSON.parse(await readFile(where, 'utf8')); } catch (err) { throw new Error(`${where}: not valid JSON: ${err.message}`); }
    const given = doc?.files;
    if (!given || typeof given !== 'object') throw new Error(`${where}: expected { "files": { "<name>": "<text>" } }`);
    for (const n of names) {
      if (!Object.hasOwn(given, n)) files[n] = { problem: 'missing' };
      else if (typeof given[n] !== 'string') files[n] = { problem: `${n} is not text` };
      else files[n] = { text: given[n].replace(/\r\n/g, '\n'), at: n };
    }
    return files;
  }
  if (!s.isDirectory()) throw new Error(`${where} is neither a folder nor a .json submission file`);
  const root = await rootOf(where, names);
  for (const n of names) {
    const found = [];
    const home = path.dirname(labPath(/\.m?js$/.test(n) ? 'js' : 'glsl', n));
    for (const dir of new Set(['', ...LAB_FOLDERS, home])) {
      const file = path.join(root, dir, n);
      if (await lstat(file).catch(() => null)) found.push(file);
    }
    const shown = found.map((f) => path.relative(where, f).split(path.sep).join('/'));
    if (!found.length) files[n] = { problem: 'missing' };
    else if (found.length > 1) files[n] = { problem: `${n} is in the submission twice, as ${shown.join(' and ')}: keep the one to be graded and remove the other` };
    else files[n] = { ...(await readOne(found[0], n)), at: shown[0] };
  }
  return files;
}

/**
 * Submissions from paths: names from the folder (or file) names, made unique (a second
 * `alice` is `alice-2`, never a name another submission already has).
 */
export function submissionsFrom(paths) {
  const bases = paths.map((p) => path.basename(path.resolve(p)).replace(/\.json$/, '') || 'submission');
  return uniqueNames(bases).map((name, k) => ({ name, path: path.resolve(paths[k]) }));
}

/**
 * `names` made unique: the first of each keeps its own, a later one gets -2, -3, ... whichever
 * no other has. submissionsFrom uses it on the names, the report on their slugs, so that
 * `Ann.Lee` and `ann-lee` keep their own files and anchors.
 */
export function uniqueNames(names) {
  const firsts = new Set(names);
  const used = new Set();
  return names.map((n) => {
    if (!used.has(n)) { used.add(n); return n; }
    let k = 2;
    while (firsts.has(`${n}-${k}`) || used.has(`${n}-${k}`)) k++;
    used.add(`${n}-${k}`);
    return `${n}-${k}`;
  });
}
