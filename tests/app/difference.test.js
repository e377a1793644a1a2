// What the difference map compares: a pair of modes without the pitfalls, or the scene's own
// mode with them against itself without them, or against the exact reference; and a request
// key that changes with everything that changes the map, and nothing else.
import { describe, it, expect } from 'vitest';
import { differenceRequest } from '../../src/app/difference.js';
import { VIEW_DEFAULTS } from '../../src/app/state.js';
import { NO_PITFALLS } from '../../src/shading/program-features.js';
import { readScene } from '../../src/scene/scene.js';

const SIZE = { width: 64, height: 48 };
const state = (view, scene = {}) => ({ scene: readScene({ shading: 'gouraud', ...scene }), view: { ...VIEW_DEFAULTS, ...view, pitfalls: { ...VIEW_DEFAULTS.pitfalls, ...view.pitfalls } } });

describe('differenceRequest', () => {
  it('compares a pair of modes without the pitfalls, whatever the scene\'s mode', () => {
    const r = differenceRequest(state({ difference: 'flat vs Phong', pitfalls: { noMax: true } }), SIZE, 1);
    expect([r.a, r.b, r.exact, r.what]).toEqual(['flat', 'phong', false, '|flat − phong|']);
    expect(r.pitA).toEqual(NO_PITFALLS);
  });

  it('compares the scene\'s own mode with its pitfalls against the exact reference', () => {
    const r = differenceRequest(state({ difference: 'mode vs exact reference', pitfalls: { noMax: true } }), SIZE, 1);
    expect([r.a, r.exact, r.what]).toEqual(['gouraud', true, '|gouraud with pitfalls − exact|']);
    expect(r.pitA).toEqual({ ...NO_PITFALLS, noMax: true });
    expect(differenceRequest(state({ difference: 'mode vs exact reference' }), SIZE, 1).what).toBe('|gouraud − exact|');
  });

  it('leaves switched-off lights out of the scene compared', () => {
    const r = differenceRequest(state({ difference: 'flat vs Phong', lightsOff: [0] }), SIZE, 1);
    expect(r.scene.lights.length).toBe(readScene({}).lights.length - 1);
  });

  it('keys a request by the map, the drawn scene, the pitfalls, the size and the mesh, not by the rest of the view', () => {
    const base = state({ difference: 'flat vs Phong' });
    const key = differenceRequest(base, SIZE, 1).key;
    expect(differenceRequest({ ...base, view: { ...base.view, probe: { pane: 0, u: 0, v: 0 }, glsl: true } }, SIZE, 1).key).toBe(key);
    expect(differenceRequest(base, SIZE, 2).key).not.toBe(key);
    expect(differenceRequest(base, { width: 65, height: 48 }, 1).key).not.toBe(key);
    expect(differenceRequest(state({ difference: 'flat vs Phong', pitfalls: { noMax: true } }), SIZE, 1).key).not.toBe(key);
    expect(differenceRequest(state({ difference: 'flat vs Phong' }, { shading: 'phong' }), SIZE, 1).key).not.toBe(key);
  });
});
