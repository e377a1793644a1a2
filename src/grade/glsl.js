// A student's shader file before it reaches the GPU, and the GPU's complaints about it after.
//
// Before: checks that need no compiler and give the same answer on every machine (a size limit,
// no control characters, no #extension or #version, a vertex shader that writes gl_Position and
// a fragment shader that writes gl_FragColor).
//
// After: the program the GPU compiles is pasted together from several files (src/shaders.js:
// the preprocessor expands #include and drops the lab's switched-off code), so the GPU's line
// numbers are lines of the pasted program. To say "phong-reflection.glsl line 12" instead, every
// line of every file is tagged before pasting with a comment `//@@F.L` (file F, line L): a
// comment changes nothing the compiler sees, survives the pasting, and names its line in the
// pasted source. The tags are stripped from anything shown to a student.

/** The most bytes a submitted shader file may have (the lab's largest file is about 7 KB). */
export const SHADER_SIZE_LIMIT = 64 * 1024;

const TAG = /[ \t]*\/\/@@(\d+)\.(\d+)$/;
const TAGS = /[ \t]*\/\/@@\d+\.\d+$/gm;
// The line after `// @unroll` must end in `{` for the preprocessor: it is left untagged.
const UNROLL_MARK = /^[ \t]*\/\/ @unroll\b/;

/**
 * Tag every line of every file: returns { files: name -> tagged text, names: [name by index] }.
 */
export function tagFiles(files) {
  const names = Object.keys(files);
  const out = {};
  names.forEach((name, f) => {
    const lines = files[name].split('\n');
    out[name] = lines.map((line, k) => (k > 0 && UNROLL_MARK.test(lines[k - 1])) || line === '' && k === lines.length - 1 ? line : `${line} //@@${f}.${k + 1}`).join('\n');
  });
  return { files: out, names };
}

/** The source without its tags (what a student may be shown). */
export function untag(source) {
  return source.replace(TAGS, '');
}

/** { file, line } of line `line` (1-based) of a tagged program source, or null. */
export function locate(source, line, names) {
  const text = source.split('\n')[line - 1];
  if (text === undefined) return null;
  const m = TAG.exec(text);
  if (!m) return null;
  return { file: names[Number(m[1])] ?? null, line: Number(m[2]) };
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
  for (const raw of String(log ?? '').split('\n')) {
    const text = raw.trim();
    if (!text) continue;
    let severity, line, message;
    let m = LOG_LINE.exec(text);
    if (m) { severity = m[1].toLowerCase(); line = Number(m[3]); message = m[4]; }
    else if ((m = LOG_LINE_MESA.exec(text))) { severity = m[3]; line = Number(m[2]); message = m[4]; }
    else { out.push({ severity: 'error', file: null, line: null, message: untag(text) }); continue; }
    const at = line - lineOffset > 0 && source ? locate(source, line - lineOffset, names) : null;
    out.push({ severity, file: at?.file ?? null, line: at?.line ?? null, message: untag(message) });
  }
  return out;
}

/** One line per message: "phong-reflection.glsl:12: error: 'x' : undeclared identifier". */
export function formatMessages(messages) {
  return messages.map((m) => `${m.file ? `${m.file}:${m.line}: ` : ''}${m.severity}: ${m.message}`).join('\n');
}

// Comments out, for the checks that look for a word (the line structure is kept).
function stripComments(text) {
  return text.replace(/\/\*[\s\S]*?\*\//g, (c) => c.replace(/[^\n]/g, ' ')).replace(/\/\/[^\n]*/g, '');
}

/**
 * The checks that need no compiler, for one submitted file. Returns null (fine) or
 * { reason, line } with line 1-based or null. `stage` is 'vertex', 'fragment' or null (a chunk
 * such as phong-reflection.glsl, included by both).
 */
export function checkShaderFile(name, text, { stage = null, limit = SHADER_SIZE_LIMIT } = {}) {
  if (typeof text !== 'string') return { reason: `${name} is not text`, line: null };
  const bytes = new TextEncoder().encode(text).length;
  if (bytes > limit) return { reason: `${name} is ${bytes.toLocaleString('en-US')} bytes; a shader file may have at most ${limit.toLocaleString('en-US')}`, line: null };
  const lines = text.split('\n');
  for (let k = 0; k < lines.length; k++) {
    // eslint-disable-next-line no-control-regex
    const bad = /[\x00-\x08\x0e-\x1f\x7f]/.exec(lines[k]);
    if (bad) return { reason: `${name}:${k + 1}: a control character (code ${bad[0].charCodeAt(0)}) is not GLSL`, line: k + 1 };
  }
  const code = stripComments(text).split('\n');
  for (let k = 0; k < code.length; k++) {
    const d = /^[ \t]*#[ \t]*(extension|version)\b/.exec(code[k]);
    if (d) {
      return {
        reason: d[1] === 'extension'
          ? `${name}:${k + 1}: #extension is not allowed: exercises are graded as plain GLSL ES 1.00 (WebGL 1) with no extensions, so that every machine draws the same picture`
          : `${name}:${k + 1}: #version is not allowed: the lab's shaders are GLSL ES 1.00, and the program is pasted together from several files, so no file may begin it`,
        line: k + 1,
      };
    }
  }
  const joined = code.join('\n');
  if (stage === 'fragment' && !/\bgl_Frag(Color|Data)\b/.test(joined)) return { reason: `${name}: the fragment shader never writes gl_FragColor, so its colour is undefined`, line: null };
  if (stage === 'vertex' && !/\bgl_Position\b/.test(joined)) return { reason: `${name}: the vertex shader never writes gl_Position, so nothing is drawn where it should be`, line: null };
  if (stage && !/\bvoid\s+main\s*\(/.test(joined)) return { reason: `${name}: there is no void main(), the function the GPU runs`, line: null };
  return null;
}

/** The stage of a shader file by its name: *.vert vertex, *.frag fragment, else null. */
export function stageOf(name) {
  return name.endsWith('.vert') ? 'vertex' : name.endsWith('.frag') ? 'fragment' : null;
}

/**
 * A program that did not draw, as a verdict the batch (src/node/grade.js) and the page
 * (src/practice/grade-glsl.js) word alike: `error` is the GPU worker's { kind: 'compile' |
 * 'preprocess' | 'timeout' | ..., ... }, `names` the tagged files' names (tagFiles), `files` the
 * exercise's (the student's) files. Returns { reason, message, marks }: marks are the editor's
 * [{ file, line, severity, message }] (line null: the file's first line).
 */
export function drawFailure(error, names, files) {
  const e = error;
  if (e.kind === 'compile') {
    if (e.stage === 'link') {
      const log = untag(String(e.log ?? '')).trim();
      return { reason: 'compile', message: `does not link: the vertex and the fragment shader compile, but do not fit together. A uniform or varying declared in both with different types, or a name the lab already uses (u_, a_ and v_ names are the lab's), does this.${log ? `\nThe driver says: ${log.slice(0, 600)}` : ' (The driver gave no message.)'}`, marks: [] };
    }
    const messages = explainLog(e.log, e.source, names, e.lineOffset ?? 0);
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
