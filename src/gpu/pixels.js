// Images as plain data: { width, height, data } with RGBA bytes and row 0 at the top (as in a
// PNG). WebGL's readPixels returns row 0 at the bottom; flipRows turns one into the other.
export function flipRows(raw, width, height, out = new Uint8Array(raw.length)) {
  const row = width * 4;
  for (let y = 0; y < height; y++) out.set(raw.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  return out;
}

/** Read the current drawing buffer of `gl` as an image with row 0 at the top. */
export function readImage(gl, width = gl.drawingBufferWidth, height = gl.drawingBufferHeight) {
  const raw = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, raw);
  return { width, height, data: flipRows(raw, width, height) };
}
