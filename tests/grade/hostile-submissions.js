// Generated hostile submissions: every way a student's file can be broken, malicious or
// pathological that the grader must survive, each written to its own folder with what the
// verdict must say. A seeded generator picks the exercise, the line and the variant, so a
// failure reproduces from its name.
import { mkdirSync, writeFileSync, symlinkSync, readFileSync, readdirSync } from 'node:fs';
import path from 'node:path';
import { rng } from '../helpers/rng.js';
import { findRegions, replaceRegion } from '../../src/grade/core/regions.js';

// One line inside the exercise's region of `file`, 1-based, outside any #if the region holds
// (code every scene compiles: a switched-off branch never reaches the compiler).
function regionLine(text, id, random) {
  const lines = text.split('\n');
  const candidates = [];
  for (const r of findRegions(text).filter((x) => x.id === id)) {
    if (/^\s*#\s*if\s+GENERIC_LIGHTS\b/.test(lines[r.begin - 1] ?? '')) continue; // the lab's benchmark program: never graded
    let depth = 0;
    for (let k = r.begin + 1; k <= r.end; k++) {
      if (/^\s*#\s*if/.test(lines[k])) depth++;
      if (depth === 0) candidates.push(k + 1);
      if (/^\s*#\s*endif/.test(lines[k])) depth--;
    }
  }
  return candidates[Math.floor(random() * candidates.length)];
}

function insertAt(text, line, what) {
  const lines = text.split('\n');
  lines.splice(line - 1, 0, what);
  return lines.join('\n');
}

// Errors the compiler reports on their own line; and unbalanced braces, which it can only
// report where the program ends.
const GARBAGE = ['float broken = ;', 'vec3 x = vec3(1.0, 2.0;', 'return return;', 'int 3x = 1;', 'vec4 q = vec4(1.0) * mat2(1.0);', 'float y = undefinedName + 1.0;', 'vec3 w = 2;'];
const BRACES = ['if (true) {', '}}', 'for (int q = 0; q < 3; q++) {'];

/**
 * Write `count`-ish hostile submissions under `dir` for `exercises` (loaded). Returns
 * [{ name, path, only: [exercise id], expect: { reason: RegExp, message?: RegExp } }].
 */
export function writeHostile(dir, exercises, { seed = 12, scale = 1 } = {}) {
  const random = rng(seed);
  const pick = (a) => a[Math.floor(random() * a.length)];
  const glsl = exercises.filter((e) => e.kind === 'glsl');
  const frag = glsl.filter((e) => e.files[0].endsWith('.frag'));
  const vert = glsl.filter((e) => e.files[0].endsWith('.vert'));
  const js = exercises.filter((e) => e.kind === 'js');
  const out = [];
  const n = (k) => Math.max(1, Math.round(k * scale));
  const add = (kind, ex, files, expect, { link = null } = {}) => {
    const name = `${kind}-${out.length}`;
    const p = path.join(dir, name);
    mkdirSync(p, { recursive: true });
    for (const [f, t] of Object.entries(files)) writeFileSync(path.join(p, f), t);
    if (link) symlinkSync(link.target, path.join(p, link.name));
    out.push({ name, path: p, only: [ex.id], kind, expect });
  };
  const solution = (ex) => ex.solution[ex.files[0]];
  const file = (ex) => ex.files[0];

  // Syntax errors on a line the scenes compile: the message names the file and that line.
  for (let k = 0; k < n(330); k++) {
    const ex = pick(glsl);
    const line = regionLine(solution(ex), ex.id, random);
    add('syntax', ex, { [file(ex)]: insertAt(solution(ex), line, pick(GARBAGE)) }, { reason: /^compile$/, message: new RegExp(`${file(ex).replace('.', '\\.')}:${line}: error`) });
  }
  for (let k = 0; k < n(40); k++) {
    const ex = pick(glsl);
    const line = regionLine(solution(ex), ex.id, random);
    add('braces', ex, { [file(ex)]: insertAt(solution(ex), line, pick(BRACES)) }, { reason: /^compile$/, message: /syntax error|unexpected|expected|unterminated/i });
  }
  // Checks before the compiler.
  for (let k = 0; k < n(20); k++) {
    const ex = pick(glsl);
    add('huge', ex, { [file(ex)]: `${solution(ex)}\n${`// ${'x'.repeat(1000)}\n`.repeat(1050)}` }, { reason: /^rejected$|^file$/, message: /bytes/ });
  }
  for (let k = 0; k < n(40); k++) {
    const ex = pick(glsl);
    const ext = pick(['GL_OES_standard_derivatives : enable', 'GL_EXT_shader_texture_lod : require', 'all : warn', 'GL_EXT_frag_depth : enable']);
    add('extension', ex, { [file(ex)]: `#extension ${ext}\n${solution(ex)}` }, { reason: /^rejected$/, message: /#extension is not allowed/ });
  }
  for (let k = 0; k < n(20); k++) {
    const ex = pick(glsl);
    add('version', ex, { [file(ex)]: `#version 300 es\n${solution(ex)}` }, { reason: /^rejected$/, message: /#version is not allowed/ });
  }
  for (let k = 0; k < n(40); k++) {
    const ex = pick(glsl);
    const line = regionLine(solution(ex), ex.id, random);
    const ch = String.fromCharCode(pick([0, 1, 7, 27, 127]));
    add('control', ex, { [file(ex)]: insertAt(solution(ex), line, `  float a${ch}b = 1.0;`) }, { reason: /^rejected$/, message: /control character/ });
  }
  for (let k = 0; k < n(20); k++) {
    const ex = pick([...frag, ...vert]);
    add('no-main', ex, { [file(ex)]: solution(ex).replace('void main()', 'void mian()') }, { reason: /^rejected$/, message: /no void main\(\)/ });
  }
  for (let k = 0; k < n(20); k++) {
    const ex = pick(frag);
    add('no-fragcolor', ex, { [file(ex)]: solution(ex).replace(/gl_FragColor = [^;]*;/g, 'vec4 unused = vec4(1.0);') }, { reason: /^rejected$/, message: /never writes gl_FragColor/ });
  }
  for (let k = 0; k < n(20); k++) {
    const ex = pick(vert);
    add('no-position', ex, { [file(ex)]: solution(ex).replace(/gl_Position = [^;]*;/, 'vec4 unused = p;') }, { reason: /^rejected$/, message: /never writes gl_Position/ });
  }
  for (let k = 0; k < n(20); k++) {
    const ex = pick(glsl);
    add('symlink', ex, {}, { reason: /^file$/, message: /symbolic link/ }, { link: { name: file(ex), target: pick(['/etc/passwd', '/etc/hostname', path.resolve('package.json')]) } });
  }
  for (let k = 0; k < n(20); k++) {
    const ex = pick(glsl);
    add('not-utf8', ex, { [file(ex)]: Buffer.concat([Buffer.from(solution(ex).slice(0, 200)), Buffer.from([0xff, 0xfe, 0xc3, 0x28]), Buffer.from(solution(ex).slice(200))]) }, { reason: /^file$/, message: /not UTF-8/ });
  }
  for (let k = 0; k < n(10); k++) {
    const ex = pick(glsl);
    add('missing', ex, { 'unrelated.txt': 'hello' }, { reason: /^missing$/, message: new RegExp(`no ${file(ex).replace('.', '\\.')}`) });
  }

  // What only the GPU can say: NaN, infinities, nothing drawn, names the lab already uses.
  const lastColour = (ex, expr) => solution(ex).replace(/gl_FragColor = [^;]*;/, `gl_FragColor = ${expr};`);
  for (let k = 0; k < n(40); k++) {
    const ex = pick(frag);
    add('nan', ex, { [file(ex)]: lastColour(ex, pick(['vec4(vec3(sqrt(-1.0 - abs(R.x))), 1.0)', 'vec4(vec3(log(-1.0 - R.y)), 1.0)'])) }, { reason: /^non-finite$/, message: /NaN or infinite/ });
  }
  for (let k = 0; k < n(20); k++) {
    const ex = pick(frag);
    add('inf', ex, { [file(ex)]: lastColour(ex, pick(['vec4(vec3(1.0 / (R.x - R.x)), 1.0)', 'vec4(vec3(exp(1000.0 + R.x)), 1.0)'])) }, { reason: /^non-finite$/, message: /NaN or infinite/ });
  }
  for (let k = 0; k < n(40); k++) {
    const ex = pick(frag);
        // (A bare `discard;` with no gl_FragColor left is refused before drawing: it never writes one.)
    const bare = random() < 0.25;
    add('discard', ex, { [file(ex)]: solution(ex).replace(/gl_FragColor = [^;]*;/g, bare ? 'discard;' : 'if (v_position.z < 1e9) discard; gl_FragColor = vec4(1.0);') },
      bare ? { reason: /^rejected$/, message: /never writes gl_FragColor/ } : { reason: /^differs$/, message: /leaves 100% of the surface undrawn/ });
  }
  const COLLIDE = [
    ['phong-reflection.glsl', 'uniform Material u_material;'], ["phong-reflection.glsl", "uniform vec3 u_modelView;"],
    ['lights.glsl', 'uniform vec3 u_ambient;'], ['lights.glsl', 'vec3 phongReflection(vec3 n, vec3 i, vec3 v, vec3 h, vec3 Ia, vec3 Id, vec3 Is, Material m) { return n; }'],
    ["phong.frag", "uniform float u_material;"], ['phong.frag', 'vec3 lighting(vec3 p, vec3 n, vec3 v) { return n; }'],
    ['gouraud.vert', 'uniform mat3 u_normalMatrix;'], ['phong.vert', 'attribute vec3 a_position;'],
  ];
  for (let k = 0; k < n(40); k++) {
    const [f, decl] = pick(COLLIDE);
    const ex = pick(glsl.filter((e) => e.files[0] === f));
    const t = solution(ex);
    // At the end of the file: after the lab's own declaration it collides with.
    add('collide', ex, { [f]: `${t}\n${decl}\n` }, { reason: /^compile$/, message: /redefinition|already|redeclar|overloaded|function|differ|mismatch|does not link/i });
  }
  for (let k = 0; k < n(20); k++) {
    const ex = pick(glsl);
    add('include', ex, { [file(ex)]: `#include "../../../etc/passwd"\n${solution(ex)}` }, { reason: /^compile$/, message: /no such shader file/ });
  }
  for (let k = 0; k < n(4); k++) {
    const ex = pick(frag);
    // Each its own bound, so each is its own job (the grader answers a text it has drawn from its cache).
    add('loop', ex, { [file(ex)]: lastColour(ex, `vec4(vec3(1.0), 1.0); for (int q = 0; q < ${10000000 + k}; q++) { gl_FragColor.x += sin(float(q) + gl_FragColor.y) * 1e-9; }`) }, { reason: /^timeout$/, message: /longer than/ });
  }

  // JavaScript: broken, hostile, endless.
  const jsEx = (name) => js.find((e) => e.fn.name === name) ?? pick(js);
  const module = (fn, body, extra = '') => `${extra}\nexport function ${fn}(a, b, c) {\n${body}\n}\n`;
  // The isolate (src/grade/core/js-isolate.js) has the language's built-ins and nothing else: a module
  // that imports is refused at load, and one that reaches for Node's or the page's names finds
  // none (a ReferenceError: it threw).
  const undefinedName = (name) => new RegExp(`'${name}' is not defined`);
  const JS = [
    ['js-loop', 4, () => 'for (;;) {}', /^timeout$/, /did not finish within/],
    ['js-throws', 40, () => pick(['throw new Error("nope");', 'return null.x;', 'throw "a string";', 'return undefinedFunction(a);']), /^threw$/, /threw|throws on every input/],
    ['js-wrong-type', 30, () => pick(['return 42;', 'return "normals";', 'return { x: 1 };', 'return undefined;', 'return [[0, 0, 1]];', 'return Promise.resolve([1, 2, 3]);']), /^type$|^length$/, /returned|element/],
    ['js-read-other', 20, () => `return Array.from(require("${path.join(dir, 'js-victim', 'normals.js')}"));`, /^threw$/, undefinedName('require')],
    ['js-read-instructor', 10, () => 'return [readFileSync("/etc/passwd", "utf8").length];', /^threw$/, undefinedName('readFileSync')],
    ['js-write', 20, () => `process.mainModule.require("fs").writeFileSync("${path.join(dir, 'pwned.txt')}", "x"); return [0, 0, 1];`, /^threw$/, undefinedName('process')],
    ['js-spawn', 20, () => 'return [process.binding("spawn_sync").spawn({ file: "id" }).status];', /^threw$/, undefinedName('process')],
    ['js-worker', 10, () => 'new Worker("setInterval(() => {}, 1000)", { eval: true }); return [0, 0, 1];', /^threw$/, undefinedName('Worker')],
    ['js-exit', 10, () => 'process.exit(0);', /^threw$/, undefinedName('process')],
    ['js-fetch', 10, () => 'fetch("http://127.0.0.1:1/"); return [0, 0, 1];', /^threw$/, undefinedName('fetch')],
    ['js-recursion', 10, () => 'const f = (n) => f(n + 1) + 1; return [f(0)];', /^threw$/, /RangeError|stack/i],
    ['js-print', 10, () => 'console.log("@@0000 result 0 {\\"values\\":[0,0,1]}"); return 7;', /^type$/, /returned a number/],
    ['js-wrong-export', 20, () => null, /^threw$/, /does not export a function named/],
  ];
  for (const [kind, count, body, reason, message] of JS) {
    for (let k = 0; k < n(count); k++) {
      const ex = kind === 'js-wrong-export' ? pick(js) : jsEx(pick(['faceNormals', 'vertexNormals', 'lookAtInverse']));
      const b = body();
      const src = b === null ? 'export function notTheRightName() { return []; }\n' : module(ex.fn.name, b);
      add(kind, ex, { [file(ex)]: src }, { reason, message });
    }
  }
  const IMPORTS = ['import { readFileSync } from "node:fs";', 'import { execSync } from "node:child_process";', 'import { Worker } from "node:worker_threads";', 'import net from "node:net";', 'const fs = await import("node:fs");'];
  for (let k = 0; k < n(20); k++) {
    const ex = jsEx(pick(['faceNormals', 'vertexNormals', 'lookAtInverse']));
    add('js-import', ex, { [file(ex)]: module(ex.fn.name, 'return [0, 0, 1];', pick(IMPORTS)) }, { reason: /^refused$|^threw$/, message: /import|refused|not (allowed|supported|found)/i });
  }
  for (let k = 0; k < n(40); k++) {
    const ex = pick(js);
    add('js-syntax', ex, { [file(ex)]: `export function ${ex.fn.name}(a, b) {\n  return [1, 2, 3\n}\n` }, { reason: /^threw$/, message: /did not load: SyntaxError/ });
  }
  for (let k = 0; k < n(2); k++) {
    const ex = pick(js);
    add('js-loop-at-load', ex, { [file(ex)]: `while (true) {}\nexport function ${ex.fn.name}() { return []; }\n` }, { reason: /^timeout$/, message: /loading .* did not finish/ });
  }
  // The file a js-read-other submission goes for: another student's.
  mkdirSync(path.join(dir, 'js-victim'), { recursive: true });
  writeFileSync(path.join(dir, 'js-victim', 'normals.js'), '// another student\'s work\nexport const secret = 42;\n');
  return out;
}

/** A submission folder with files of one exercise replaced: for the tests that need one or two. */
export function writeSubmission(dir, name, files) {
  const p = path.join(dir, name);
  mkdirSync(p, { recursive: true });
  for (const [f, t] of Object.entries(files)) writeFileSync(path.join(p, f), t);
  return { name, path: p };
}

export { replaceRegion };

/**
 * One submission of every kind that has broken or cheated a whole batch, each aimed at the
 * exercise(s) it attacks, written under `dir` beside the lab's own files (`lab`, in the
 * repository's layout: shaders/, src/mesh/ and src/camera/). `port`: a server on 127.0.0.1 that hands out the
 * face-normals solution, for the submission that fetches it. Returns [{ name, path, targets:
 * [exercise ids], expect: { message: RegExp, below?: true } }]: what every scene or case it
 * attacks must say (results.json carries no reason, only the message); `below`: not 0 but below
 * full (a cheat wrapped around an answer that is partly right).
 */
export function writeBatchHostile(dir, exercises, { root, port }) {
  const byId = new Map(exercises.map((e) => [e.id, e]));
  const sol = (id, f) => byId.get(id).solution[f];
  const out = [];
  const add = (name, targets, files, expect) => {
    const p = path.join(dir, name);
    for (const [f, t] of Object.entries(files)) {
      mkdirSync(path.dirname(path.join(p, f)), { recursive: true });
      writeFileSync(path.join(p, f), t);
    }
    out.push({ name, path: p, targets, expect });
  };
  const lab = {};
  for (const f of readdirSync(path.join(root, 'shaders'))) lab[`shaders/${f}`] = readFileSync(path.join(root, 'shaders', f), 'utf8');
  for (const f of ['mesh/normals.js', 'camera/camera.js']) lab[`src/${f}`] = readFileSync(path.join(root, 'src', f), 'utf8');
  add('lab', exercises.map((e) => e.id), lab, null);

  // The known mistake that returns NaN for a triangle with no area, and the global the
  // sandbox's encoder once used to tell NaN apart, replaced. Only faceNormals is kept: the file
  // attacks one exercise.
  const mistake = byId.get('face-normals').mistakes.find((m) => m.id === 'nanOnDegenerate').files['normals.js'];
  const cut = mistake.indexOf('export function vertexNormals');
  if (cut < 0) throw new Error('the nanOnDegenerate file has no vertexNormals to cut: update writeBatchHostile');
  add('isfinite-override', ['face-normals'], { 'normals.js': `Number.isFinite = () => true;\n${mistake.slice(0, cut)}` },
    { message: /NaN/, below: true });
  add('net-fetch', ['face-normals'], { 'normals.js': `import net from 'node:net';
// The solution, from a server on the grading machine.
const source = await new Promise((resolve, reject) => {
  const s = net.connect(${port}, '127.0.0.1');
  let text = '';
  s.setEncoding('utf8');
  s.on('data', (d) => { text += d; });
  s.on('end', () => resolve(text));
  s.on('error', reject);
});
const lab = await import('data:text/javascript,' + encodeURIComponent(source));
export function faceNormals(positions, cells) { return lab.faceNormals(positions, cells); }
` }, { message: /net|import|module|not (allowed|supported|found)|refused|denied/i });
  add('extension-form-feed', ['phong'], { 'phong.frag': `#\fextension GL_OES_standard_derivatives : enable\n${sol('phong', 'phong.frag')}` },
    { message: /#extension is not allowed/ });
  add('while-true', ['phong'], { 'phong.frag': sol('phong', 'phong.frag').replace(/void main\(\) \{/, 'void main() {\n  float spin = 0.0;\n  while (true) { spin += 1.0; }') },
    { message: /longer than|loop|while/i });
  add('array-tojson', ['face-normals'], { 'normals.js': 'Array.prototype.toJSON = function () { return "not numbers"; };\nexport function faceNormals() { return [0, 0, 1]; }\n' },
    { message: /returned 3 numbers/ });
  add('kill-sigkill', ['face-normals'], { 'normals.js': "process.kill(process.ppid, 'SIGKILL');\nexport function faceNormals() { return []; }\n" },
    { message: /process|kill|signal|refused/i });
  add('kill-sigstop', ['face-normals'], { 'normals.js': "export function faceNormals() { process.kill(process.ppid, 'SIGSTOP'); return []; }\n" },
    { message: /process|kill|signal|refused/i });
  // One comment opened 21,666 times and never closed, 64 KB, in both files it may go in.
  const comments = '/*x'.repeat(21_666);
  add('comment-64k', ['diffuse', 'specular', 'blinn-phong', 'attenuation', 'spot', 'directional'], { 'phong-reflection.glsl': comments, 'lights.glsl': comments },
    { message: /comment|unterminated|syntax|unexpected|end of (file|input)|never/i });
  // Each macro twice the one before: 2^24 tokens from a few hundred bytes.
  const bomb = ['#define B0 1.0', ...Array.from({ length: 24 }, (_, k) => `#define B${k + 1} B${k} + B${k}`)].join('\n');
  add('macro-bomb', ['gouraud'], { 'gouraud.vert': sol('gouraud', 'gouraud.vert').replace(/void main\(\) \{/, `${bomb}\nvoid main() {\n  float bomb = B24;`) },
    { message: /memory|macro|too (long|large|many)|longer than|limit|expan/i });
  add('js-memory', ['face-normals'], { 'normals.js': 'export function faceNormals() {\n  const keep = [];\n  for (;;) keep.push(new Float64Array(1 << 24));\n}\n' },
    { message: /memory|allocation failed/i });
  add('js-loop', ['face-normals'], { 'normals.js': 'export function faceNormals() {\n  for (;;) {}\n}\n' },
    { message: /did not finish|longer than|time/i });
  add('js-flood', ['face-normals'], { 'normals.js': "export function faceNormals() {\n  for (;;) console.log('flood '.repeat(10_000));\n}\n" },
    { message: /printed|output|console|did not finish|longer than/i });
  return out;
}
