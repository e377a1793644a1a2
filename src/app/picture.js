// The picture: the canvas and what is drawn over it, derived from the state on each animation
// frame after a commit (never continuously). The panes of the layout side by side, each with
// its light markers and normal lines; or the difference map (difference.js); then the 2D
// overlay (wireframe, vertex dots, the probe's mark). A frame is closed by a one-pixel
// readPixels, so the frame time shown is the GPU's too.
import { lightMarkers } from '../gpu/light-markers.js';
import { normalLines } from '../gpu/normal-overlay.js';
import { readImage } from '../gpu/pixels.js';
import { fitCanvas } from './canvas.js';
import { panes as panesOf, drawnScene, fitView, markerLights } from './state.js';
import { createOverlay2d } from './overlay2d.js';

// The overlay canvases lie exactly over the GL canvas (which a fixed size may make smaller).
function placeOverlays(canvas, layers) {
  for (const c of layers) {
    c.style.left = `${canvas.offsetLeft}px`;
    c.style.top = `${canvas.offsetTop}px`;
    c.style.width = `${canvas.clientWidth}px`;
    c.style.height = `${canvas.clientHeight}px`;
  }
}

function markerLines(glc, scene, view, mesh) {
  const r = mesh ? mesh.bounds.radius * Math.max(...scene.transform.scale.map(Math.abs)) : 1;
  // Each light in its own colour; switched-off lights keep a grey marker, so they can be
  // found and switched on again.
  const lights = markerLights(scene, view);
  glc.overlayLines('markers', JSON.stringify([lights, r]), () => lightMarkers(lights, { size: 0.04 * r, coneLength: 0.7 * r }));
}

// The panes side by side in one frame, each with its light markers and normal lines.
function drawPanes(glc, state, size, mesh, gpu) {
  const { view } = state;
  const ps = panesOf(state, size);
  const rects = ps.map((p) => p.rect);
  if (view.markers) markerLines(glc, state.scene, view, mesh);
  if (view.normalLines !== 'none' && mesh) glc.overlayLines('normals', `${mesh.id}|${JSON.stringify(state.scene.transform)}|${view.normalLines}`, () => normalLines(mesh, state.scene.transform, view.normalLines));
  ps.forEach((p, k) => {
    const vp = { x: rects[k].x, y: 0, width: rects[k].width, height: size.height };
    glc.renderer.draw(gpu, p.scene, { ...vp, mode: p.mode, pitfalls: p.pitfalls });
    if (view.normalLines !== 'none' && mesh) glc.normals.draw(p.scene, vp);
    if (view.markers) glc.markers.draw(state.scene, vp);
  });
  return { ps, rects };
}

export function createPicture({ store, glc, meshes, difference, canvas, heatCanvas, overlayCanvas, onFrame, onError, onResize }) {
  const gl = glc.gl;
  const overlay2d = createOverlay2d(overlayCanvas);
  const size = { width: 1, height: 1 };
  const onePixel = new Uint8Array(4);
  let pending = false;
  let fixedSize = null;
  let lastFrameMs = 0;
  let heatShownFor = null;
  let wireframeDrawn = false;

  function paintHeat() {
    const heat = difference.heat;
    if (!heat || heat === heatShownFor) return;
    heatShownFor = heat;
    heatCanvas.width = heat.image.width;
    heatCanvas.height = heat.image.height;
    heatCanvas.getContext('2d').putImageData(new ImageData(heat.image.data, heat.image.width, heat.image.height), 0, 0);
  }

  // `always`: draw the picture even where the difference map need not (a readback follows).
  function frame(always = false) {
    pending = false;
    if (glc.lost) return;
    const w0 = size.width, h0 = size.height;
    fitCanvas(canvas, fixedSize, size);
    placeOverlays(canvas, [heatCanvas, overlayCanvas]);
    // A new size first goes to whoever keeps something in place on the picture (the probe on
    // its surface point), which may commit; this frame draws the state after that.
    if (size.width !== w0 || size.height !== h0) onResize?.({ ...size });
    const state = store.state;
    const { view } = state;
    let mesh = null;
    try {
      mesh = meshes.prepared(state.scene);
    } catch (err) {
      onError?.('Cannot compute these normals', err);
      mesh = meshes.current;
    }
    const t0 = performance.now();
    let layout = { ps: [], rects: [] };
    let drew = true;
    try {
      const gpu = glc.gpuFor(mesh);
      if (view.difference !== 'off') {
        const draw = (scene, mode, pitfalls) => glc.renderer.draw(gpu, fitView(scene, size.width / size.height), { x: 0, y: 0, width: size.width, height: size.height, mode, pitfalls });
        drew = difference.update(state, size, mesh, draw, gl, { always });
        paintHeat();
      } else {
        difference.reset();
        layout = drawPanes(glc, state, size, mesh, gpu);
      }
      if (drew) {
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, onePixel);
        lastFrameMs = performance.now() - t0;
      }
      onError?.(null);
    } catch (err) {
      onError?.(err.name === 'ShaderError' ? 'A shader did not compile (the last good program is still drawing)' : 'Cannot draw this scene', err);
    }
    heatCanvas.hidden = view.difference === 'off' || !difference.heat;
    const probe = view.probe && view.difference === 'off' && layout.rects[view.probe.pane]
      ? { x: layout.rects[view.probe.pane].x + view.probe.u * layout.rects[view.probe.pane].width, y: view.probe.v * size.height }
      : null;
    wireframeDrawn = overlay2d.draw({
      width: size.width, height: size.height, rects: layout.rects, scenes: layout.ps.map((p) => p.scene), mesh,
      wireframe: view.difference === 'off' ? view.wireframe : 'off', probe, dpr: fixedSize ? 1 : (window.devicePixelRatio || 1),
    });
    onFrame?.({ ms: lastFrameMs, mesh, size });
  }

  function request() {
    // Nothing is drawn for a hidden tab or a lost context; visibilitychange and
    // webglcontextrestored ask again.
    if (document.hidden || glc.lost || pending) return;
    pending = true;
    requestAnimationFrame(() => frame(false));
  }

  store.subscribe((s, p, meta) => { if (!meta.ui) request(); }); // a message or a notice draws nothing

  return {
    request,
    /** Draw now, synchronously (for a readPixels in the same task). */
    now() { pending = false; frame(true); },
    paintHeat() { paintHeat(); heatCanvas.hidden = store.state.view.difference === 'off' || !difference.heat; },
    setSize(width, height) { fixedSize = width ? { width, height } : null; frame(true); },
    get size() { return { ...size }; },
    get lastFrameMs() { return lastFrameMs; },
    get wireframeDrawn() { return wireframeDrawn; },
    /** The canvas as drawn: { width, height, data } with row 0 at the top. */
    snapshot() { frame(true); return readImage(gl); },
    drawnScene: () => drawnScene(store.state.scene, store.state.view),
  };
}
