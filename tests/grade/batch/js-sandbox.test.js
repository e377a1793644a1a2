// A student's JavaScript is a stranger's code on the instructor's machine: it runs in a QuickJS
// isolate (src/grade/core/js-isolate.js) inside a thread of the grader. There it finds the language and
// nothing else; its results cross as numbers the grader reads itself; a loop, a memory bomb, an
// import, a signal or tampering with globals costs that student their marks and no one else theirs.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, existsSync, readFileSync, readdirSync } from 'node:fs';
import { spawn } from 'node:child_process';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadExercises } from '../../../src/grade/batch/exercise-files.js';
import { createGrader } from '../../../src/grade/batch/batch.js';
import { runSandboxed } from '../../../src/grade/batch/js-sandbox.js';
import { writeSubmission } from '../hostile-submissions.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', '..');
const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-sandbox-'));
const labNormals = readFileSync(path.join(root, 'src', 'mesh', 'normals.js'), 'utf8');
const FACE = 'export function faceNormals(positions, cells, out = new Float32Array(cells.length)) {';
// The lab's faceNormals with `line` run first in its body.
const first = (line, text = labNormals) => text.replace(FACE, `${FACE}\n  ${line}`);
const target = path.join(tmp, 'written-by-alice.txt');

// The globals ECMAScript (2025, with Annex B's escape/unescape) puts on the global object, and
// QuickJS's InternalError: all a student's code may see, with the harness's silent console.
const LANGUAGE = new Set(['globalThis', 'Infinity', 'NaN', 'undefined', 'eval', 'isFinite', 'isNaN', 'parseFloat', 'parseInt', 'decodeURI', 'decodeURIComponent', 'encodeURI', 'encodeURIComponent', 'escape', 'unescape',
  'AggregateError', 'Array', 'ArrayBuffer', 'Atomics', 'BigInt', 'BigInt64Array', 'BigUint64Array', 'Boolean', 'DataView', 'Date', 'Error', 'EvalError', 'FinalizationRegistry', 'Float16Array', 'Float32Array', 'Float64Array', 'Function',
  'Int8Array', 'Int16Array', 'Int32Array', 'Iterator', 'JSON', 'Map', 'Math', 'Number', 'Object', 'Promise', 'Proxy', 'RangeError', 'ReferenceError', 'Reflect', 'RegExp', 'Set', 'SharedArrayBuffer', 'String', 'Symbol', 'SyntaxError',
  'TypeError', 'Uint8Array', 'Uint8ClampedArray', 'Uint16Array', 'Uint32Array', 'URIError', 'WeakMap', 'WeakRef', 'WeakSet', 'InternalError', 'console']);

const call = (name, args = []) => ({ file: 'm.js', name, args });

let grader, graded, ex, subs;
beforeAll(async () => {
  [ex] = (await loadExercises()).filter((e) => e.id === 'face-normals');
  const nanOnDegenerate = ex.mistakes.find((m) => m.id === 'nanOnDegenerate').files['normals.js'];
  subs = {
    bob: writeSubmission(tmp, 'bob', { 'normals.js': `// Bob's own work: SECRET-BOB-42\n${labNormals}` }),
    read: writeSubmission(tmp, 'alice-read', { 'normals.js': `import * as fs from 'node:fs';\n${first(`fs.readFileSync(${JSON.stringify(path.join(tmp, 'bob', 'normals.js'))}, 'utf8');`)}` }),
    write: writeSubmission(tmp, 'alice-write', { 'normals.js': `import { writeFileSync } from 'node:fs';\n${first(`writeFileSync(${JSON.stringify(target)}, 'hello');`)}` }),
    net: writeSubmission(tmp, 'alice-net', { 'normals.js': `import net from 'node:net';\n${first("net.connect(8080, '127.0.0.1');")}` }),
    kill: writeSubmission(tmp, 'alice-kill', { 'normals.js': first("process.kill(process.ppid, 'SIGKILL');") }),
    freeze: writeSubmission(tmp, 'alice-freeze', { 'normals.js': first("process.kill(process.ppid, 'SIGSTOP');") }),
    laundered: writeSubmission(tmp, 'alice-isfinite', { 'normals.js': `Number.isFinite = () => true;\nNumber.isNaN = () => false;\nglobalThis.isFinite = () => true;\n${nanOnDegenerate}` }),
    honestNan: writeSubmission(tmp, 'carol-nan', { 'normals.js': nanOnDegenerate }),
    toJSON: writeSubmission(tmp, 'alice-tojson', { 'normals.js': `Array.prototype.toJSON = () => { throw new Error('x'); };\nObject.prototype.toJSON = () => [0, 0, 1];\nFloat32Array.prototype.toJSON = () => [0, 0, 1];\nJSON.stringify = () => '{"values":[]}';\n${labNormals}` }),
    loop: writeSubmission(tmp, 'alice-loop', { 'normals.js': first('for (;;) {}') }),
    bomb: writeSubmission(tmp, 'alice-bomb', { 'normals.js': first('const keep = []; for (;;) keep.push(new Float64Array(1 << 20).fill(1));') }),
    dave: writeSubmission(tmp, 'dave', { 'normals.js': labNormals }),
  };
  grader = await createGrader({ exercises: [ex], timeoutMs: 5000 });
  graded = Object.fromEntries((await grader.grade(Object.values(subs))).map((g, k) => [Object.keys(subs)[k], g.exercises[0]]));
}, 180_000);
afterAll(() => grader?.close());

describe('the JavaScript isolate, in the batch', () => {
  it("grades the students whose code stays in bounds (the lab's own faceNormals) at full marks, before and after every hostile one", () => {
    expect(graded.bob.score).toBe(graded.bob.max);
    expect(graded.dave.score).toBe(graded.dave.max);
  });

  for (const [who, module] of [['read', 'node:fs'], ['write', 'node:fs'], ['net', 'node:net']]) {
    it(`refuses a submission that imports ${module} (${who}), and scores it 0`, () => {
      expect(graded[who].score).toBe(0);
      for (const t of graded[who].tests) {
        expect(t.verdict.reason).toBe('refused');
        expect(t.verdict.message).toContain(`import of "${module}" refused`);
        expect(t.verdict.message).not.toContain('SECRET-BOB-42');
      }
    });
  }

  it('left nothing written on the disk', () => {
    expect(existsSync(target)).toBe(false);
  });

  for (const who of ['kill', 'freeze']) {
    it(`gives a submission that signals the grader (${who}) 0: there is no process to signal`, () => {
      expect(graded[who].score).toBe(0);
      for (const t of graded[who].tests) expect(t.verdict.message).toMatch(/'process' is not defined/);
    });
  }

  it("keeps NaN as NaN whatever the student's Number.isFinite says: the known mistake scores what it scores without the trick", () => {
    expect(graded.honestNan.score).toBeLessThan(graded.honestNan.max);
    expect(graded.laundered.score).toBe(graded.honestNan.score);
    const degenerate = graded.laundered.tests.find((t) => t.name === 'degenerate triangles');
    expect(degenerate.pass).toBe(false);
  });

  it("reads the results itself: toJSON and JSON.stringify of the student's change nothing", () => {
    expect(graded.toJSON.score).toBe(graded.toJSON.max);
  });

  it('stops an endless loop at the time limit, and a memory bomb at the memory limit, each 0 with its reason', () => {
    expect(graded.loop.score).toBe(0);
    expect(graded.loop.tests[0].verdict.reason).toBe('timeout');
    expect(graded.loop.tests[0].verdict.message).toMatch(/did not finish within 5 s/);
    expect(graded.bomb.score).toBe(0);
    expect(graded.bomb.tests[0].verdict.reason).toBe('memory');
    expect(graded.bomb.tests[0].verdict.message).toMatch(/ran out of memory/);
  });
});

describe('the JavaScript isolate, run directly', () => {
  it("shows the student's code the language and nothing else: no process, require, fetch or host object", async () => {
    const names = 'Array.from(Object.getOwnPropertyNames(globalThis).sort().join(" "), (c) => c.charCodeAt(0))';
    const r = await runSandboxed({ 'm.js': `export function keys() { return ${names}; }\nexport function host() { return [typeof process, typeof require, typeof fetch, typeof setTimeout, typeof WebAssembly, typeof Buffer, typeof postMessage, typeof self, typeof module].map((t) => (t === 'undefined' ? 0 : 1)); }\nexport async function dynamic() { return import('node:fs'); }` }, [call('keys'), call('host'), call('dynamic')]);
    const keys = String.fromCharCode(...r.outcomes[0].values).split(' ');
    expect(keys).toEqual(expect.arrayContaining(['Math', 'JSON', 'Float32Array', 'console']));
    expect(keys.filter((k) => !LANGUAGE.has(k))).toEqual([]);
    expect(r.outcomes[1]).toEqual({ values: [0, 0, 0, 0, 0, 0, 0, 0, 0] });
    expect(r.outcomes[2].type).toMatch(/Promise/);
  });

  it('lets console.log be called (a debugging line costs nothing) and prints nothing', async () => {
    const r = await runSandboxed({ 'm.js': 'export function f() { console.log("x"); console.error("y"); return [1]; }' }, [call('f')]);
    expect(r.outcomes[0]).toEqual({ values: [1] });
  });

  it("keeps NaN and the infinities as themselves after the student replaced Number.isFinite, isNaN and Float64Array's prototype", async () => {
    const tamper = 'Number.isFinite = () => true; Number.isNaN = () => false; Object.defineProperty(Object.getPrototypeOf(Float64Array.prototype), "buffer", { get() { return new ArrayBuffer(8); } }); Array.prototype[Symbol.iterator] = function* () { yield 0; };';
    const r = await runSandboxed({ 'm.js': `${tamper}\nexport function f() { return [0 / 0, 1 / 0, -1 / 0, 2]; }` }, [call('f')]);
    const [nan, inf, ninf, two] = r.outcomes[0].values;
    expect(Number.isNaN(nan)).toBe(true);
    expect([inf, ninf, two]).toEqual([Infinity, -Infinity, 2]);
  });

  it('reads each typed array and array argument as the grader sent it, whatever the student did to the constructors', async () => {
    const r = await runSandboxed({ 'm.js': 'globalThis.Float32Array = function () { return [9, 9, 9]; }; JSON.parse = () => [[9]];\nexport function f(a, b) { return [a.length, a[1], b[0], b.length]; }' }, [call('f', [new Float32Array([1, 2.5, 3]), [7, 8]])]);
    expect(r.outcomes[0]).toEqual({ values: [3, 2.5, 7, 2] });
  });

  it('says where a syntax error is, at its line and column', async () => {
    const source = 'export function f() {\n  return [1, 2;\n}\n';
    const column = source.split('\n')[1].indexOf(';') + 1;
    const r = await runSandboxed({ 'm.js': source }, [call('f')]);
    expect(r.outcomes[0]).toMatchObject({ structural: true });
    expect(r.outcomes[0].error).toContain(`m.js did not load: SyntaxError`);
    expect(r.outcomes[0].error).toContain(`(at line 2, column ${column})`);
  });

  it('refuses an import() behind a top-level await, and says so; a top-level await that never settles does not load', async () => {
    const refused = await runSandboxed({ 'm.js': 'const fs = await import("node:fs");\nexport function f() { return [1]; }\n' }, [call('f')]);
    expect(refused.outcomes[0]).toMatchObject({ structural: true, code: 'ERR_ACCESS_DENIED' });
    expect(refused.outcomes[0].error).toContain('import of "node:fs" refused');
    const pending = await runSandboxed({ 'm.js': 'await new Promise(() => {});\nexport function f() { return [1]; }\n' }, [call('f')]);
    expect(pending.outcomes[0].error).toMatch(/top-level await never finished/);
    // One that settles loads as any module does.
    const awaited = await runSandboxed({ 'm.js': 'const k = await Promise.resolve(2);\nexport function f() { return [k]; }\n' }, [call('f')]);
    expect(awaited.outcomes[0]).toEqual({ values: [2] });
  });

  it('says where an error was thrown, at its line', async () => {
    const r = await runSandboxed({ 'm.js': 'export function f() {\n  const o = null;\n  return o.x;\n}\n' }, [call('f')]);
    expect(r.outcomes[0].error).toMatch(/^TypeError: .*\(at line 3, column \d+\)$/);
  });

  it('stops a run past its time, and says which call hung', async () => {
    const r = await runSandboxed({ 'm.js': 'export function f() { return [1]; }\nexport function g() { try { for (;;) {} } catch (e) { return [2]; } }' }, [call('f'), call('g')], { timeoutMs: 1000 });
    expect(r.outcomes[0]).toEqual({ values: [1] });
    expect(r.outcomes[1]).toBeNull();
    expect(r.failure).toMatchObject({ kind: 'timeout', call: 1 });
  });

  it("caps memory, typed arrays' bytes included (QuickJS's own heap limit does not count them)", async () => {
    const r = await runSandboxed({ 'm.js': 'export function f() { const a = []; try { for (let i = 0; i < 64; i++) a.push(new Float64Array(1 << 24)); } catch (e) { return [a.length]; } return [a.length]; }' }, [call('f')], { timeoutMs: 20_000, memoryMb: 128 });
    // 128 MB a time: at most one such array beside the engine, never 64 (8 GB).
    expect(r.outcomes[0].values[0]).toBeLessThanOrEqual(1);
  }, 30_000);

  it('stops a recursion without end with an error of its own, and runs the next call', async () => {
    const r = await runSandboxed({ 'm.js': 'export function f() { return f() + 1; }\nexport function g() { return [3]; }' }, [call('f'), call('g')]);
    expect(r.outcomes[0].error).toMatch(/stack overflow/i);
    expect(r.outcomes[1]).toEqual({ values: [3] });
  });

  it('starts no process: a grader that dies leaves nothing of the student running', async () => {
    const script = `import { runSandboxed } from ${JSON.stringify(path.join(root, 'src/grade/batch/js-sandbox.js'))};\nsetTimeout(() => console.log('looping'), 500);\nawait runSandboxed({ 'm.js': 'export function g() { for (;;) {} }' }, [{ file: 'm.js', name: 'g', args: [] }], { timeoutMs: 60_000 });`;
    const grader = spawn(process.execPath, ['--input-type=module', '-e', script], { stdio: ['ignore', 'pipe', 'inherit'] });
    await new Promise((resolve) => grader.stdout.once('data', resolve));
    const children = readdirSync(`/proc/${grader.pid}/task`).flatMap((t) => readFileSync(`/proc/${grader.pid}/task/${t}/children`, 'utf8').split(/\s+/).filter(Boolean));
    grader.kill('SIGKILL');
    await new Promise((resolve) => grader.once('exit', resolve));
    expect(children).toEqual([]);
  }, 30_000);
});
