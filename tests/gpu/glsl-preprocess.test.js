import { describe, it, expect } from 'vitest';
import { preprocess } from '../../src/gpu/glsl-preprocess.js';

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
    const { evaluateCondition } = await import('../../src/gpu/glsl-preprocess.js');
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
