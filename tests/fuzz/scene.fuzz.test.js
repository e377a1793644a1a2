// The scene reader against 10,000 mutated scene files (seeded): only SceneError may escape,
// nothing hangs, time per byte stays bounded, memory stays bounded.
import { describe, it, expect } from 'vitest';
import { readScene, SceneError, DEFAULT_SCENE } from '../../src/scene/scene.js';
import { fuzz } from './mutate.js';

const SEED = 20261212;
const seeds = [
  JSON.stringify(DEFAULT_SCENE, null, 2),
  JSON.stringify({ mesh: { shape: 'sphere', segments: 8, rings: 4 }, lights: [{ type: 'spot', position: [1, 2, 3], direction: [0, -1, 0], exponent: 4, cutoff: 30 }, { type: 'ambient', Ia: [0.1, 0.1, 0.1] }, { type: 'directional', direction: [0, 0, -1] }], material: { specular: 'blinn-phong' }, camera: { projection: { type: 'orthographic', left: -2, right: 2, bottom: -2, top: 2, near: 0.1, far: 10 } } }),
];

function attempt(text) {
  try {
    const s = readScene(text, { source: 'fuzz.json' });
    // Whatever passes is a complete, finite scene.
    const numbers = JSON.stringify(s).match(/-?\d[\d.e+-]*/g) ?? [];
    if (!numbers.every((x) => Number.isFinite(Number(x)))) throw new Error('a non-finite number got through');
    return 'ok';
  } catch (err) {
    if (err instanceof SceneError) return 'error';
    throw err;
  }
}

describe('fuzzing the scene reader', () => {
  it('lets only SceneError escape from 10,000 mutated files, in bounded memory', () => {
    const heap0 = process.memoryUsage().heapUsed;
    const { counts, worstMs, mbPerSecond } = fuzz({ seed: SEED, seeds, attempt: attempt });
    expect(counts.ok).toBeGreaterThan(100);
    expect(counts.error).toBeGreaterThan(1000);
    // Times are printed, not asserted (a loaded machine misses any bound); a hang fails by the
    // test's timeout.
    console.log(`10,000 mutated scene files: the slowest ${worstMs.toFixed(1)} ms, ${mbPerSecond.toFixed(1)} MB/s`);
    expect(process.memoryUsage().heapUsed - heap0).toBeLessThan(200 * 1024 * 1024);
  });

  it('handles deep nesting, a million tokens on one line, and huge numbers as errors, not crashes', () => {
    const deep = `${'['.repeat(200000)}${']'.repeat(200000)}`;
    expect(() => readScene(deep)).toThrow(SceneError);
    const deepObj = `{"mesh":${'{"a":'.repeat(100000)}1${'}'.repeat(100000)}}`;
    expect(() => readScene(deepObj)).toThrow(SceneError);
    const million = `{"lights":[${'1,'.repeat(1000000)}1]}`;
    expect(() => readScene(million)).toThrow(/lights: at most 8 lights/); // a quadratic pass would hit the test's timeout
    expect(() => readScene('{"material":{"alpha":1e999}}')).toThrow(/material\.alpha: expected a finite number/);
    expect(() => readScene('{"camera":{"eye":[1e308,1e308,1e308],"at":[-1e308,-1e308,-1e308]}}')).toThrow(SceneError);
  });
});
