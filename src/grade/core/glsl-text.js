// A student's shader file before it reaches the GPU (prepareShaderFile, prepareFiles: made plain
// and checked inside the GPU workers) and the GPU's complaints about it after (tagFiles,
// explainLog: the compiler's line numbers mapped back to the student's files and lines).
import tokenize from 'glsl-tokenizer/string.js';

/** The most bytes a submitted shader file may have (the lab's largest file is about 7 KB). */
export const SHADER_SIZE_LIMIT = 64 * 1024;

const TAG = /[ \t]*\/\/@@(\d+)\.(\d+)$/;
const TAGS = /[ \t]*\/\/@@\d+\.\d+$/gm;
// The line after `// @unroll` must end in `{` for the preprocessor: it is left untagged.
const UNROLL_MARK = /^[ \t]*\/\/ @unroll\b/;

// The GPU's line numbers: the program it compiles is pasted together from several files
// (src/gpu/shaders.js: the preprocessor expands #include and drops the lab's switched-off code), so
// the GPU's line numbers are lines of the pasted program. To say "phong-reflection.glsl line 12"
// instead, every line of every file is tagged before pasting with a comment `//@@F.L` (file F, line
// L): a comment changes nothing the compiler sees, survives the pasting, and names its line in the
// pasted source. Comments are removed before tagging, so the tag is the line's only comment. The
// tags are stripped from anything shown to a student.
/**
 * Tag every line of every file: returns { files: name -> tagged text, names: [name by index] }.
 * `lineNumbers[name][k]`, where given, is the number line k+1 is tagged with (a spliced file's
 * line as the student wrote it: exercise.js gradedFiles).
 */
export function tagFiles(files, lineNumbers = {}) {
  const names = Object.keys(files);
  const out = {};
  names.forEach((name, f) => {
    const lines = files[name].split('\n');
    const at = (k) => lineNumbers[name]?.[k] ?? k + 1;
    out[name] = lines.map((line, k) => (k > 0 && UNROLL_MARK.test(lines[k - 1])) || line === '' && k === lines.length - 1 ? line : `${line} //@@${f}.${at(k)}`).join('\n');
  });
  return { files: out, names };
}

/** The source without its tags (what a student may be shown). */
export function untag(source) {
  return source.replace(TAGS, '');
}

// { file, line } a tagged line of the program source carries, or null.
function tagOf(text, names) {
  const m = text === undefined ? null : TAG.exec(text);
  return m ? { file: names[Number(m[1])] ?? null, line: Number(m[2]) } : null;
}

// The info log's lines: "ERROR: 0:57: 'x' : undeclared identifier" (ANGLE, Mesa: "0:57(3): error: ...").
const LOG_LINE = /^(ERROR|WARNING|error|warning):?\s*(\d+):(\d+)(?:\(\d+\))?:\s*(.*)$/;
const LOG_LINE_MESA = /^(\d+):(\d+)\(\d+\):\s*(error|warning):\s*(.*)$/;

/**
 * The compiler's log as messages at the students' own lines: [{ severity, file, line, message }]
 * (file and line null where the log names none, e.g. a link error). `source` is the tagged
 * program source the log is about, `names` tagFiles' names; `lineOffset` how many lines the
 * context put before the source (headless-gl adds one or two; a browser none).
 */
export function explainLog(log, source, names, lineOffset = 0) {
  const out = [];
  const lines = source ? source.split('\n') : [];
  for (const raw of String(log ?? '').split('\n')) {
    const text = raw.trim();
    if (!text) continue;
    let severity, line, message;
    let m = LOG_LINE.exec(text);
    if (m) { severity = m[1].toLowerCase(); line = Number(m[3]); message = m[4]; }
    else if ((m = LOG_LINE_MESA.exec(text))) { severity = m[3]; line = Number(m[2]); message = m[4]; }
    else { out.push({ severity: 'error', file: null, line: null, message: untag(text) }); continue; }
    const at = line - lineOffset > 0 ? tagOf(lines[line - lineOffset - 1], names) : null;
    const said = { severity, file: at?.file ?? null, line: at?.line ?? null, message: untag(message) };
    out.push(at ? explained(said, lines, line - lineOffset, names) : said);
  }
  return out;
}

// What a beginner's two commonest compile errors mean, added to the compiler's words.
const SYNTAX_AT = /^'([^']+)' : syntax error/;
const NO_OVERLOAD = /no matching overloaded function found|wrong operand types|cannot convert/;
const INT_LITERAL = /(?<![\w.[])\d+(?![\w.\]])/; // 0 in max(c, 0); not 1.0, u[1], x2 or 1e3
const STATEMENT_END = /[;{}(,]$|^#/;

function explained(m, lines, line, names) {
  const code = (k) => untag(lines[k - 1] ?? '').trim();
  // A missing ';' is reported at the next token, often lines later (the preprocessor's #if
  // blocks between are blank): the line before that token, if it does not end a statement.
  const token = SYNTAX_AT.exec(m.message)?.[1];
  if (token && code(line).startsWith(token)) {
    let k = line - 1;
    while (k > 0 && code(k) === '') k--;
    const before = k > 0 ? tagOf(lines[k - 1], names) : null;
    if (before?.file === m.file && !STATEMENT_END.test(code(k))) {
      return { ...m, file: before.file, line: before.line, message: `${m.message}, at line ${m.line}: is a ';' missing at the end of line ${before.line}? The compiler names the token after it.` };
    }
  }
  if (NO_OVERLOAD.test(m.message)) {
    const n = INT_LITERAL.exec(code(line))?.[0];
    if (n) return { ...m, message: `${m.message}. GLSL ES 1.00 turns no int into a float: write ${n}.0, not ${n}.` };
  }
  return m;
}

/** One line per message: "phong-reflection.glsl:12: error: 'x' : undeclared identifier". */
export function formatMessages(messages) {
  return messages.map((m) => `${m.file ? `${m.file}:${m.line}: ` : ''}${m.severity}: ${m.message}`).join('\n');
}

// The text without comments, the line structure kept: a line comment goes, a block comment
// becomes one space and its line ends. One pass, each character looked at once or twice
// (indexOf never re-reads what a comment skipped). `// @unroll` stays: the lab's preprocessor
// reads it. Returns { code } or { unclosed: line } for a /* with no */.
function stripComments(text) {
  const parts = [];
  let from = 0;
  let line = 1;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c === 10) { line++; continue; }
    if (c !== 47 || i + 1 >= text.length) continue; // '/'
    const d = text.charCodeAt(i + 1);
    if (d === 47) { // '//' to the line's end
      parts.push(text.slice(from, i));
      if (UNROLL_COMMENT.test(text.slice(i, i + 16))) parts.push('// @unroll');
      const end = text.indexOf('\n', i);
      i = (end < 0 ? text.length : end) - 1;
      from = i + 1;
    } else if (d === 42) { // '/*' to '*/'
      parts.push(text.slice(from, i));
      const end = text.indexOf('*/', i + 2);
      if (end < 0) return { unclosed: line };
      let lines = 0;
      for (let k = i + 2; k < end; k++) if (text.charCodeAt(k) === 10) lines++;
      parts.push(` ${'\n'.repeat(lines)}`);
      line += lines;
      i = end + 1;
      from = end + 2;
    }
  }
  parts.push(text.slice(from));
  return { code: parts.join('') };
}
const UNROLL_COMMENT = /^\/\/ @unroll\b/;

// Outside comments a shader holds GLSL ES 1.00's characters only (its spec, 3.1); and `"`, on
// #include lines only (the lab's preprocessor reads them).
const NOT_GLSL = /[^A-Za-z0-9_.+\-/*%<>[\](){}^|&~=!:;,?# \n"]/;
const SYMBOL_RUN = /[^\w\s();]{12,}/g;
const INDEX_TYPES = new Set(['int', 'float']);
const PRECISIONS = new Set(['highp', 'mediump', 'lowp']);
const RELATIONS = new Set(['<', '<=', '>', '>=', '==', '!=']);

const lineAt = (code, index) => { let n = 1; for (let k = code.indexOf('\n'); k >= 0 && k < index; k = code.indexOf('\n', k + 1)) n++; return n; };

function characterProblem(ch) {
  const code = ch.codePointAt(0);
  if (code < 32 || code === 127) return `a control character (code ${code}) is not GLSL`;
  if (ch === '\\') return 'a backslash is not GLSL ES 1.00, which has no line continuation';
  if (ch === '"') return 'a quote is not GLSL (only #include "file" has one)';
  return `the character ${JSON.stringify(ch)} (U+${code.toString(16).toUpperCase().padStart(4, '0')}) is not GLSL: outside comments a shader holds only ASCII letters, digits and GLSL's symbols`;
}

const LOOP_FORM = 'this for loop is not one WebGL 1 allows (GLSL ES 1.00, Appendix A): for (int k = 0; k < N; k++), its index declared in it, compared with a bound and changed by ++, --, += or -=';
const STEPS = new Set(['++', '--']);
const ASSIGNMENTS = new Set(['=', '+=', '-=', '*=', '/=', '++', '--']);
const DECLARES = new Set(['int', 'float', 'bool', 'const', 'highp', 'mediump', 'lowp']);

// The header of the `for` at tokens[k]: { index, next } (next: the body's first token), or null
// when it is not of Appendix A's form. It stops at a brace or another for, so the headers it
// reads never overlap: one pass over the tokens in all.
function loopHeader(tokens, k) {
  if (tokens[k + 1]?.data !== '(') return null;
  const parts = [[]];
  let depth = 0;
  let j = k + 2;
  for (; ; j++) {
    const t = tokens[j]?.data;
    if (t === undefined || t === '{' || t === '}' || t === 'for' || parts.length > 3) return null;
    if (t === '(') depth++;
    if (t === ')' && depth-- === 0) break;
    if (t === ';' && depth === 0) parts.push([]); else parts[parts.length - 1].push(t);
  }
  if (parts.length !== 3) return null;
  const [init, cond, step] = parts;
  const i = PRECISIONS.has(init[0]) ? 1 : 0;
  const index = init[i + 1];
  if (!INDEX_TYPES.has(init[i]) || !/^[A-Za-z_]\w*$/.test(index ?? '') || init[i + 2] !== '=' || init.length < i + 4) return null;
  if (cond[0] !== index || !RELATIONS.has(cond[1]) || cond.length < 3) return null;
  const stepOk = (step.length === 2 && ((step[0] === index && STEPS.has(step[1])) || (step[1] === index && STEPS.has(step[0]))))
    || (step.length >= 3 && step[0] === index && /^[+-]=$/.test(step[1]) && !(step.length === 3 && /^(0+\.?0*|\.0+)$/.test(step[2])));
  return stepOk ? { index, next: j + 1 } : null;
}

// The first loop WebGL 1 does not allow (GLSL ES 1.00, Appendix A): { line, why } or null. A
// loop with no way to end is removed by the driver's compiler, which then draws something: it
// must not reach it. One pass: the loops open at each token are a stack, each index counted
// while its body lasts (a { block }, or one statement: to its ; or closing brace). A change to
// an index is named only when the file's braces balance: otherwise the compiler's message about
// the braces is the one that helps.
function loopProblem(tokens) {
  const open = []; // [{ index, block, braces }]
  const active = new Map(); // index -> loops open with it
  let braces = 0;
  let changed = null;
  const close = (test) => {
    while (open.length && test(open[open.length - 1])) {
      const { index } = open.pop();
      active.set(index, active.get(index) - 1);
    }
  };
  for (let k = 0; k < tokens.length; k++) {
    const t = tokens[k].data;
    if (tokens[k].type === 'keyword' && (t === 'while' || t === 'do')) return { line: tokens[k].line, why: `a ${t} loop is not allowed: WebGL 1 (GLSL ES 1.00, Appendix A) allows only for loops of the form for (int k = 0; k < N; k++), and the driver deletes a loop with no way to end instead of running it` };
    if (t === 'for') {
      const h = loopHeader(tokens, k);
      if (!h) return { line: tokens[k].line, why: LOOP_FORM };
      open.push({ index: h.index, block: tokens[h.next]?.data === '{', braces });
      active.set(h.index, (active.get(h.index) ?? 0) + 1);
      k = h.next - 1;
      continue;
    }
    if (t === '{') braces++;
    else if (t === '}') {
      braces--;
      close((l) => l.braces >= braces); // blocks that end here, and the statements they were
    } else if (t === ';') close((l) => !l.block && l.braces === braces);
    else if (!changed && active.get(t) > 0 && !DECLARES.has(tokens[k - 1]?.data) && (ASSIGNMENTS.has(tokens[k + 1]?.data) || STEPS.has(tokens[k - 1]?.data))) {
      changed = { line: tokens[k].line, why: `the loop index ${t} is changed inside the loop: WebGL 1 (GLSL ES 1.00, Appendix A) lets only the for (...) change it` };
    }
  }
  return braces === 0 ? changed : null;
}

// Made plain and checked (inside the GPU workers, under their time limit): the text an editor
// writes is made plain (a BOM dropped, CRLF and CR made LF, comments removed with their line
// ends kept, runs of spaces, tabs and form feeds made one space), then read by a GLSL tokenizer
// (glsl-tokenizer) for what the driver must not see: #extension or #version however spaced or
// continued over lines, characters that are not GLSL, loops WebGL 1 refuses, a stage with no
// main or output. Only the plain text is drawn, so the check sees what the driver compiles.
/**
 * One submitted file made plain and checked, by the rules above. Returns { code } (what
 * the driver may compile, lines where the student wrote them) or { reason, line } with line
 * 1-based or null. `stage` is 'vertex', 'fragment' or null (a chunk such as
 * phong-reflection.glsl, included by both).
 */
export function prepareShaderFile(name, text, { stage = null, limit = SHADER_SIZE_LIMIT } = {}) {
  if (typeof text !== 'string') return { reason: `${name} is not text`, line: null };
  const bytes = new TextEncoder().encode(text).length;
  if (bytes > limit) return { reason: `${name} is ${bytes.toLocaleString('en-US')} bytes; a shader file may have at most ${limit.toLocaleString('en-US')}`, line: null };
  const at = (line, why) => ({ reason: `${name}:${line}: ${why}`, line });
  const stripped = stripComments(text.replace(/^\uFEFF/, '').replace(/\r\n?/g, '\n'));
  if (stripped.unclosed) return at(stripped.unclosed, 'a /* comment is never closed (no */ after it), so everything after it would be lost');
  const code = stripped.code.replace(/[ \t\f\v]+/g, ' ');
  const checked = code.replace(/\/\/ @unroll/g, ''); // the one comment kept, the lab's
  // glsl-tokenizer takes cubic time over a long run of symbols with an = in it (`a <==-+-+...`):
  // such a run, never GLSL, is refused before it. (GLSL's longest operator is 3 characters;
  // honest code has runs such as `]*=-` or `}}}}}`.)
  for (const run of checked.matchAll(SYMBOL_RUN)) {
    if (run[0].includes('=')) return at(lineAt(checked, run.index), `a run of ${run[0].length} symbols is not GLSL`);
  }
  // Directives first: a continued `#ext\` + `ension` says what it is rather than "a backslash".
  const tokens = tokenize(checked).filter((t) => t.type !== 'whitespace' && t.type !== 'eof');
  for (const t of tokens) {
    if (t.type !== 'preprocessor') continue;
    const line = t.line - (t.data.match(/\n/g)?.length ?? 0);
    const directive = /^#\s*(\w*)/.exec(t.data.replace(/\\\n/g, ''))[1];
    if (directive === 'extension') return at(line, '#extension is not allowed: exercises are graded as plain GLSL ES 1.00 (WebGL 1) with no extensions, so that every machine draws the same picture');
    if (directive === 'version') return at(line, '#version is not allowed: the lab\'s shaders are GLSL ES 1.00, and the program is pasted together from several files, so no file may begin it');
    const body = tokenize(t.data.replace(/^#\s*\w*/, '')).map((b) => b.data);
    if (directive === 'define' && body.some((b) => b.startsWith('#'))) return at(line, 'the preprocessor\'s # and ## operators are not GLSL ES 1.00');
    if (['while', 'do', 'for'].some((w) => body.includes(w))) return at(line, 'a loop in a #define is not allowed: WebGL 1 (GLSL ES 1.00, Appendix A) allows only for loops of the form for (int k = 0; k < N; k++), and they are checked where they are written');
  }
  const bad = NOT_GLSL.exec(checked);
  const quote = tokens.find((t) => t.type !== 'preprocessor' && t.data.includes('"'));
  const first = Math.min(bad?.index ?? Infinity, quote ? quote.position + quote.data.indexOf('"') : Infinity);
  if (first < Infinity) return at(lineAt(checked, first), characterProblem(String.fromCodePoint(checked.codePointAt(first))));
  const loop = loopProblem(tokens);
  if (loop) return at(loop.line, loop.why);
  if (stage === 'fragment' && !/\bgl_Frag(Color|Data)\b/.test(checked)) return { reason: `${name}: the fragment shader never writes gl_FragColor, so its colour is undefined`, line: null };
  if (stage === 'vertex' && !/\bgl_Position\b/.test(checked)) return { reason: `${name}: the vertex shader never writes gl_Position, so nothing is drawn where it should be`, line: null };
  if (stage && !/\bvoid\s+main\s*\(/.test(checked)) return { reason: `${name}: there is no void main(), the function the GPU runs`, line: null };
  return { code };
}

/**
 * A program's files as the GPU workers draw them: `files` (name -> the student's raw text, or a
 * known mistake's) made plain and checked (prepareShaderFile), over `lab` (the lab's files,
 * trusted, as they are), and all of them tagged (tagFiles). Returns { files, names } or
 * { rejected: { file, line, message } }.
 */
export function prepareFiles(files, lab, lines = {}) {
  const plain = {};
  for (const [name, text] of Object.entries(files)) {
    const r = prepareShaderFile(name, text, { stage: stageOf(name) });
    if (r.reason) return { rejected: { file: name, line: r.line, message: r.reason } };
    plain[name] = r.code;
  }
  return tagFiles({ ...lab, ...plain }, lines);
}

/** The stage of a shader file by its name: *.vert vertex, *.frag fragment, else null. */
function stageOf(name) {
  return name.endsWith('.vert') ? 'vertex' : name.endsWith('.frag') ? 'fragment' : null;
}

/**
 * A GPU worker's job, as both workers (the batch's and the page's) run it: the student's files
 * made plain and checked (refused: answered at once), a renderer over them from
 * `makeRenderer(files)`, each scene drawn by `drawScene(renderer, scene)`, the renderer disposed.
 * What a draw throws is answered by `failed(err)` when it knows the error, else by thrownError
 * (`offsetOf(err)`: the driver's log's line offset). Returns { images, ms } or { error }.
 */
export async function runJob(job, lab, { makeRenderer, drawScene, failed = () => null, offsetOf = () => 0 }) {
  const t0 = performance.now();
  const program = prepareFiles(job.files, lab, job.lines);
  if (program.rejected) return { error: { kind: 'rejected', ...program.rejected } };
  const renderer = makeRenderer(program.files);
  try {
    const images = [];
    for (const s of job.scenes) images.push(await drawScene(renderer, s));
    return { images, ms: performance.now() - t0 };
  } catch (err) {
    return { error: failed(err) ?? thrownError(err, program.names, offsetOf(err)) };
  } finally {
    renderer.dispose();
  }
}

// What a job's program threw: a compile or link error with the driver's log (`offset`: how many
// lines the driver's line numbers are off the source's), the preprocessor's, or a draw error.
function thrownError(err, names, offset = 0) {
  if (err.name === 'ShaderError') return { kind: 'compile', stage: err.stage, file: err.file, log: err.log ?? '', source: err.source ?? '', lineOffset: offset, names };
  if (/^shader /.test(err.message)) return { kind: 'preprocess', message: err.message };
  return { kind: 'draw', message: err.message };
}

/**
 * A program that did not draw, as a verdict the batch (src/grade/batch/batch.js) and the page
 * (src/grade/page/grade-glsl.js) word alike: `error` is the GPU worker's { kind: 'rejected' |
 * 'compile' | 'preprocess' | 'timeout' | 'memory' | ..., ... } (a compile error carries the
 * tagged files' `names`), `files` the exercise's (the student's) files. Returns { reason,
 * message, marks }: marks are the editor's [{ file, line, severity, message }] (line null: the
 * file's first line).
 */
export function drawFailure(error, files) {
  const e = error;
  if (e.kind === 'rejected') return { reason: 'rejected', message: e.message, marks: [{ file: e.file, line: e.line, severity: 'error', message: e.message.replace(/^[^:]+:\d+: /, '') }] };
  if (e.kind === 'compile') {
    if (e.stage === 'link') {
      const log = untag(String(e.log ?? '')).trim();
      return { reason: 'compile', message: `does not link: the vertex and the fragment shader compile, but do not fit together. A uniform or varying declared in both with different types, or a name the lab already uses (u_, a_ and v_ names are the lab's), does this.${log ? `\nThe driver says: ${log.slice(0, 600)}` : ' (The driver gave no message.)'}`, marks: [] };
    }
    const messages = explainLog(e.log, e.source, e.names, e.lineOffset ?? 0);
    const mine = messages.filter((m) => files.includes(m.file));
    const shown = (mine.length ? mine : messages).slice(0, 8);
    const lead = mine.length ? ''
      : shown.some((m) => m.file) ? `the lab's ${shown.find((m) => m.file).file} no longer compiles with your ${files.join(', ')} (a declaration it needs was renamed, removed or redefined, or a brace of yours is unbalanced):\n`
        : `at the end of the program, after your ${files.join(', ')}: look for an unclosed { or ( in it:\n`;
    const clash = shown.some((m) => /redefinition|already (has a body|defined)/i.test(m.message))
      ? '\n(A name declared twice: u_, a_ and v_ names, and lighting, phongReflection, attenuation, Material, are the lab\'s. Rename yours.)' : '';
    // The editor marks the student's own lines; a message about the lab's lines (or none) goes on their file's first line.
    const marks = mine.length ? mine : [{ file: files[0], line: null, severity: 'error', message: `${lead}${formatMessages(shown)}`.trim() }];
    return { reason: 'compile', message: `does not compile (${e.stage} shader ${e.file}):\n${lead}${formatMessages(shown)}${clash}`, marks };
  }
  if (e.kind === 'preprocess') return { reason: 'compile', message: untag(e.message), marks: [] };
  if (e.kind === 'timeout') return { reason: 'timeout', message: `${e.message}: a loop that runs too long (the GPU runs the fragment shader once per pixel), or one that never ends`, marks: [] };
  return { reason: e.kind, message: e.message, marks: [] };
}
