// Does a pitfall that is switched on change any pixel of the current scene, as it is drawn? Each
// pane is drawn with the pitfall and without it into an offscreen framebuffer, band by band
// after the picture settles, and compared: no pixel moved by more than 1/255 (rounding) is
// "changes nothing", so the panel can say so and offer a scene where it shows. The framebuffer
// has no multisampling, the canvas does: a silhouette pixel may differ there unseen (the panel says so).
import { PITFALL_NAMES } from '../shading/program-features.js';
import { panes as panesOf } from './state.js';

const BAND = 64;       // rows drawn and compared per step
const IDLE_MS = 250;

// The framebuffer one band is drawn into: made again when the band's size changes or the
// context lost it.
function bandTarget(gl) {
  let fbo = null, tex = null, depth = null, fw = 0, fh = 0;
  return {
    fbo(w, h) {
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
    },
    forget() { fbo = null; },
  };
}

export function createExplainer({ store, glc, meshes, onEffects }) {
  const gl = glc.gl;
  const band = bandTarget(gl);
  let timer = 0;
  let last = '';
  let running = null; // the measurement under way, one band per task

  /**
   * The measurement of the current state, as steps: each call of next() draws one band of one
   * pane twice and compares it; done with { effects, size } (or null: nothing to report now).
   */
  function* measurement() {
    const state = store.state;
    const on = PITFALL_NAMES.filter((p) => state.view.pitfalls[p]);
    const mesh = meshes.current;
    if (!on.length || !mesh || glc.lost) return { effects: {}, size: null };
    const canvas = gl.canvas;
    const size = { width: canvas.width, height: canvas.height };
    const ps = panesOf(state, size).filter((p) => p.kind !== 'correct');
    const key = JSON.stringify([state.scene, state.view.pitfalls, state.view.lightsOff, state.view.layout, mesh.id, size.width, size.height]);
    if (key === last) return null; // measured already
    const H = size.height;
    const effects = {};
    let a = null, b = null;
    for (const name of on) {
      let changes = false;
      for (const p of ps) {
        const W = p.rect.width;
        for (let y0 = 0; y0 < H && !changes; y0 += BAND) {
          const rows = Math.min(BAND, H - y0);
          if (!a || a.length !== W * rows * 4) { a = new Uint8Array(W * rows * 4); b = new Uint8Array(W * rows * 4); }
          // The whole pane's frame, W × H, with its viewport moved down so that rows y0 ..
          // y0 + rows land in the band's framebuffer: only they are rasterized.
          const view = { x: 0, y: -y0, width: W, height: H, mode: p.mode };
          gl.bindFramebuffer(gl.FRAMEBUFFER, band.fbo(W, rows));
          try {
            const gpu = glc.gpuFor(mesh);
            glc.renderer.draw(gpu, p.scene, { ...view, pitfalls: p.pitfalls });
            gl.readPixels(0, 0, W, rows, gl.RGBA, gl.UNSIGNED_BYTE, a);
            glc.renderer.draw(gpu, p.scene, { ...view, pitfalls: { ...p.pitfalls, [name]: false } });
            gl.readPixels(0, 0, W, rows, gl.RGBA, gl.UNSIGNED_BYTE, b);
          } catch {
            return null; // a shader error is the picture's to report
          } finally {
            gl.bindFramebuffer(gl.FRAMEBUFFER, null);
          }
          for (let i = 0; i < a.length && !changes; i++) if (Math.abs(a[i] - b[i]) > 1) changes = true;
          yield;
          if (glc.lost) return null;
        }
        if (changes) break;
      }
      effects[name] = changes;
    }
    return { effects, size, key };
  }

  function report(result) {
    if (!result) return;
    if (result.key) last = result.key; // a state is measured once; an abandoned one is measured again
    onEffects(result.effects, result.size);
  }

  /** Measure the current state now, all of it in this task (a test, a caller that must know). */
  function measure() {
    running = null;
    const steps = measurement();
    let r = steps.next();
    while (!r.done) r = steps.next();
    report(r.value);
  }

  // The idle path: one band per task, so the page stays responsive; a commit abandons it.
  function step() {
    if (!running) return;
    const r = running.next();
    if (r.done) { running = null; report(r.value); } else setTimeout(step, 0);
  }

  store.subscribe((s, p, meta) => {
    if (meta.ui) return; // a message or a notice changes no pixel
    clearTimeout(timer);
    running = null;
    timer = setTimeout(() => { running = measurement(); step(); }, IDLE_MS);
  });
  return { measure, reset() { last = ''; band.forget(); running = null; } };
}
