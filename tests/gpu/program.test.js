import { describe, it, expect } from 'vitest';
import { numberedSource, ShaderError } from '../../src/gpu/program.js';

describe('ShaderError', () => {
  it('carries the info log and the numbered source', () => {
    const err = new ShaderError({ stage: 'fragment', file: 'phong.frag', log: "ERROR: 0:2: 'x' : undeclared identifier", source: 'void main() {\n  x;\n}' });
    expect(err.message).toContain('fragment shader phong.frag failed to compile');
    expect(err.message).toContain("ERROR: 0:2: 'x' : undeclared identifier");
    expect(err.message).toContain('2 |   x;');
    expect(numberedSource('a\nb\nc\nd\ne\nf\ng\nh\ni\nj').split('\n')[9]).toBe('10 | j');
  });
});
