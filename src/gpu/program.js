// Compiling and linking a GLSL program, with errors a student can act on: the driver's info
// log and the source as the GPU saw it, with line numbers.

export class ShaderError extends Error {
  constructor({ stage, file, log, source }) {
    const what = stage === 'link' ? 'program failed to link' : `${stage} shader ${file} failed to compile`;
    super(`${what}:\n${(log || '(the driver gave no info log)').trim()}${source ? `\n\n${numberedSource(source)}` : ''}`);
    this.name = 'ShaderError';
    this.stage = stage;
    this.file = file;
    this.log = log;
    this.source = source;
  }
}

/** The source with a right-aligned line number before every line. */
export function numberedSource(source) {
  const lines = source.split('\n');
  const width = String(lines.length).length;
  return lines.map((l, i) => `${String(i + 1).padStart(width)} | ${l}`).join('\n');
}

// Fixed attribute slots for every program, so a mesh's buffers bind the same way for all.
// (a_color, of the light markers, shares slot 1: no program has both.)
export const ATTRIBUTES = Object.freeze({ a_position: 0, a_normal: 1, a_centroid: 2, a_color: 1 });

function compileShader(gl, type, source, file) {
  const shader = gl.createShader(type);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS) && !gl.isContextLost()) {
    const log = gl.getShaderInfoLog(shader);
    gl.deleteShader(shader);
    throw new ShaderError({ stage: type === gl.VERTEX_SHADER ? 'vertex' : 'fragment', file, log, source });
  }
  return shader;
}

/**
 * Compile and link { vertex, fragment } (see shaders.js: programSource). Returns
 * { program, compileMs, linkMs, source, key } (uniform locations: the renderer looks them up).
 */
export function compileProgram(gl, src) {
  const t0 = performance.now();
  const vs = compileShader(gl, gl.VERTEX_SHADER, src.vertex, src.vertexFile ?? 'vertex');
  let fs;
  try {
    fs = compileShader(gl, gl.FRAGMENT_SHADER, src.fragment, src.fragmentFile ?? 'fragment');
  } catch (err) {
    gl.deleteShader(vs);
    throw err;
  }
  const t1 = performance.now();
  const program = gl.createProgram();
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  for (const [name, slot] of Object.entries(ATTRIBUTES)) gl.bindAttribLocation(program, slot, name);
  gl.linkProgram(program);
  const ok = gl.getProgramParameter(program, gl.LINK_STATUS);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (!ok && !gl.isContextLost()) {
    const log = gl.getProgramInfoLog(program);
    gl.deleteProgram(program);
    throw new ShaderError({ stage: 'link', file: src.name, log, source: `${src.vertex}\n// ======== fragment shader\n${src.fragment}` });
  }
  const t2 = performance.now();
  return { program, compileMs: t1 - t0, linkMs: t2 - t1, source: src, key: src.key };
}
