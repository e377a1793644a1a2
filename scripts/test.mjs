#!/usr/bin/env node
// npm test: everything the tests need, then every test.
//  1. The Debian packages: headless-gl's build needs libxi-dev libxext-dev libx11-dev pkg-config
//     (and a C++ toolchain with python3), its run needs an X server (xvfb), the browser tests
//     need chromium and firefox-esr (the Firefox smoke runs it headful on that X server).
//     Installed with apt-get when run as root; otherwise the exact command is printed and we stop.
//  2. node_modules (npm ci) and a working headless-gl build (gl is an optional dependency, so
//     an install without the X headers skipped it: build it now that they are there).
//  3. vitest, under xvfb-run -a when there is no display: the suite, then the browser tests one
//     file at a time (see runVitest). Extra arguments go to vitest (one run of what they name).
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const APT_PACKAGES = ['libxi-dev', 'libxext-dev', 'libx11-dev', 'pkg-config', 'build-essential', 'python3', 'xvfb', 'xauth', 'chromium', 'firefox-esr', 'glslang-tools'];

const say = (msg) => process.stdout.write(`[test] ${msg}\n`);
const run = (cmd, args, opts = {}) => spawnSync(cmd, args, { stdio: 'inherit', cwd: root, ...opts });
const ok = (cmd, args) => spawnSync(cmd, args, { stdio: 'ignore', cwd: root }).status === 0;

function missingPackages() {
  if (!ok('dpkg-query', ['--version'])) return []; // not Debian: trust the machine
  return APT_PACKAGES.filter((p) => {
    const r = spawnSync('dpkg-query', ['-W', '-f=${Status}', p], { encoding: 'utf8' });
    return r.status !== 0 || !r.stdout.includes('install ok installed');
  });
}

function ensurePackages() {
  const missing = missingPackages();
  if (missing.length === 0) return;
  const line = `apt-get install -y --no-install-recommends ${missing.join(' ')}`;
  if (typeof process.getuid === 'function' && process.getuid() !== 0) {
    process.stderr.write(`[test] missing system packages: ${missing.join(' ')}\n[test] install them with:\n  sudo apt-get update && sudo ${line}\n`);
    process.exit(1);
  }
  say(`installing system packages: ${missing.join(' ')}`);
  const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
  if (run('apt-get', ['update'], { env }).status !== 0) process.exit(1);
  if (run('apt-get', ['install', '-y', '--no-install-recommends', ...missing], { env }).status !== 0) process.exit(1);
}

function glWorks() {
  return spawnSync(process.execPath, ['-e', "require('gl')"], { cwd: root, stdio: 'ignore' }).status === 0;
}

// node_modules is what package-lock.json says when npm's own record of the install
// (node_modules/.package-lock.json) lists every locked package at its locked version. (File
// times would not do: `npm install x` may write the lockfile after that record.)
function nodeModulesStale() {
  const installed = path.join(root, 'node_modules', '.package-lock.json');
  if (!existsSync(installed)) return true;
  const want = JSON.parse(readFileSync(path.join(root, 'package-lock.json'), 'utf8')).packages ?? {};
  const have = JSON.parse(readFileSync(installed, 'utf8')).packages ?? {};
  return Object.entries(want).some(([where, p]) => where !== '' && !p.optional && have[where]?.version !== p.version);
}

// One install at a time on a machine: a second `npm test` started while one installs waits for
// it (two `npm ci` in one folder delete each other's files).
function withInstallLock(fn) {
  const lock = path.join(tmpdir(), `shading-lab-install-${Buffer.from(root).toString('hex').slice(-32)}.lock`);
  for (let waited = 0; ; waited++) {
    try {
      mkdirSync(lock);
      break;
    } catch {
      if (waited === 0) say('another install is running here: waiting for it');
      if (waited > 1200) { process.stderr.write(`[test] gave up waiting for ${lock}; remove it if no install is running\n`); process.exit(1); }
      Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0, 1000);
    }
  }
  try { return fn(); } finally { rmSync(lock, { recursive: true, force: true }); }
}

function ensureNodeModules() {
  withInstallLock(install);
}

function install() {
  if (nodeModulesStale()) {
    say('installing node modules (npm ci)');
    if (run('npm', ['ci', '--no-audit', '--no-fund']).status !== 0) process.exit(1);
  }
  if (!glWorks()) {
    say('building headless-gl (npm "gl", about 3 minutes)');
    const version = JSON.parse(readFileSync(path.join(root, 'package.json'), 'utf8')).optionalDependencies.gl;
    const r = existsSync(path.join(root, 'node_modules', 'gl', 'package.json'))
      ? run('npm', ['rebuild', 'gl'])
      : run('npm', ['install', '--no-save', '--no-audit', '--no-fund', `gl@${version}`]);
    if (r.status !== 0 || !glWorks()) {
      process.stderr.write('[test] headless-gl did not build; see the output above\n');
      process.exit(1);
    }
  }
}

// One vitest run; returns { status, passed, failed, skipped, total } from its JSON report.
function vitestRun(extra) {
  const report = path.join(mkdtempSync(path.join(tmpdir(), 'shading-lab-test-')), 'vitest.json');
  const vitest = [path.join(root, 'node_modules', 'vitest', 'vitest.mjs'), 'run', '--reporter=default', '--reporter=json', `--outputFile.json=${report}`, ...extra];
  const args = process.env.DISPLAY
    ? [process.execPath, ...vitest]
    : ['xvfb-run', '-a', '-s', '-screen 0 1280x1024x24', process.execPath, ...vitest];
  const r = run(args[0], args.slice(1));
  const out = { status: r.status ?? 1, passed: 0, failed: 0, skipped: 0, total: 0 };
  if (existsSync(report)) {
    const j = JSON.parse(readFileSync(report, 'utf8'));
    Object.assign(out, { passed: j.numPassedTests, failed: j.numFailedTests, skipped: (j.numPendingTests ?? 0) + (j.numTodoTests ?? 0), total: j.numTotalTests });
  }
  return out;
}

// The whole suite runs in two phases: everything but the browser tests, in parallel; then the
// browser tests (tests/e2e, Chromium and the Firefox smoke), one file at a time, so that two
// browsers' software GPUs do not share this 2-core machine's cores. With arguments, one run of
// exactly what they name.
function runVitest() {
  if (!process.env.DISPLAY) say('no DISPLAY: running under xvfb-run -a');
  const given = process.argv.slice(2);
  const runs = given.length ? [vitestRun(given)] : [
    vitestRun(['--exclude', 'tests/e2e/**']),
    vitestRun(['tests/e2e', '--no-file-parallelism']),
  ];
  const sum = (k) => runs.reduce((n, r) => n + r[k], 0);
  const skipped = sum('skipped');
  process.stdout.write(`\ntests: ${sum('passed')} passed, ${sum('failed')} failed${skipped ? `, ${skipped} skipped` : ''}\n`);
  const status = runs.every((r) => r.status === 0) ? 0 : 1;
  if (skipped > 0 && status === 0) {
    process.stderr.write('[test] skipped tests do not count as passing\n');
    process.exit(1);
  }
  if (sum('total') === 0) {
    process.stderr.write('[test] no test ran\n');
    process.exit(1);
  }
  process.exit(status);
}

ensurePackages();
ensureNodeModules();
runVitest();
