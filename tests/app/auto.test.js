// Auto on headless-gl: every mode on every sphere tessellation measured against the ray-cast
// sphere; Phong is never worse than flat on the same mesh, a fine sphere is never worse than a
// coarse one in Phong, and the choice is one that meets the budget (or none, said so).
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { createHeadlessContext, destroyHeadless } from '../../src/headless/headless-gl.js';
import { createRenderer } from '../../src/gpu/renderer.js';
import { chooseCheapest } from '../../src/app/auto.js';
import { readScene } from '../../src/scene/scene.js';

const SIZE = 64;
let gl, renderer;
beforeAll(() => { gl = createHeadlessContext(SIZE, SIZE); renderer = createRenderer(gl); });
afterAll(() => { if (gl) destroyHeadless(gl); });

describe('chooseCheapest', () => {
  it('measures the three modes on each sphere, and chooses one within the budget', async () => {
    const scene = readScene({ mesh: { shape: 'sphere', segments: 32, rings: 16, radius: 1 } });
    const r = await chooseCheapest({ gl, renderer, scene, budget: 255, size: SIZE, runs: 1 });
    expect(r.rows.map((x) => `${x.mode}${x.segments}`)).toEqual([8, 16, 32, 64, 128].flatMap((n) => ['flat', 'gouraud', 'phong'].map((m) => `${m}${n}`)));
    const at = (mode, segments) => r.rows.find((x) => x.mode === mode && x.segments === segments);
    for (const n of [8, 16, 32, 64, 128]) expect(at('phong', n).p99, `${n} segments`).toBeLessThanOrEqual(at('flat', n).p99);
    expect(at('phong', 128).p99).toBeLessThanOrEqual(at('phong', 8).p99);
    expect(at('flat', 8).p99).toBeGreaterThan(0); // a faceted sphere is not the true one
    // Every candidate meets 255/255: the choice is the fastest measured.
    expect(r.choice.ms).toBe(Math.min(...r.rows.map((x) => x.ms)));
    expect(r.reason).toMatch(/the cheapest of 15 that meet the budget/);
  });

  it('says when no candidate meets the budget, naming the most accurate', async () => {
    const scene = readScene({ mesh: { shape: 'sphere', segments: 32, rings: 16, radius: 1 } });
    const r = await chooseCheapest({ gl, renderer, scene, budget: -1, size: SIZE, runs: 1 });
    expect(r.choice).toBe(null);
    const best = Math.min(...r.rows.map((x) => x.p99));
    expect(r.reason).toMatch(new RegExp(`^No candidate meets -1/255; the most accurate is .* \\(p99 ${best}/255, `));
  });
});
