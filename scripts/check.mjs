#!/usr/bin/env node
// npm run check -- SUBMISSION [--exercise <id>|all] [--exercises DIR]
// For a student working locally: the grader's verdicts on SUBMISSION (a folder with the files
// the exercises name) as vitest tests, one per exercise scene; a failing scene writes its
// pictures (yours, the reference, the difference map) to check-results/. Without a display it
// runs under xvfb-run -a (headless-gl needs one).
import { spawnSync } from 'node:child_process';
import { existsSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const USAGE = 'usage: npm run check -- SUBMISSION [--exercise <id>|all] [--exercises DIR]';
const fail = (m) => { process.stderr.write(`check: ${m}\n${USAGE}\n`); process.exit(2); };
let args;
try {
  args = parseArgs({ allowPositionals: true, options: { exercise: { type: 'string' }, exercises: { type: 'string' }, help: { type: 'boolean', short: 'h' } } });
} catch (err) {
  fail(err.message);
}
if (args.values.help) { process.stdout.write(`${USAGE}\n`); process.exit(0); }
if (args.positionals.length !== 1) fail('give one SUBMISSION folder');
const submission = path.resolve(args.positionals[0]);
if (!existsSync(submission) || !(statSync(submission).isDirectory() || submission.endsWith('.json'))) fail(`${submission} is not a folder (or a .json submission)`);

const env = {
  ...process.env,
  GRADE_CHECK_SUBMISSION: submission,
  GRADE_CHECK_OUT: path.resolve('check-results'),
  ...(args.values.exercise ? { GRADE_CHECK_EXERCISE: args.values.exercise } : {}),
  ...(args.values.exercises ? { GRADE_CHECK_EXERCISES: path.resolve(args.values.exercises) } : {}),
};
const vitest = [process.execPath, path.join(root, 'node_modules', 'vitest', 'vitest.mjs'), 'run', 'tests/grade/check.test.js'];
const cmd = process.env.DISPLAY ? vitest : ['xvfb-run', '-a', '-s', '-screen 0 640x480x24', ...vitest];
const r = spawnSync(cmd[0], cmd.slice(1), { stdio: 'inherit', cwd: root, env });
if (r.error) { process.stderr.write(`check: could not start ${cmd[0]}: ${r.error.message}\n`); process.exit(1); }
process.exit(r.status ?? 1);
