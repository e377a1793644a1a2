import { describe, it, expect } from 'vitest';
import { SHADER_FILES, programSource } from '../../src/gpu/shaders.js';
import { MODE_SHADERS, sceneDefines } from '../../src/shading/program-features.js';
import { readScene } from '../../src/scene/scene.js';

const DEFINES = sceneDefines(readScene({})); // one point light, Phong specular

describe('the shader files', () => {
  it('choose highp in fragment shaders when the device has it, mediump otherwise', () => {
    for (const mode of Object.keys(MODE_SHADERS)) {
      const { fragment } = programSource(mode, DEFINES);
      expect(fragment).toMatch(/#ifdef GL_FRAGMENT_PRECISION_HIGH\s+precision highp float;\s+#else\s+precision mediump float;\s+#endif/);
      expect(fragment).not.toMatch(/^\s*precision medium float/m);
    }
  });

  it('hold the reflection equation once: every mode includes the same chunk', () => {
    const chunk = SHADER_FILES['phong-reflection.glsl'];
    expect(chunk).toMatch(/vec3 phongReflection\(/);
    for (const [mode, files] of Object.entries(MODE_SHADERS)) {
      const src = programSource(mode, DEFINES);
      const both = src.vertex + src.fragment;
      expect(both.split('vec3 phongReflection(').length - 1).toBe(1);
      for (const f of [files.vertex, files.fragment]) expect(SHADER_FILES[f]).not.toMatch(/pow\(/);
    }
  });

  it('use a_ / u_ / v_ names for attributes, uniforms and varyings', () => {
    for (const [name, text] of Object.entries(SHADER_FILES)) {
      for (const [, kind, ident] of text.matchAll(/^\s*(attribute|uniform|varying)\s+\w+\s+(\w+)/gm)) {
        const prefix = { attribute: 'a_', uniform: 'u_', varying: 'v_' }[kind];
        expect(ident.startsWith(prefix), `${name}: ${kind} ${ident}`).toBe(true);
      }
    }
  });

  it('gives a cache key that depends on mode and defines only', () => {
    expect(programSource('phong', DEFINES).key).toMatch(/^phong\|.*NUM_POINT_LIGHTS=1/);
    expect(programSource('phong', { ...DEFINES, NUM_POINT_LIGHTS: 2 }).key).not.toBe(programSource('phong', DEFINES).key);
    expect(programSource('gouraud', DEFINES).key).not.toBe(programSource('phong', DEFINES).key);
  });
});
