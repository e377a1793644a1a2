// Headless rendering with headless-gl (npm `gl`): the same renderer as the browser, drawing
// into an offscreen WebGL 1 context. headless-gl needs an X display (xvfb-run -a provides one);
// without it createContext returns null, and we say so instead of failing later.
import { createRequire } from 'node:module';
import { PNG } from 'pngjs';

const require = createRequire(import.meta.url);

export function createHeadlessContext(width, height) {
  let createGL;
  try {
    createGL = require('gl');
  } catch (err) {
    throw new Error(`headless-gl (npm "gl") is not installed or did not build: ${err.message}\n` +
      'It needs: apt-get install -y libxi-dev libxext-dev libx11-dev pkg-config xvfb, then npm install.');
  }
  const gl = createGL(width, height, { preserveDrawingBuffer: true, antialias: false });
  if (!gl) {
    throw new Error('headless-gl could not create a WebGL context: no X display. Run under `xvfb-run -a`' +
      (process.env.DISPLAY ? ` (DISPLAY=${process.env.DISPLAY} did not answer)` : ' (DISPLAY is not set)'));
  }
  return gl;
}

/** Resize a headless-gl context's drawing buffer. */
export function resizeHeadless(gl, width, height) {
  gl.getExtension('STACKGL_resize_drawingbuffer').resize(width, height);
}

export function destroyHeadless(gl) {
  gl.getExtension('STACKGL_destroy_context')?.destroy();
}

export { readImage } from '../gpu/pixels.js';

export function encodePNG({ width, height, data }) {
  const png = new PNG({ width, height });
  png.data = Buffer.from(data.buffer, data.byteOffset, data.byteLength);
  return PNG.sync.write(png);
}

export function decodePNG(buffer) {
  const png = PNG.sync.read(buffer);
  return { width: png.width, height: png.height, data: new Uint8Array(png.data.buffer, png.data.byteOffset, png.data.byteLength) };
}
