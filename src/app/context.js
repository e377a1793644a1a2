// The WebGL context and everything that lives in it: the renderer (programs), the light-marker
// and normal-line overlays, and the GPU copy of the current mesh. A lost context (a GPU reset,
// too many contexts, WEBGL_lose_context) takes all of them with it: drawing stops, and when the
// context comes back they are made again from the app's own data (the CPU mesh, the shader
// files), so nothing the user had is lost. `renderer` etc. are getters: whoever asks after a
// restore gets the live ones.
import { createRenderer } from '../gpu/renderer.js';
import { createOverlay } from '../gpu/overlay.js';
import { SHADER_FILES } from '../gpu/shaders.js';

export function createGL(canvas, { onRestored } = {}) {
  const gl = canvas.getContext('webgl', { antialias: true, preserveDrawingBuffer: false });
  if (!gl) return null;
  let files = SHADER_FILES;
  let parts = null;
  let lost = false;

  function build() {
    parts = { renderer: createRenderer(gl, { files }), markers: createOverlay(gl), normals: createOverlay(gl), gpu: null, gpuMesh: null, markersKey: '', normalsKey: '' };
  }
  build();

  canvas.addEventListener('webglcontextlost', (e) => {
    e.preventDefault(); // without this the context is never restored
    lost = true;
  });
  canvas.addEventListener('webglcontextrestored', () => {
    files = parts.renderer.files;
    build();
    lost = false;
    onRestored?.();
  });

  return {
    gl,
    get lost() { return lost; },
    get renderer() { return parts.renderer; },
    get markers() { return parts.markers; },
    get normals() { return parts.normals; },
    /** The GPU buffers of `mesh` (a prepared CPU mesh), uploaded once; the previous mesh's released. */
    gpuFor(mesh) {
      if (!mesh) return null;
      if (parts.gpuMesh !== mesh) {
        const gpu = parts.renderer.upload(mesh);
        if (parts.gpu) parts.renderer.release(parts.gpu);
        parts.gpu = gpu;
        parts.gpuMesh = mesh;
      }
      return parts.gpu;
    },
    /** Set an overlay's lines when `key` (what they are made from) changed since the last time. */
    overlayLines(which, key, make) {
      const k = `${which}Key`;
      if (parts[k] === key) return;
      parts[k] = key;
      parts[which].setMarkers(make());
    },
    setShaderFiles(next) { files = next; parts.renderer.setShaderFiles(next); },
  };
}
