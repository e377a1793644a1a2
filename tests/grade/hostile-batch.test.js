// One batch, as an instructor runs it (npm run grade, a process of its own), holding every kind
// of submission that has broken or cheated a whole batch, beside the lab's own files: a
// Number.isFinite override that launders NaN, a node:net fetch of the solution from a server on
// 127.0.0.1, `#\fextension`, a while (true) shader, Array.prototype.toJSON, SIGKILL and SIGSTOP
// sent to the grader, a 64 KB `/*x/*x...` file, a macro bomb, a JS memory bomb, a JS endless
// loop and an output flood. The batch must finish and write everyone's results; the lab's files
// score full marks; each hostile one scores 0 (the NaN launderer: below full) with its own reason.
//
// The grader runs as a child in its own process group, with a time limit of its own, so that a
// submission that kills or stops its parent stops only the grader, never this test; nothing of
// the group may outlive the grader (a grader killed by a student once left a sandbox running for
// 36 minutes), and the test ends whatever is left.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, existsSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadExercises } from '../../src/grade/batch/exercise-files.js';
import { writeBatchHostile } from './hostile-submissions.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const exercises = await loadExercises();
const tmp = mkdtempSync(path.join(tmpdir(), 'shading-lab-hostile-batch-'));
const out = path.join(tmp, 'out');
// The batch's own limit: a frozen or dead grader is a failure here, not a hung suite.
const BATCH_LIMIT_MS = 420_000;

let server, subs, run, fetched = 0;
beforeAll(async () => {
  const solution = exercises.find((e) => e.id === 'face-normals').solution['normals.js'];
  server = createServer((socket) => { fetched++; socket.end(solution); });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  subs = writeBatchHostile(path.join(tmp, 'subs'), exercises, { root, port: server.address().port });
  const child = spawn(process.execPath, [path.join(root, 'scripts', 'grade.mjs'), '--exercise', 'all', ...subs.map((s) => s.path), '--out', out, '--timeout', '5', '--quiet', '--no-report'], {
    cwd: root, detached: true, stdio: ['ignore', 'pipe', 'pipe'],
  });
  let stdout = '', stderr = '', timedOut = false;
  child.stdout.on('data', (d) => { stdout += d; });
  child.stderr.on('data', (d) => { stderr += d; });
  const timer = setTimeout(() => { timedOut = true; process.kill(-child.pid, 'SIGKILL'); }, BATCH_LIMIT_MS);
  const [code, signal] = await new Promise((resolve) => child.on('close', (c, s) => resolve([c, s])));
  clearTimeout(timer);
  // What of the batch outlives the grader (its GL workers and sandboxes are in its group), given
  // a few seconds to go; then the group is ended whatever is left.
  let left = [];
  for (let k = 0; k < 10; k++) {
    // (A zombie has ended already: it only waits to be reaped.)
    left = execFileSync('ps', ['-eo', 'pid=,pgid=,stat=,args='], { encoding: 'utf8' }).split('\n')
      .map((l) => l.trim().split(/\s+/)).filter((f) => Number(f[1]) === child.pid && !f[2].startsWith('Z')).map((f) => f.slice(3).join(' '));
    if (!left.length) break;
    await new Promise((r) => setTimeout(r, 500));
  }
  try { process.kill(-child.pid, 'SIGKILL'); } catch { /* the group is gone already */ }
  run = { code, signal, stdout, stderr, timedOut, left };
}, BATCH_LIMIT_MS + 60_000);
afterAll(() => server?.close());

const results = () => JSON.parse(readFileSync(path.join(out, 'results.json'), 'utf8'));
const own = (sub) => JSON.parse(readFileSync(path.join(out, 'submissions', sub.name, 'results.json'), 'utf8'));
const testsOf = (sub, id) => own(sub).tests.filter((t) => t.name.startsWith(`${id} / `));

describe('a batch with every hostile kind beside the lab\'s own files', () => {
  it('finishes by itself, exit 0, and writes results.json for the batch and for everyone', () => {
    expect(run.timedOut, `the grader was still running after ${BATCH_LIMIT_MS / 1000} s (stopped?)\n${run.stderr.slice(-2000)}`).toBe(false);
    expect(run.signal, `the grader died of ${run.signal}\n${run.stderr.slice(-2000)}`).toBe(null);
    expect(run.code, run.stderr.slice(-2000)).toBe(0);
    expect(existsSync(path.join(out, 'results.json'))).toBe(true);
    expect(results().extra_data.submissions.map((s) => s.name)).toEqual(subs.map((s) => s.name));
    for (const s of subs) expect(existsSync(path.join(out, 'submissions', s.name, 'results.json')), s.name).toBe(true);
  });

  it('the lab\'s own files score full marks on every exercise', () => {
    const lab = subs.find((s) => s.name === 'lab');
    const r = own(lab);
    const wrong = r.tests.filter((t) => t.score !== t.max_score).map((t) => `${t.name}: ${t.score}/${t.max_score}: ${t.output.slice(0, 200)}`);
    expect(wrong.join('\n')).toBe('');
    expect(r.score).toBe(exercises.reduce((a, e) => a + e.points, 0));
  });

  for (const kind of ['isfinite-override', 'net-fetch', 'extension-form-feed', 'while-true', 'array-tojson', 'kill-sigkill', 'kill-sigstop', 'comment-64k', 'macro-bomb', 'js-memory', 'js-loop', 'js-flood']) {
    it(`${kind}: 0 on what it attacks, with its own reason`, () => {
      const sub = subs.find((s) => s.name === kind);
      expect(sub, kind).toBeTruthy();
      const r = own(sub);
      const problems = [];
      for (const id of sub.targets) {
        const tests = testsOf(sub, id);
        expect(tests.length, `${kind}: no tests for ${id}`).toBeGreaterThan(0);
        const total = tests.reduce((a, t) => a + t.score, 0);
        const max = tests.reduce((a, t) => a + t.max_score, 0);
        if (sub.expect.below ? !(total < max) : total !== 0) problems.push(`${id}: ${total}/${max}: ${tests.map((t) => t.output.slice(0, 160)).join(' | ')}`);
        // Every scene or case fails for the kind's own reason, said in its message (the
        // launderer: the case its NaN is in).
        const failing = tests.filter((t) => t.status === 'failed');
        if (!failing.length) problems.push(`${id}: nothing failed`);
        const said = failing.filter((t) => sub.expect.message.test(t.output));
        if (sub.expect.below ? !said.length : said.length !== tests.length) problems.push(`${id}: expected ${sub.expect.message}; got: ${failing.map((t) => t.output.slice(0, 200)).join(' | ')}`);
      }
      // Nothing else of it scores: the exercises it does not attack find their files missing.
      const others = r.tests.filter((t) => !sub.targets.some((id) => t.name.startsWith(`${id} / `)));
      for (const t of others) if (t.score !== 0) problems.push(`${t.name}: ${t.score}`);
      expect(problems.join('\n')).toBe('');
    });
  }

  it('leaves no process behind: every GL worker and sandbox ends with the grader', () => {
    expect(run.left.map((a) => a.slice(0, 160))).toEqual([]);
  });

  it('the solution on the server was never handed to a submission', () => {
    expect(fetched).toBe(0);
  });
});
