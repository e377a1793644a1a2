import { describe, it, expect } from 'vitest';
import { sceneToHash, sceneFromHash } from '../../src/app/url-state.js';
import { readScene, defaultScene, SceneError } from '../../src/scene.js';

describe('the scene in the URL', () => {
  it('round-trips a scene through the hash', () => {
    const scene = readScene({ mesh: { shape: 'cube' }, shading: 'gouraud', lights: [{ type: 'spot', position: [1, 2, 3], direction: [0, -1, 0], cutoff: 30 }], material: { specular: 'blinn-phong', alpha: 64 } });
    const hash = sceneToHash(scene);
    expect(hash).toMatch(/^#scene=[A-Za-z0-9_-]+$/);
    expect(sceneFromHash(hash)).toEqual(scene);
  });

  it('keeps the default scene within a usable link length', () => {
    expect(sceneToHash(defaultScene()).length).toBeLessThan(1200);
  });

  it('ignores a hash that holds no scene, and names the field of a bad one', () => {
    expect(sceneFromHash('#')).toBe(null);
    expect(sceneFromHash('#other=1')).toBe(null);
    const bad = sceneToHash({ ...defaultScene(), shading: 'toon' });
    expect(() => sceneFromHash(bad)).toThrow(SceneError);
    expect(() => sceneFromHash(bad)).toThrow(/link: shading: expected one of/);
    expect(() => sceneFromHash('#scene=%%%')).toThrow(/link: .*not valid JSON/);
  });
});
