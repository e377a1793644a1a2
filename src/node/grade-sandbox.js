// Running a student's JavaScript: one child process per submission, under Node's permission
// model. The child (src/node/grade-js-child.js) may read its own script and the one lab module it
// imports (src/grade/outcome.js, which imports nothing), and nothing else: the student's sources
// arrive on stdin, so no file of the submission, of another student or of the
// instructor is readable; no --allow-fs-write, --allow-child-process or --allow-worker, so
// writing a file, spawning a process or starting a thread is refused (ERR_ACCESS_DENIED). A
// wall-clock limit kills it (SIGKILL), --max-old-space-size bounds its heap, and what it prints
// is capped. Node 20's permission model has no switch for the network: run the batch where the
// network is off (Gradescope's autograder containers can be set so), see docs/exercises.md.
import { spawn } from 'node:child_process';
import { randomBytes } from 'node:crypto';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const CHILD = fileURLToPath(new URL('./grade-js-child.js', import.meta.url));
const CHILD_IMPORTS = [fileURLToPath(new URL('../grade/outcome.js', import.meta.url))];
const OUTPUT_LIMIT = 8 * 1024 * 1024;
// --max-old-space-size bounds V8's heap but not typed arrays' memory, which a student's code can
// ask for by the gigabyte: where util-linux's prlimit is there (Debian, Ubuntu), the child's
// address space is capped too, at the heap's limit plus the 1 GiB Node itself reserves.
const PRLIMIT = ['/usr/bin/prlimit', '/bin/prlimit'].find((p) => existsSync(p)) ?? null;

/** The command line the sandbox runs (for the docs and the tests). */
export function sandboxArgs({ memoryMb = 256 } = {}) {
  // One --allow-fs-read per file: Node 20 reads a comma in it as part of the path.
  return ['--experimental-permission', ...[CHILD, ...CHILD_IMPORTS].map((f) => `--allow-fs-read=${f}`), `--max-old-space-size=${memoryMb}`, '--disable-warning=ExperimentalWarning', CHILD];
}

/**
 * Run `calls` ([{ file, name, args }], args JSON-ready: see src/grade/cases.js encodeArgs) on
 * `modules` ({ file: source }). Resolves (never rejects) to { outcomes: [outcome | null per call],
 * failure: null | { kind: 'timeout' | 'crash' | 'output', message, call } , ms }.
 */
export function runSandboxed(modules, calls, { timeoutMs = 10_000, memoryMb = 256 } = {}) {
  const nonce = randomBytes(12).toString('hex');
  const t0 = performance.now();
  return new Promise((resolve) => {
    const node = [process.execPath, ...sandboxArgs({ memoryMb })];
    const cmd = PRLIMIT ? [PRLIMIT, `--as=${(memoryMb + 1024) * 1024 * 1024}`, '--', ...node] : node;
    // fd 3 carries the results; stdout and stderr are the student's own prints, drained and capped.
    const child = spawn(cmd[0], cmd.slice(1), { stdio: ['pipe', 'pipe', 'pipe', 'pipe'], env: {} });
    let out = '', err = '', size = 0, printed = 0, done = false, failure = null;
    const finish = () => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      const outcomes = new Array(calls.length).fill(null);
      let current = null, loading = null;
      for (const line of out.split('\n')) {
        if (!line.startsWith(`@@${nonce} `)) continue;
        const rest = line.slice(nonce.length + 3);
        let m;
        if ((m = /^result (\d+) (.*)$/.exec(rest))) {
          try { outcomes[Number(m[1])] = JSON.parse(m[2]); } catch { outcomes[Number(m[1])] = { error: 'the result could not be read' }; }
          current = null;
        } else if ((m = /^call (\d+)$/.exec(rest))) current = Number(m[1]);
        else if ((m = /^load (.*)$/.exec(rest))) loading = JSON.parse(m[1]);
      }
      if (failure) {
        failure.call = current;
        failure.loading = current === null ? loading : null;
      }
      resolve({ outcomes, failure, ms: performance.now() - t0, stderr: err.slice(0, 2000) });
    };
    const timer = setTimeout(() => {
      failure = { kind: 'timeout', message: `did not finish within ${timeoutMs / 1000} s and was stopped` };
      child.kill('SIGKILL');
    }, timeoutMs);
    const results = child.stdio[3];
    results.setEncoding('utf8');
    child.stderr.setEncoding('utf8');
    const tooMuch = () => {
      if (!failure) failure = { kind: 'output', message: `printed more than ${OUTPUT_LIMIT / 1024 / 1024} MB and was stopped` };
      child.kill('SIGKILL');
    };
    results.on('data', (d) => {
      size += d.length;
      if (size > OUTPUT_LIMIT) tooMuch(); else out += d;
    });
    child.stdout.on('data', (d) => { printed += d.length; if (printed > OUTPUT_LIMIT) tooMuch(); });
    child.stderr.on('data', (d) => { if (err.length < 65536) err += d; });
    child.on('error', (e) => { failure ??= { kind: 'crash', message: `could not start: ${e.message}` }; finish(); });
    child.on('close', (code, signal) => {
      if (!failure && !out.includes(`@@${nonce} done`)) {
        const oom = /heap out of memory|allocation failed|out of memory/i.test(err);
        failure = { kind: 'crash', message: oom ? 'ran out of memory and was stopped' : `stopped before it finished (${signal ?? `exit code ${code}`})` };
      }
      finish();
    });
    child.stdin.on('error', () => {});
    child.stdin.end(JSON.stringify({ nonce, modules, calls }));
  });
}
