#!/usr/bin/env node
// npm run bench [-- NAME ...]: run bench/NAME.bench.mjs, or every bench when none is named.
// Each runs in its own Node process (with ?raw imports registered, under xvfb-run -a when
// there is no display, for the ones that render). Speed goals live here, never in tests:
// timings on a shared machine are noisy, so each bench measures the things it compares side
// by side in one run and reports ratios with the peer's version. The timings the tests used to
// assert live here: `practice` (the Practice page's keystroke -> verdict latency, in Chromium)
// and `obj-hostile` (parseOBJ on pathological text).
import { spawnSync } from 'node:child_process';
import { readdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '..');
const all = readdirSync(here).filter((f) => f.endsWith('.bench.mjs')).map((f) => f.replace(/\.bench\.mjs$/, '')).sort();
const names = process.argv.slice(2).filter((a) => !a.startsWith('-'));
const flags = process.argv.slice(2).filter((a) => a.startsWith('-'));
const unknown = names.filter((n) => !all.includes(n));
if (unknown.length) {
  process.stderr.write(`bench: no bench named ${unknown.join(', ')}; there are: ${all.join(', ')}\n`);
  process.exit(2);
}
let failed = 0;
for (const name of names.length ? names : all) {
  process.stdout.write(`\n== bench ${name}\n`);
  const node = [process.execPath, '--expose-gc', '--import', path.join(root, 'scripts', 'register-raw.mjs'), path.join(here, `${name}.bench.mjs`), ...flags];
  const cmd = process.env.DISPLAY ? node : ['xvfb-run', '-a', '-s', '-screen 0 1280x1024x24', ...node];
  const r = spawnSync(cmd[0], cmd.slice(1), { stdio: 'inherit', cwd: root });
  if (r.status !== 0) failed++;
}
process.exit(failed ? 1 : 0);
