// Does a pitfall that is switched on change any pixel of the current scene? Each pane is drawn
// twice into a small offscreen framebuffer, with the pitfall and without it, and the two read
// back and compared; a pitfall under which no pixel moves by more than 1/255 (rounding) is
// reported as changing nothing, so the panel can say so and offer a scene where it shows.
// Measured after the picture settles (a short idle), never while dragging.
import { PITFALL_NAMES } from '../program-features.js';
import { panes as panesOf } from './state.js';

const WIDTH = 256;
const IDLE_MS = 250;

export function createExplainer({ store, glc, meshes, onEffects }) {
  const gl = glc.gl;
  let fbo = null, tex = null, depth = null, fw = 0, fh = 0;
  let timer = 0;
  let last = '';

  function target(w, h) {
    if (fbo && gl.isFramebuffer(fbo) && fw === w && fh === h) return fbo;
    if (fbo) { gl.deleteFramebuffer(fbo); gl.deleteTexture(tex); gl.deleteRenderbuffer(depth); }
    fw = w; fh = h;
    tex = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, w, h, 0, gl.RGBA, gl.UNSIGNED_BYTE, null);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    depth = gl.createRenderbuffer();
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, w, h);
    fbo = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return fbo;
  }

  function measure() {
    const state = store.state;
    const on = PITFALL_NAMES.filter((p) => state.view.pitfalls[p]);
    const mesh = meshes.current;
    if (!on.length || !mesh || glc.lost) { onEffects({}); return; }
    const canvas = gl.canvas;
    const ps = panesOf(state, { width: canvas.width, height: canvas.height }).filter((p) => p.kind !== 'correct');
    const key = JSON.stringify([state.scene, state.view.pitfalls, state.view.lightsOff, state.view.layout, mesh.id, canvas.width, canvas.height]);
    if (key === last) return;
    last = key;
    const w = WIDTH, h = Math.max(16, Math.round((WIDTH * canvas.height) / Math.max(1, ps[0].rect.width)));
    const gpu = glc.gpuFor(mesh);
    const a = new Uint8Array(w * h * 4), b = new Uint8Array(w * h * 4);
    const effects = {};
    gl.bindFramebuffer(gl.FRAMEBUFFER, target(w, h));
    try {
      for (const name of on) {
        let changes = false;
        for (const p of ps) {
          glc.renderer.draw(gpu, p.scene, { x: 0, y: 0, width: w, height: h, mode: p.mode, pitfalls: p.pitfalls });
          gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, a);
          glc.renderer.draw(gpu, p.scene, { x: 0, y: 0, width: w, height: h, mode: p.mode, pitfalls: { ...p.pitfalls, [name]: false } });
          gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, b);
          for (let i = 0; i < a.length && !changes; i++) if (Math.abs(a[i] - b[i]) > 1) changes = true;
          if (changes) break;
        }
        effects[name] = changes;
      }
    } catch {
      return; // a shader error is the picture's to report
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    }
    onEffects(effects);
  }

  store.subscribe(() => {
    clearTimeout(timer);
    timer = setTimeout(measure, IDLE_MS);
  });
  return { measure, reset() { last = ''; fbo = null; } };
}
