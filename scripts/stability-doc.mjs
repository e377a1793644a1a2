#!/usr/bin/env node
// Writes docs/stability.md's table from tests/stability/cases.js, so the page and the suite list
// the same cases: node scripts/stability-doc.mjs > /tmp/table.md, then paste (or check a diff).
import { CASES } from '../tests/stability/cases.js';

const esc = (s) => String(s).replace(/\|/g, '\\|');
process.stdout.write('| case | hazard | guard | outcome |\n| --- | --- | --- | --- |\n');
for (const c of CASES) {
  const outcome = c.expect === 'image' ? (c.dark ? 'renders, dark by design' : 'renders, no NaN') : `refused: \`${esc(c.expect.error.source.replace(/\\/g, ''))}\``;
  process.stdout.write(`| ${esc(c.name)} | ${esc(c.hazard)} | ${esc(c.guard)} | ${outcome} |\n`);
}
