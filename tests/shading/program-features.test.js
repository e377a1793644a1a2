// src/shading/program-features.js: a scene's features counted by hand, the signature as a name
// (equal exactly when the program must be the same), and the defines a few scenes need.
import { describe, it, expect } from 'vitest';
import { sceneFeatures, programSignature, programOf, sceneDefines, NO_PITFALLS, SHADING_MODES, MODE_SHADERS, MAX_HALFWAY_VARYINGS } from '../../src/shading/program-features.js';

const light = (type, attenuation = [1, 0, 0]) => ({ type, attenuation });
const scene = (lights, material = {}, extra = {}) => ({ lights, material: { ks: [0.5, 0.5, 0.5], specular: 'phong', ...material }, ...extra });

describe('sceneFeatures', () => {
  it('counts the lights by type, and notes falloff only on point and spot lights', () => {
    const f = sceneFeatures(scene([light('point'), light('spot'), light('point', [1, 0.1, 0]), light('directional', [1, 1, 1]), light('ambient')]));
    expect(f).toMatchObject({ point: 2, spot: 1, directional: 1, ambient: 1, attenuation: 1 });
    expect(sceneFeatures(scene([light('directional', [1, 1, 1])])).attenuation).toBe(0);
  });

  it('specular only with some ks; Blinn-Phong only with specular; Gouraud clamps unless told not to', () => {
    expect(sceneFeatures(scene([], { ks: [0, 0, 0], specular: 'blinn-phong' }))).toMatchObject({ specular: 0, blinnPhong: 0 });
    expect(sceneFeatures(scene([], { ks: [0, 0, 0.1], specular: 'blinn-phong' }))).toMatchObject({ specular: 1, blinnPhong: 1 });
    expect(sceneFeatures(scene([])).clampVertexColor).toBe(1);
    expect(sceneFeatures(scene([], {}, { gouraud: { clampVertexColor: false } })).clampVertexColor).toBe(0);
  });
});

describe('programSignature', () => {
  const base = sceneFeatures(scene([light('point')]));
  it('differs by mode, light count, and each pitfall that changes the shader', () => {
    const names = new Set([
      ...SHADING_MODES.map((m) => programSignature(base, m)),
      programSignature(sceneFeatures(scene([light('point'), light('point')])), 'phong'),
      programSignature(base, 'phong', false, { ...NO_PITFALLS, noMax: true }),
      programSignature(base, 'phong', false, { ...NO_PITFALLS, noRenormalize: true }),
      programSignature(base, 'phong', true),
    ]);
    expect(names.size).toBe(7);
  });

  it('ignores what does not change the program: no-renormalize outside Phong, and the light count in the generic program', () => {
    expect(programSignature(base, 'gouraud', false, { ...NO_PITFALLS, noRenormalize: true })).toBe(programSignature(base, 'gouraud'));
    const three = sceneFeatures(scene([light('point'), light('spot'), light('directional')]));
    expect(programSignature(three, 'phong', true)).toBe(programSignature(base, 'phong', true));
  });
});

describe('programOf and sceneDefines', () => {
  it('names the mode\'s shader files and hands out one frozen defines object per signature', () => {
    const f = sceneFeatures(scene([light('point')]));
    const a = programOf(f, 'gouraud'), b = programOf(f, 'gouraud', false, NO_PITFALLS, {});
    expect([a.vertexFile, a.fragmentFile]).toEqual([MODE_SHADERS.gouraud.vertex, MODE_SHADERS.gouraud.fragment]);
    expect(a.defines).toBe(b.defines);
    expect(Object.isFrozen(a.defines)).toBe(true);
    expect(() => programOf(f, 'toon')).toThrow(RangeError);
  });

  it('Blinn-Phong in Phong interpolates one halfway vector per light, up to the varying budget', () => {
    const lights = (n) => Array.from({ length: n }, () => light('point'));
    const blinn = { specular: 'blinn-phong' };
    expect(sceneDefines(scene(lights(2), blinn), 'phong')).toMatchObject({ NUM_POINT_LIGHTS: 2, BLINN_PHONG: 1, HALFWAY_VARYINGS: 2, GENERIC_LIGHTS: 0 });
    expect(sceneDefines(scene(lights(MAX_HALFWAY_VARYINGS + 1), blinn), 'phong').HALFWAY_VARYINGS).toBe(0);
    expect(sceneDefines(scene(lights(2), blinn), 'gouraud').HALFWAY_VARYINGS).toBe(0);
  });

  it('the generic program takes every light type with falloff and specular on', () => {
    expect(sceneDefines(scene([]), 'flat', true)).toMatchObject({ GENERIC_LIGHTS: 1, SPECULAR: 1, ATTENUATION: 1, HALFWAY_VARYINGS: 0 });
  });
});
