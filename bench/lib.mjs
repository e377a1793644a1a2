// Small helpers shared by the benches: timing by medians, peer versions, results on disk.
import { mkdirSync, writeFileSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
export const RESULTS = path.join(ROOT, 'results');
const require = createRequire(import.meta.url);

/** Median of `runs` timings of fn() in milliseconds (after `warmup` untimed calls). */
export function medianMs(fn, { runs = 7, warmup = 2 } = {}) {
  for (let k = 0; k < warmup; k++) fn();
  const t = [];
  for (let k = 0; k < runs; k++) {
    globalThis.gc?.();
    const t0 = performance.now();
    fn();
    t.push(performance.now() - t0);
  }
  t.sort((a, b) => a - b);
  return t[Math.floor(t.length / 2)];
}

/** Time several candidates interleaved (a, b, a, b, ...) so machine noise hits them alike. */
export function compareMs(candidates, { runs = 7, warmup = 2 } = {}) {
  const names = Object.keys(candidates);
  for (let k = 0; k < warmup; k++) for (const n of names) candidates[n]();
  const t = Object.fromEntries(names.map((n) => [n, []]));
  for (let k = 0; k < runs; k++) {
    for (const n of names) {
      globalThis.gc?.();
      const t0 = performance.now();
      candidates[n]();
      t[n].push(performance.now() - t0);
    }
  }
  return Object.fromEntries(names.map((n) => {
    const s = t[n].sort((a, b) => a - b);
    return [n, s[Math.floor(s.length / 2)]];
  }));
}

/** The installed version of an npm package (for the peer's line in a report). */
export function versionOf(pkg) {
  try {
    return JSON.parse(readFileSync(require.resolve(`${pkg}/package.json`), 'utf8')).version;
  } catch {
    return JSON.parse(readFileSync(path.join(ROOT, 'node_modules', pkg, 'package.json'), 'utf8')).version;
  }
}

export function writeResult(name, data) {
  mkdirSync(RESULTS, { recursive: true });
  const file = path.join(RESULTS, `${name}.json`);
  writeFileSync(file, `${JSON.stringify({ date: new Date().toISOString(), node: process.version, ...data }, null, 2)}\n`);
  return file;
}

export function table(rows, columns) {
  const widths = columns.map((c) => Math.max(c.length, ...rows.map((r) => String(r[c]).length)));
  const line = (cells) => `| ${cells.map((x, i) => String(x).padEnd(widths[i])).join(' | ')} |`;
  return [line(columns), line(widths.map((w) => '-'.repeat(w))), ...rows.map((r) => line(columns.map((c) => r[c])))].join('\n');
}
