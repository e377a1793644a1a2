// The OBJ reader against 10,000 mutated files (seeded): only OBJError may escape, nothing
// hangs (time per byte bounded), no returned mesh has a NaN or an index out of range, memory
// stays bounded.
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseOBJ, OBJError } from '../../src/mesh/obj.js';
import { fuzz } from './mutate.js';

const SEED = 4521226;
const fixture = (name) => readFileSync(new URL(`../fixtures/${name}`, import.meta.url), 'utf8');
const seeds = [
  fixture('forms.obj'),
  fixture('warnings.obj'),
  readFileSync(new URL('../../models/dodecahedron.obj', import.meta.url), 'utf8'),
  'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\nf -4//1 -2//1 -3//1\nf 1 3 \\\n 4\n',
];

function check(text) {
  try {
    const m = parseOBJ(text, { source: 'fuzz.obj' });
    const V = m.positions.length / 3;
    for (let i = 0; i < m.positions.length; i++) if (!Number.isFinite(m.positions[i])) throw new Error(`NaN or Inf at position ${i}`);
    for (let i = 0; i < m.cells.length; i++) if (!(m.cells[i] < V)) throw new Error(`index ${m.cells[i]} out of range (${V} vertices)`);
    if (m.cells.length % 3 !== 0) throw new Error('cells not a multiple of 3');
    return 'ok';
  } catch (err) {
    if (err instanceof OBJError) {
      if (!(err.line === null || Number.isInteger(err.line))) throw new Error(`OBJError without a line number: ${err.message}`);
      return 'error';
    }
    throw err;
  }
}

describe('fuzzing the OBJ reader', () => {
  it('lets only OBJError escape from 10,000 mutated files; every mesh it returns is sound', () => {
    const heap0 = process.memoryUsage().heapUsed;
    const { counts, worstMs, mbPerSecond } = fuzz({ seed: SEED, seeds, attempt: check });
    expect(counts.ok).toBeGreaterThan(500);
    expect(counts.error).toBeGreaterThan(500);
    // Times are printed, not asserted (a loaded machine misses any bound); a hang fails by the
    // test's timeout, and `npm run bench -- obj-hostile` times parseOBJ on hostile text.
    console.log(`10,000 mutated OBJ files: the slowest ${worstMs.toFixed(1)} ms, ${mbPerSecond.toFixed(1)} MB/s`);
    expect(process.memoryUsage().heapUsed - heap0).toBeLessThan(200 * 1024 * 1024);
  });

  it('reads a million tokens on one line in linear time, and rejects huge and tiny numbers by line', () => {
    const face = `v 0 0 0\nv 1 0 0\nv 0 1 0\nf ${'1 2 3 '.repeat(333333)}\n`;
    let outcome;
    try { outcome = parseOBJ(face).cells.length; } catch (err) { outcome = err instanceof OBJError ? 'error' : err; }
    expect(outcome === 'error' || typeof outcome === 'number').toBe(true); // linear: a quadratic pass would hit the test's timeout
    const vline = `${'v 1 2 3 '.repeat(200000)}\nf 1 2 3\n`;
    expect(() => parseOBJ(vline)).toThrow(OBJError);
    expect(() => parseOBJ('v 1e999 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n')).toThrow(/line 1/);
    expect(() => parseOBJ('v NaN 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n')).toThrow(/line 1/);
    const tiny = parseOBJ('v 1e-300 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n');
    expect([...tiny.positions].every(Number.isFinite)).toBe(true);
  });

  it('refuses text past the size limit before parsing it', () => {
    expect(() => parseOBJ('v 0 0 0\n'.repeat(20), { limit: 100 })).toThrow(OBJError);
  });
});
