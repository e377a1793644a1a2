// The difference map's worker, run in Node with a stand-in `self`: two pictures give their
// |A − B| map (max, differing pixels by hand); requests that arrive together are one run, the
// newest; an exact reference is computed once while its scene stays.
import { describe, it, expect, beforeAll } from 'vitest';
import { readScene } from '../../src/scene/scene.js';

const posted = [];
beforeAll(async () => {
  globalThis.self = { postMessage: (m) => posted.push(m) };
  await import('../../src/app/reference-worker.js');
});
const send = (data) => self.onmessage({ data });
const tick = () => new Promise((r) => setTimeout(r, 0));

// A 2 × 1 picture: RGBA bytes.
const picture = (...px) => new Uint8Array(px.flat()).buffer;

describe('reference-worker', () => {
  it('maps |A − B| of two pictures, only the newest of requests sent together', async () => {
    posted.length = 0;
    send({ type: 'difference', job: 1, key: 'old', what: 'w', width: 2, height: 1, a: picture([0, 0, 0, 255], [0, 0, 0, 255]), b: picture([0, 0, 0, 255], [0, 0, 0, 255]), reference: null });
    send({ type: 'difference', job: 2, key: 'k', what: '|flat − phong|', width: 2, height: 1, a: picture([10, 20, 30, 255], [5, 5, 5, 255]), b: picture([10, 26, 30, 255], [5, 5, 5, 255]), reference: null });
    await tick();
    expect(posted).toHaveLength(1);
    const [r] = posted;
    expect(r).toMatchObject({ type: 'result', job: 2, key: 'k', what: '|flat − phong|', width: 2, height: 1, max: 6, differing: 1 });
    expect(r.mean).toBeCloseTo(3, 9); // (6 + 0) / 2
    expect(new Uint8ClampedArray(r.image).length).toBe(2 * 1 * 4);
  });

  it('computes the exact reference once while its scene stays, saying so first', async () => {
    posted.length = 0;
    const scene = readScene({ mesh: { shape: 'sphere', segments: 8, rings: 4, radius: 1 } });
    const W = 8, H = 8, blank = () => new Uint8Array(W * H * 4).buffer;
    const ask = (job) => { send({ type: 'difference', job, key: `k${job}`, what: 'w', width: W, height: H, a: blank(), b: null, reference: { scene, meshId: 0 } }); return tick(); };
    await ask(3);
    await ask(4);
    expect(posted.map((m) => `${m.type}${m.job}`)).toEqual(['progress3', 'result3', 'result4']);
    expect(posted[1].referenceMs).toBeGreaterThanOrEqual(0);
    expect(posted[2].referenceMs).toBe(0); // kept, not computed again
    expect(posted[1].max).toBeGreaterThan(0); // a lit sphere against a black picture
  });

  it('answers an error, not a result, for a request it cannot compute', async () => {
    posted.length = 0;
    // A reference of a scene with no camera: referenceImage throws.
    send({ type: 'difference', job: 5, key: 'bad', what: 'w', width: 2, height: 1, a: picture([0, 0, 0, 255], [0, 0, 0, 255]), b: null, reference: { scene: {}, meshId: 0 } });
    await tick();
    expect(posted.map((m) => `${m.type}${m.job}`)).toEqual(['progress5', 'error5']);
    expect(posted[1].message).toMatch(/^\w*Error: /);
  });
});
