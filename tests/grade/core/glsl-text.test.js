// A student's shader text made plain and checked before the driver sees it (src/grade/core/glsl-text.js
// prepareShaderFile, prepareFiles): what the GPU workers run on every job.
import { describe, it, expect } from 'vitest';
import { prepareShaderFile, prepareFiles, explainLog, runJob } from '../../../src/grade/core/glsl-text.js';
import { SHADER_FILES, preprocess } from '../../../src/gpu/shaders.js';
import { loadExercises } from '../../../src/grade/batch/exercise-files.js';

const exercises = await loadExercises();

describe('the text the driver gets', () => {
  it('has no comments and keeps every line where the student wrote it', () => {
    const text = '\uFEFFfloat a; // it\'s "x" \\\r\n/* one\r\n two */ float b;\r\n\tfloat\f c; /* é */\r\n';
    const { code } = prepareShaderFile('a.glsl', text);
    expect(code).toBe('float a; \n \n float b;\n float c; \n');
    expect(code.split('\n')).toHaveLength(text.split('\n').length);
  });

  it("keeps the lab's // @unroll mark, so a student's lights.glsl unrolls as the lab's does", () => {
    const ex = exercises.find((e) => e.id === 'attenuation');
    const { files, names } = prepareFiles({ 'lights.glsl': ex.solution['lights.glsl'] }, SHADER_FILES);
    expect(files['lights.glsl']).toMatch(/^ *\/\/ @unroll/m);
    expect(preprocess('phong.frag', files, { NUM_POINT_LIGHTS: 2, NUM_SPOT_LIGHTS: 0, NUM_DIRECTIONAL_LIGHTS: 0, ATTENUATION: 1, SPECULAR: 1, BLINN_PHONG: 0, GENERIC_LIGHTS: 0 })).toMatch(/unrolled: NUM_POINT_LIGHTS = 2/);
    expect(names).toContain('lights.glsl');
  });

  it("tags the plain text, so a line of the pasted program names the student's file and line", () => {
    const { files, names } = prepareFiles({ 'phong-reflection.glsl': '/* a\n b */ float x; // it\'s\nfloat y;\n' }, SHADER_FILES);
    const lines = files['phong-reflection.glsl'].split('\n');
    // A compiler's message about line 3 of the text it got is at the student's line 3.
    expect(explainLog("ERROR: 0:3: 'y' : redefinition", files['phong-reflection.glsl'], names)).toEqual([{ severity: 'error', file: 'phong-reflection.glsl', line: 3, message: "'y' : redefinition" }]);
    expect(lines[1]).toMatch(/^ float x; +\/\/@@\d+\.2$/);
  });

  it('passes every solution and every known mistake of the exercises', () => {
    for (const ex of exercises.filter((e) => e.kind === 'glsl')) {
      for (const files of [ex.solution, ...ex.mistakes.filter((m) => m.variant).map((m) => m.files)]) {
        expect(prepareFiles(files, SHADER_FILES).rejected, ex.id).toBeUndefined();
      }
    }
  });
});

describe('what is refused, with its line', () => {
  const cases = [
    ['#\fextension GL_OES_standard_derivatives : enable', 1, /#extension is not allowed/],
    ['float a;\n  #  \t version 100', 2, /#version is not allowed/],
    ['float a;\n#ext\\\nension all : warn', 2, /#extension is not allowed/],
    ['float a;\n/* never\n closed', 2, /never closed/],
    [`float a = 1.0;\nbool b = a ${'='.repeat(64 * 1024 - 30)} a;`, 2, /a run of \d+ symbols is not GLSL/],
    [`float a = 1.0;\nbool b = a <==${'-+'.repeat(30_000)} a;`, 2, /a run of 60003 symbols is not GLSL/],
    ['float a;\nfloat b = "x";', 2, /a quote is not GLSL/],
    ['#include "lights.glsl"\nfloat é;', 2, /U\+00E9/],
    ['float a;\nfloat\u00a0b;', 2, /U\+00A0/],
    ['#define CAT(a, b) a ## b', 1, /# and ## operators/],
    ['float a;\n#define EVER for (;;)', 2, /a loop in a #define is not allowed/],
    ['void f() {\n  do { } while (false);\n}', 2, /do loop is not allowed/],
    ['void f() {\n  for (int k = 0; k < 3; k = k + 1) { }\n}', 2, /for loop is not one WebGL 1 allows/],
    ['void f() {\n  for (int k = 0; k < 3; k++) k++;\n}', 2, /loop index k is changed/],
  ];
  for (const [text, line, reason] of cases) {
    it(JSON.stringify(text.slice(0, 60)), () => {
      const r = prepareShaderFile('a.glsl', text);
      expect(r.reason).toMatch(reason);
      expect(r.line).toBe(line);
      expect(r.reason.startsWith(`a.glsl:${line}: `)).toBe(true);
    });
  }
});

describe('loops, read in one pass', () => {
  it('allows the forms WebGL 1 allows, nested, in blocks or as one statement, and a body that declares its own names', () => {
    const text = [
      'void f() {',
      '  for (int k = 0; k < 3; k++) for (int j = 0; j < 2; ++j) { float x = float(k + j); }',
      '  for (int k = 0; k < 3; k++) if (k > 1) { int q = k; q += 1; } else { float y; }',
      '  for (float t = 0.0; t <= 1.0; t += 0.5) { for (int k = 0; k < 2; k++) { float z = t; } }',
      '  int k = 0; k = 2;',
      '}',
    ].join('\n');
    expect(prepareShaderFile('a.glsl', text).reason).toBeUndefined();
  });
  it('leaves an unbalanced body to the compiler, which names the brace', () => {
    expect(prepareShaderFile('a.glsl', 'void f() {\n  for (int k = 0; k < 3; k++) {\n    if (true) {\n  }\n  k = 1;\n}\n').reason).toBeUndefined();
  });
  it('names a change to an index in a nested body at its line', () => {
    const r = prepareShaderFile('a.glsl', 'void f() {\n  for (int k = 0; k < 3; k++)\n    for (int j = 0; j < 2; j++) {\n      k++;\n    }\n}\n');
    expect(r).toMatchObject({ line: 4 });
    expect(r.reason).toMatch(/loop index k is changed/);
  });
});

describe('a GPU job as both workers run it (runJob)', () => {
  // A renderer that records what it was made from and whether it was disposed.
  const fake = () => {
    const made = [];
    return { made, makeRenderer: (files) => { const r = { files, disposed: false, dispose() { r.disposed = true; } }; made.push(r); return r; } };
  };
  const shaderError = Object.assign(new Error('compile'), { name: 'ShaderError', stage: 'fragment', file: 'phong.frag', log: 'ERROR: 0:7: x', source: 'src' });

  it("draws every scene with a renderer over the prepared files, then disposes of it", async () => {
    const f = fake();
    const r = await runJob({ files: {}, scenes: ['a', 'b'] }, SHADER_FILES, { makeRenderer: f.makeRenderer, drawScene: async (renderer, s) => `${s} drawn` });
    expect(r.images).toEqual(['a drawn', 'b drawn']);
    expect(typeof r.ms).toBe('number');
    expect(f.made).toHaveLength(1);
    expect(f.made[0].files['phong.frag']).toBeTypeOf('string');
    expect(f.made[0].disposed).toBe(true);
  });

  it('refuses a file before any renderer is made', async () => {
    const f = fake();
    const r = await runJob({ files: { 'phong.frag': '#extension GL_EXT_frag_depth : enable\nvoid main() {}\n' }, scenes: ['a'] }, SHADER_FILES, { makeRenderer: f.makeRenderer, drawScene: async () => 'x' });
    expect(r.error.kind).toBe('rejected');
    expect(r.error.file).toBe('phong.frag');
    expect(f.made).toHaveLength(0);
  });

  it("answers a compile error with the driver's log and the given line offset, a known error by `failed`", async () => {
    const f = fake();
    const compile = await runJob({ files: {}, scenes: ['a'] }, SHADER_FILES, { makeRenderer: f.makeRenderer, drawScene: async () => { throw shaderError; }, offsetOf: () => 2 });
    expect(compile.error).toMatchObject({ kind: 'compile', stage: 'fragment', file: 'phong.frag', log: 'ERROR: 0:7: x', lineOffset: 2 });
    expect(f.made[0].disposed).toBe(true);
    const other = await runJob({ files: {}, scenes: ['a'] }, SHADER_FILES, { makeRenderer: f.makeRenderer, drawScene: async () => { throw new Error('out of luck'); } });
    expect(other.error).toEqual({ kind: 'draw', message: 'out of luck' });
    const known = await runJob({ files: {}, scenes: ['a'] }, SHADER_FILES, { makeRenderer: f.makeRenderer, drawScene: async () => { throw new Error('late'); }, failed: (err) => ({ kind: 'timeout', message: err.message }) });
    expect(known.error).toEqual({ kind: 'timeout', message: 'late' });
  });
});
