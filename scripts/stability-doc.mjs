#!/usr/bin/env node
// Writes docs/stability.md's table from tests/stability/cases.js, so the page and the suite list
// the same cases: node scripts/stability-doc.mjs > /tmp/table.md, then paste (or check a diff).
import { CASES } from '../tests/stability/cases.js';
import { mediumpVerdict } from '../tests/stability/mediump.js';
import { readScene } from '../src/scene/scene.js';
import { loadMesh } from '../src/mesh/load.js';
import { withNormals } from '../src/mesh/prepare.js';

const esc = (s) => String(s).replace(/\|/g, '\\|');
process.stdout.write('| case | hazard | guard | outcome | mediump (emulated) | fp16 (emulated) |\n| --- | --- | --- | --- | --- | --- |\n');
for (const c of CASES) {
  const outcome = c.expect === 'image' ? (c.dark ? 'renders, dark by design' : 'renders, no NaN') : `refused: \`${esc(c.expect.error.source.replace(/\\/g, ''))}\``;
  let mp = { mediump: { verdict: '—' }, fp16: { verdict: '—' } };
  if (c.expect === 'image') {
    const scene = readScene(c.scene ?? {});
    const mesh = withNormals(c.mesh ?? await loadMesh(scene.mesh), scene.normals);
    mp = mediumpVerdict(scene, mesh, mesh.normals);
  }
  process.stdout.write(`| ${esc(c.name)} | ${esc(c.hazard)} | ${esc(c.guard)} | ${outcome} | ${mp.mediump.verdict} | ${mp.fp16.verdict} |\n`);
}
