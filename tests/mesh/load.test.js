import { describe, it, expect } from 'vitest';
import { loadMesh } from '../../src/index.js';

describe('loadMesh', () => {
  it('leaves built-in shapes in world units unless asked', async () => {
    const m = await loadMesh({ shape: 'sphere', segments: 8, rings: 4, radius: 3, fit: false });
    expect(Math.hypot(m.positions[0], m.positions[1], m.positions[2])).toBeCloseTo(3, 5);
  });
});

describe('loadMesh: what rides along with an OBJ file', () => {
  const text = 'v 0 0 0\nv 4 0 0\nv 0 4 0\nv 1 1 1\nf 1 2 3 4\nthing\n'; // a dart the fan folds, an unknown statement
  it('keeps the reader\'s warnings and the winding through fitting', async () => {
    const fitted = await loadMesh({ obj: 'x.obj', fit: true, winding: 'auto' }, { readText: async () => text });
    const raw = await loadMesh({ obj: 'x.obj', fit: false, winding: 'auto' }, { readText: async () => text });
    expect(fitted.warnings).toEqual(raw.warnings);
    expect(fitted.warningCount).toBe(2);
    expect(fitted.winding).toEqual({ winding: 'auto', closed: false, volume: null, flipped: false, warning: null });
    expect(fitted.closed).toBe(false);
    // Fitted: the farthest vertex from the box's centre at distance 1.
    let r = 0;
    for (let i = 0; i < fitted.positions.length; i += 3) r = Math.max(r, Math.hypot(fitted.positions[i] - 0, fitted.positions[i + 1], fitted.positions[i + 2]));
    expect(r).toBeLessThanOrEqual(1 + 1e-6);
  });

  it('gives built-in shapes with a closed form their true normals, before fitting', async () => {
    const m = await loadMesh({ shape: 'torus', radius: 1, tube: 0.25, segments: 12, sides: 6, fit: true });
    expect(m.analyticNormals.length).toBe(m.positions.length);
    expect(Math.hypot(m.analyticNormals[0], m.analyticNormals[1], m.analyticNormals[2])).toBeCloseTo(1, 6);
    expect((await loadMesh({ shape: 'cube' })).analyticNormals).toBeUndefined();
  });
});
