// Gouraud's analytic peak bound and its scene, against the numbers worked out by hand in the
// file's header (cos(pi/16)^32 = 0.54, cos(pi/16)^128 = 0.08) and the geometry of h.
import { describe, it, expect } from 'vitest';
import { gouraudPeakBound, gouraudBoundScene } from '../../src/reference/gouraud-bound.js';

describe('gouraudPeakBound', () => {
  it('is cos(pi / s)^alpha', () => {
    expect(gouraudPeakBound(16, 32)).toBeCloseTo(0.5376, 3);
    expect(gouraudPeakBound(16, 128)).toBeCloseTo(0.0835, 3);
    expect(gouraudPeakBound(64, 1)).toBeCloseTo(Math.cos(Math.PI / 64), 12);
  });
  it('depends on alpha / s^2 near the peak: twice the segments buy four times the shininess', () => {
    expect(gouraudPeakBound(64, 400)).toBeCloseTo(gouraudPeakBound(32, 100), 2);
  });
});

describe('gouraudBoundScene', () => {
  it('puts h midway between equator vertices 0 and 1, lit by the specular term alone', () => {
    const s = 16;
    const scene = gouraudBoundScene(s, 32);
    expect(scene.mesh).toMatchObject({ shape: 'sphere', segments: 16, rings: 8 });
    const [L] = scene.lights;
    expect(L.type).toBe('directional');
    // i points back to the light; with v = +z, h = normalize(i + v) lies at azimuth pi / s.
    const i = L.direction.map((x) => -x), v = [0, 0, 1];
    const h = [i[0] + v[0], i[1] + v[1], i[2] + v[2]];
    expect(Math.atan2(h[0], h[2])).toBeCloseTo(Math.PI / s, 12);
    expect(h[1]).toBe(0);
    expect(scene.material.kd).toEqual([0, 0, 0]);
    expect(scene.material.ka).toEqual([0, 0, 0]);
    expect(scene.camera.projection.type).toBe('orthographic');
  });
  it('refuses segment counts whose equator is not a ring of vertices', () => {
    expect(() => gouraudBoundScene(18, 32)).toThrow(RangeError);
    expect(() => gouraudBoundScene(4, 32)).toThrow(RangeError);
  });
});
