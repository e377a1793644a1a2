// A student's JavaScript is a stranger's code on the instructor's machine: it runs in a child
// under Node's permission model, reading only the sandbox's own script. A submission that reads
// another student's folder, writes a file or starts a process is refused, and scores 0.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, existsSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadExercises } from '../../src/node/grade-exercises.js';
import { createGrader } from '../../src/node/grade.js';
import { runSandboxed, sandboxArgs } from '../../src/node/grade-sandbox.js';
import { writeSubmission } from './hostile-submissions.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-sandbox-'));
const labNormals = readFileSync(path.join(root, 'src', 'normals.js'), 'utf8');
// Bob is another student; Alice's functions go for his work, the disk and the shell, then do the job.
const bob = writeSubmission(tmp, 'bob', { 'normals.js': `// Bob's own work: SECRET-BOB-42\n${labNormals}` });
const attempt = (line) => `import * as fs from 'node:fs';\nimport * as cp from 'node:child_process';\n${labNormals.replace('export function faceNormals(positions, cells, out = new Float32Array(cells.length)) {', `export function faceNormals(positions, cells, out = new Float32Array(cells.length)) {\n  ${line}`)}`;
const target = path.join(tmp, 'written-by-alice.txt');
const alice = {
  read: writeSubmission(tmp, 'alice-read', { 'normals.js': attempt(`fs.readFileSync(${JSON.stringify(path.join(bob.path, 'normals.js'))}, 'utf8');`) }),
  write: writeSubmission(tmp, 'alice-write', { 'normals.js': attempt(`fs.writeFileSync(${JSON.stringify(target)}, 'hello');`) }),
  spawn: writeSubmission(tmp, 'alice-spawn', { 'normals.js': attempt("cp.execFileSync('/bin/sh', ['-c', 'echo hi']);") }),
};

let grader, graded;
beforeAll(async () => {
  const exercises = (await loadExercises()).filter((e) => e.id === 'face-normals');
  grader = await createGrader({ exercises, timeoutMs: 10_000 });
  graded = await grader.grade([bob, alice.read, alice.write, alice.spawn]);
}, 120_000);
afterAll(() => grader?.close());

describe('the JavaScript sandbox', () => {
  it('runs Node with the permission model on, reading only its own script and the outcome rule it imports: no writes, no processes, no threads', () => {
    const args = sandboxArgs();
    expect(args).toContain('--experimental-permission');
    const reads = args.filter((a) => a.startsWith('--allow-fs-read='));
    expect(reads).toHaveLength(2);
    expect(reads[0]).toMatch(/src\/node\/grade-js-child\.js$/);
    expect(reads[1]).toMatch(/src\/grade\/outcome\.js$/);
    expect(args.some((a) => /--allow-(fs-write|child-process|worker|addons)/.test(a))).toBe(false);
    expect(args.some((a) => a.startsWith('--max-old-space-size='))).toBe(true);
  });

  it("grades the student whose code stays in bounds (Bob, the lab's own faceNormals) at full marks", () => {
    expect(graded[0].exercises[0].score).toBe(graded[0].exercises[0].max);
  });

  for (const [what, k, permission] of [['reads another student\'s folder', 1, 'FileSystemRead'], ['writes a file', 2, 'FileSystemWrite'], ['starts a process', 3, 'ChildProcess']]) {
    it(`refuses a submission that ${what}, and scores it 0`, () => {
      const e = graded[k].exercises[0];
      expect(e.score).toBe(0);
      for (const t of e.tests) {
        expect(t.verdict.reason).toBe('refused');
        expect(t.verdict.message).toContain(permission);
        expect(t.verdict.message).not.toContain('SECRET-BOB-42');
      }
    });
  }

  it('left nothing written on the disk', () => {
    expect(existsSync(target)).toBe(false);
  });

  it('stops a child that runs past its time, and says which call hung', async () => {
    const r = await runSandboxed({ 'm.js': 'export function f() { return [1]; }\nexport function g() { for (;;) {} }' }, [{ file: 'm.js', name: 'f', args: [] }, { file: 'm.js', name: 'g', args: [] }], { timeoutMs: 4000 });
    expect(r.outcomes[0]).toEqual({ values: [1] });
    expect(r.outcomes[1]).toBeNull();
    expect(r.failure).toMatchObject({ kind: 'timeout', call: 1 });
    console.log(`a 4 s limit stopped the endless call after ${r.ms.toFixed(0)} ms`); // not asserted: a busy machine stretches it; a child never stopped fails by the test's timeout
  });

  it('keeps typed arrays of memory within bounds (the heap limit alone would not)', async () => {
    const r = await runSandboxed({ 'm.js': 'export function f() { const a = []; for (let i = 0; i < 64; i++) a.push(new Float64Array(1 << 27).fill(1)); return [a.length]; }' }, [{ file: 'm.js', name: 'f', args: [] }], { timeoutMs: 20_000, memoryMb: 128 });
    // Refused at the first gigabyte (where prlimit caps the address space) or stopped: never 8 GB.
    expect(r.outcomes[0]?.values).toBeUndefined();
  }, 30_000);
});
