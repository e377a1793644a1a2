// The shader preprocessor, in JS, for the lab's own switches only.
//
// `#include "file"` pastes a shader file (once). `#if` / `#elif` / `#else` / `#endif`,
// `#ifdef` / `#ifndef` are decided here when every name they test is one of `defines`, so the
// generated source holds only the code the scene needs: a student reading a one-directional-
// light program sees no point or spot code at all. A conditional on any other name (such as
// GL_FRAGMENT_PRECISION_HIGH, which only the GPU knows) is left in place for the GLSL compiler.
// Expressions: integers, defined names, ( ), !, unary -, * / %, + -, < <= > >=, == !=, &&, ||.
// Parsed by a tiny recursive-descent parser: no eval.

const DIRECTIVE = /^[ \t]*#[ \t]*(if|ifdef|ifndef|elif|else|endif|include)\b[ \t]*(.*?)[ \t]*(?:\/\/.*)?$/;

function tokenize(expr) {
  const tokens = [];
  const re = /\s*(\d+|[A-Za-z_]\w*|&&|\|\||==|!=|<=|>=|[()!<>+\-*/%])/y;
  let m;
  let i = 0;
  while (i < expr.length) {
    re.lastIndex = i;
    m = re.exec(expr);
    if (!m) {
      if (/^\s*$/.test(expr.slice(i))) break;
      throw new Error(`cannot read "${expr.slice(i)}"`);
    }
    tokens.push(m[1]);
    i = re.lastIndex;
  }
  return tokens;
}

/** Evaluate a #if expression; returns null when it names something not in `defines`. */
export function evaluateCondition(expr, defines) {
  const tokens = tokenize(expr);
  let pos = 0;
  let unknown = false;
  const peek = () => tokens[pos];
  const next = () => tokens[pos++];
  const primary = () => {
    const t = next();
    if (t === undefined) throw new Error('unexpected end of expression');
    if (t === '(') {
      const v = or();
      if (next() !== ')') throw new Error('missing )');
      return v;
    }
    if (t === '!') return primary() ? 0 : 1;
    if (t === '-') return -primary();
    if (/^\d+$/.test(t)) return Number(t);
    if (t === 'defined') {
      const paren = peek() === '(';
      if (paren) next();
      const name = next();
      if (paren && next() !== ')') throw new Error('missing ) after defined');
      if (!(name in defines)) { unknown = true; return 0; }
      return 1;
    }
    if (/^[A-Za-z_]\w*$/.test(t)) {
      if (!(t in defines)) { unknown = true; return 0; }
      const v = Number(defines[t]);
      if (!Number.isFinite(v)) throw new Error(`${t} is not a number`);
      return v;
    }
    throw new Error(`unexpected "${t}"`);
  };
  const binary = (sub, ops, apply) => () => {
    let v = sub();
    while (ops.includes(peek())) {
      const op = next();
      v = apply(op, v, sub());
    }
    return v;
  };
  const mul = binary(primary, ['*', '/', '%'], (op, a, b) => (op === '*' ? a * b : op === '/' ? Math.trunc(a / b) : a % b));
  const add = binary(mul, ['+', '-'], (op, a, b) => (op === '+' ? a + b : a - b));
  const rel = binary(add, ['<', '<=', '>', '>='], (op, a, b) => Number(op === '<' ? a < b : op === '<=' ? a <= b : op === '>' ? a > b : a >= b));
  const eq = binary(rel, ['==', '!='], (op, a, b) => Number(op === '==' ? a === b : a !== b));
  const and = binary(eq, ['&&'], (_, a, b) => Number(Boolean(a) && Boolean(b)));
  const or = binary(and, ['||'], (_, a, b) => Number(Boolean(a) || Boolean(b)));
  const value = or();
  if (pos !== tokens.length) throw new Error(`unexpected "${tokens[pos]}"`);
  return unknown ? null : Boolean(value);
}

// `// @unroll` on the line before `for (int k = 0; k < COUNT; k++) {` (COUNT a define): the
// loop is written out COUNT times with k replaced by 0, 1, ..., each copy in its own block.
// Some GPUs and software rasterizers index uniform arrays with a loop variable slowly (three.js
// unrolls its light loops for the same reason); the shader file keeps the readable loop.
const UNROLL_MARK = /^[ \t]*\/\/ @unroll\b/;
const UNROLL_FOR = /^([ \t]*)for \(int (\w+) = 0; \2 < (\w+); \2\+\+\) \{[ \t]*$/;

function unrollLoops(lines, defines, where) {
  const out = [];
  for (let i = 0; i < lines.length; i++) {
    if (!UNROLL_MARK.test(lines[i])) { out.push(lines[i]); continue; }
    const m = UNROLL_FOR.exec(lines[i + 1] ?? '');
    if (!m) throw new Error(`shader ${where}: // @unroll must stand before "for (int k = 0; k < COUNT; k++) {"`);
    const [, indent, index, countName] = m;
    const count = Number(defines[countName]);
    if (!Number.isInteger(count)) throw new Error(`shader ${where}: // @unroll needs ${countName} defined as an integer`);
    // The body: up to the brace that closes the loop.
    let depth = 1;
    let j = i + 2;
    const body = [];
    for (; j < lines.length; j++) {
      for (const ch of lines[j]) { if (ch === '{') depth++; else if (ch === '}') depth--; }
      if (depth === 0) break;
      body.push(lines[j]);
    }
    if (depth !== 0) throw new Error(`shader ${where}: unterminated loop after // @unroll`);
    const word = new RegExp(`\\b${index}\\b`, 'g');
    out.push(`${indent}// ${lines[i + 1].trim()} (unrolled: ${countName} = ${count})`);
    for (let k = 0; k < count; k++) {
      out.push(`${indent}{ // ${index} = ${k}`);
      for (const l of body) out.push(l.replace(word, String(k)));
      out.push(`${indent}}`);
    }
    i = j; // the closing brace
  }
  return out;
}

/**
 * Expand `name` from `files`: includes pasted (each file once), known conditionals decided.
 * `defines` are also written as #define lines at the top, so the GPU sees the same values.
 */
export function preprocess(name, files, defines = {}) {
  const seen = new Set();
  const out = [];
  // Each open conditional: { mode: 'decide' | 'pass', taken, active, parentActive }.
  const stack = [];
  const active = () => stack.every((s) => s.mode === 'pass' || s.active);
  const fail = (file, line, msg) => { throw new Error(`shader ${file}:${line}: ${msg}`); };

  const expand = (file, from) => {
    const text = files[file];
    if (text === undefined) throw new Error(`shader ${from ? `${from}: ` : ''}#include "${file}": no such shader file`);
    if (seen.has(file)) return;
    seen.add(file);
    const depth = stack.length;
    const lines = text.split('\n');
    if (lines[lines.length - 1] === '') lines.pop();
    lines.forEach((line, idx) => {
      const m = DIRECTIVE.exec(line);
      if (!m) { if (active()) out.push(line); return; }
      const [, kind, arg] = m;
      const cond = (expr) => {
        try { return evaluateCondition(expr, defines); } catch (err) { return fail(file, idx + 1, `#${kind} ${expr}: ${err.message}`); }
      };
      if (kind === 'include') {
        if (!active()) return;
        const inc = /^"([^"]+)"$/.exec(arg);
        if (!inc) fail(file, idx + 1, `#include needs "file", got ${arg}`);
        out.push(`// ---- begin ${inc[1]}`);
        expand(inc[1], file);
        out.push(`// ---- end ${inc[1]}`);
      } else if (kind === 'if' || kind === 'ifdef' || kind === 'ifndef') {
        const expr = kind === 'if' ? arg : `${kind === 'ifndef' ? '!' : ''}defined(${arg})`;
        const v = cond(expr);
        if (v === null) { stack.push({ mode: 'pass' }); if (active()) out.push(line); } else stack.push({ mode: 'decide', taken: v, active: v });
      } else if (kind === 'elif') {
        const top = stack[stack.length - 1];
        if (!top) fail(file, idx + 1, '#elif without #if');
        if (top.mode === 'pass') { if (active()) out.push(line); return; }
        if (top.taken) { top.active = false; return; }
        const v = cond(arg);
        if (v === null) fail(file, idx + 1, `#elif ${arg}: mixes a lab switch with a name only the GPU knows`);
        top.active = v;
        top.taken = v;
      } else if (kind === 'else') {
        const top = stack[stack.length - 1];
        if (!top) fail(file, idx + 1, '#else without #if');
        if (top.mode === 'pass') { if (active()) out.push(line); return; }
        top.active = !top.taken;
        top.taken = true;
      } else if (kind === 'endif') {
        const top = stack.pop();
        if (!top) fail(file, idx + 1, '#endif without #if');
        if (top.mode === 'pass' && active()) out.push(line);
      }
    });
    if (stack.length !== depth) fail(file, lines.length, 'unterminated #if');
  };

  const header = Object.entries(defines).map(([k, v]) => `#define ${k} ${v}`);
  expand(name, null);
  return `${[...header, `// ---- ${name}`, ...unrollLoops(out, defines, name)].join('\n')}\n`;
}
