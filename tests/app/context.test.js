// The WebGL context's parts, on headless-gl behind a fake canvas: no WebGL gives null; a mesh
// is uploaded once and the previous one released; overlay lines are remade only for a new key;
// a restored context builds new parts that keep the shader files edited before the loss.
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { createHeadlessContext, destroyHeadless } from '../../src/headless/headless-gl.js';
import { createGL } from '../../src/app/context.js';
import { sphere } from '../../src/mesh/sphere.js';
import { SHADER_FILES } from '../../src/gpu/shaders.js';

let gl;
beforeAll(() => { gl = createHeadlessContext(16, 16); });
afterAll(() => { if (gl) destroyHeadless(gl); });

function fakeCanvas(context) {
  const handlers = {};
  return { handlers, getContext: (type) => (type === 'webgl' ? context : null), addEventListener: (type, fn) => { handlers[type] = fn; } };
}

describe('createGL', () => {
  it('is null without WebGL', () => {
    expect(createGL(fakeCanvas(null))).toBe(null);
  });

  it('uploads a mesh once, releasing the one before', () => {
    const glc = createGL(fakeCanvas(gl));
    const a = sphere({ segments: 8, rings: 4, radius: 1 }), b = sphere({ segments: 6, rings: 3, radius: 1 });
    const released = [];
    const release = glc.renderer.release;
    glc.renderer.release = (g) => { released.push(g); release(g); };
    const ga = glc.gpuFor(a);
    expect(glc.gpuFor(a)).toBe(ga);
    const gb = glc.gpuFor(b);
    expect(gb).not.toBe(ga);
    expect(released).toEqual([ga]);
    expect(glc.gpuFor(null)).toBe(null);
  });

  it('remakes overlay lines only when their key changes', () => {
    const glc = createGL(fakeCanvas(gl));
    let made = 0;
    const make = () => { made++; return []; };
    glc.overlayLines('markers', 'k1', make);
    glc.overlayLines('markers', 'k1', make);
    glc.overlayLines('normals', 'k1', make);
    glc.overlayLines('markers', 'k2', make);
    expect(made).toBe(3);
  });

  it('stops on a loss and, restored, has new parts with the shader files it had', () => {
    const canvas = fakeCanvas(gl);
    let restored = 0;
    const glc = createGL(canvas, { onRestored: () => restored++ });
    const name = Object.keys(SHADER_FILES)[0];
    const edited = { ...SHADER_FILES, [name]: `${SHADER_FILES[name]}\n// edited before the loss\n` };
    const before = glc.renderer;
    glc.setShaderFiles(edited);
    let prevented = false;
    canvas.handlers.webglcontextlost({ preventDefault: () => { prevented = true; } });
    expect([glc.lost, prevented]).toEqual([true, true]);
    canvas.handlers.webglcontextrestored();
    expect([glc.lost, restored]).toEqual([false, 1]);
    expect(glc.renderer).not.toBe(before);
    expect(glc.renderer.files).toEqual(edited);
  });
});
