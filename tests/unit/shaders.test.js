import { describe, it, expect } from 'vitest';
import { SHADER_FILES, preprocess, programSource } from '../../src/shaders.js';
import { MODE_SHADERS, sceneDefines } from '../../src/program-features.js';
import { readScene } from '../../src/scene.js';

const DEFINES = sceneDefines(readScene({})); // one point light, Phong specular
import { numberedSource, ShaderError } from '../../src/program.js';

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
});

describe('preprocess', () => {
  const files = { 'a.glsl': 'A\n#include "b.glsl"\n#include "c.glsl"\n', 'b.glsl': 'B\n#include "c.glsl"\n', 'c.glsl': 'C\n' };

  it('pastes each include once, depth first, and writes the defines first', () => {
    const out = preprocess('a.glsl', files, { N: 2 });
    expect(out.split('\n')[0]).toBe('#define N 2');
    const body = out.split('\n').filter((l) => !l.startsWith('//') && !l.startsWith('#define') && l !== '');
    expect(body).toEqual(['A', 'B', 'C']);
  });

  it('names a missing include and the file that asked for it', () => {
    expect(() => preprocess('x', { x: '#include "nope.glsl"\n' })).toThrow('shader x: #include "nope.glsl": no such shader file');
  });

  it('gives a cache key that depends on mode and defines only', () => {
    expect(programSource('phong', DEFINES).key).toMatch(/^phong\|.*NUM_POINT_LIGHTS=1/);
    expect(programSource('phong', { ...DEFINES, NUM_POINT_LIGHTS: 2 }).key).not.toBe(programSource('phong', DEFINES).key);
    expect(programSource('gouraud', DEFINES).key).not.toBe(programSource('phong', DEFINES).key);
  });
});

describe('ShaderError', () => {
  it('carries the info log and the numbered source', () => {
    const err = new ShaderError({ stage: 'fragment', file: 'phong.frag', log: "ERROR: 0:2: 'x' : undeclared identifier", source: 'void main() {\n  x;\n}' });
    expect(err.message).toContain('fragment shader phong.frag failed to compile');
    expect(err.message).toContain("ERROR: 0:2: 'x' : undeclared identifier");
    expect(err.message).toContain('2 |   x;');
    expect(numberedSource('a\nb\nc\nd\ne\nf\ng\nh\ni\nj').split('\n')[9]).toBe('10 | j');
  });
});

describe('the preprocessor\'s conditionals', () => {
  const files = {
    'a.glsl': '#ifdef GL_FRAGMENT_PRECISION_HIGH\nhigh\n#else\nmed\n#endif\n#if N > 0\npoint\n#if B\nblinn\n#else\nphong\n#endif\n#elif M\nmm\n#else\nnone\n#endif\n#include "b.glsl"\n',
    'b.glsl': '#if !N && (M || 0)\nnoN\n#endif\nb\n',
  };
  const body = (out) => out.split('\n').filter((l) => l && !l.startsWith('//') && !l.startsWith('#define'));

  it('decides the lab\'s switches and leaves the GPU\'s own to the GPU', () => {
    expect(body(preprocess('a.glsl', files, { N: 1, B: 0, M: 1 }))).toEqual(['#ifdef GL_FRAGMENT_PRECISION_HIGH', 'high', '#else', 'med', '#endif', 'point', 'phong', 'b']);
    expect(body(preprocess('a.glsl', files, { N: 0, B: 1, M: 1 }))).toEqual(['#ifdef GL_FRAGMENT_PRECISION_HIGH', 'high', '#else', 'med', '#endif', 'mm', 'noN', 'b']);
    expect(body(preprocess('a.glsl', files, { N: 0, B: 0, M: 0 }))).toEqual(['#ifdef GL_FRAGMENT_PRECISION_HIGH', 'high', '#else', 'med', '#endif', 'none', 'b']);
  });

  it('evaluates without eval: precedence, comparison and logic', async () => {
    const { evaluateCondition } = await import('../../src/glsl-preprocess.js');
    expect(evaluateCondition('A + B * 2 == 7 && !(C > 1) || 0', { A: 1, B: 3, C: 1 })).toBe(true);
    expect(evaluateCondition('A - B - 1', { A: 3, B: 2 })).toBe(false); // left-associative: (3 - 2) - 1
    expect(evaluateCondition('UNKNOWN_TO_THE_LAB', {})).toBe(null);
    expect(() => evaluateCondition('A ; B', { A: 1, B: 1 })).toThrow(/cannot read/);
  });

  it('unrolls a marked loop COUNT times, each copy in its own block', () => {
    const out = preprocess('u', { u: 'x\n// @unroll\nfor (int k = 0; k < N; k++) {\n  a[k] += k;\n}\ny\n' }, { N: 2 });
    expect(body(out)).toEqual(['x', '{ // k = 0', '  a[0] += 0;', '}', '{ // k = 1', '  a[1] += 1;', '}', 'y']);
    expect(() => preprocess('u', { u: '// @unroll\nwhile (true) {\n}\n' }, {})).toThrow(/must stand before/);
  });

  it('names the file and line of an unbalanced conditional', () => {
    expect(() => preprocess('x', { x: 'a\n#if N\nb\n' }, { N: 1 })).toThrow(/shader x:3: unterminated #if/);
    expect(() => preprocess('x', { x: '#endif\n' }, {})).toThrow(/shader x:1: #endif without #if/);
  });
});
