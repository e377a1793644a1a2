// The reference renderer's images: { width, height, data, color, coverage }, row 0 at the top
// like src/gpu/pixels.js's readImage, so they compare pixel for pixel with what the GPU drew.
//   data      RGBA bytes: the colour as the framebuffer stores it (round(255 c), alpha 255)
//   color     Float64Array, 3 per pixel: the colour before it became 8 bits (clamped to [0, 1])
//   coverage  Uint8Array, 1 where the surface covers the pixel's centre, 0 on the background
//   background  the background's RGB bytes (what an uncovered pixel holds)

/** A width x height image cleared to the scene's background, as the renderer clears. */
export function blankImage(width, height, background = [0, 0, 0]) {
  const n = width * height;
  const data = new Uint8Array(n * 4);
  const color = new Float64Array(n * 3);
  const bg = background.map((x) => Math.round(Math.min(Math.max(x, 0), 1) * 255));
  // One RGBA pixel, repeated: a 32-bit fill in the platform's byte order.
  const pixel = new Uint8Array([bg[0], bg[1], bg[2], 255]);
  new Uint32Array(data.buffer).fill(new Uint32Array(pixel.buffer)[0]);
  if (background[0] !== 0 || background[1] !== 0 || background[2] !== 0) {
    for (let k = 0; k < n; k++) { color[k * 3] = background[0]; color[k * 3 + 1] = background[1]; color[k * 3 + 2] = background[2]; }
  }
  return { width, height, data, color, coverage: new Uint8Array(n), background: bg };
}

/** Write colour c (already clamped) at pixel k = py * width + px, and mark it covered. */
export function putPixel(image, k, c) {
  image.color[k * 3] = c[0]; image.color[k * 3 + 1] = c[1]; image.color[k * 3 + 2] = c[2];
  // UNORM8 conversion: round to nearest (what GL asks of a conversion to a normalized format).
  image.data[k * 4] = Math.round(c[0] * 255);
  image.data[k * 4 + 1] = Math.round(c[1] * 255);
  image.data[k * 4 + 2] = Math.round(c[2] * 255);
  image.coverage[k] = 1;
}
