// How the GPU workers draw a picture to grade (src/grade/batch/glsl-worker.js in headless-gl,
// src/grade/page/render-worker.js in a browser's Worker): into a float render target, so a colour
// that is NaN or infinite before it becomes 8 bits can be seen and named; the 8-bit picture is
// made from it the way the GPU converts to a normalized format (clamp, round to nearest). Where
// nothing was drawn is found by drawing again on another background.
//
// No GL of its own: floatTargets is given the worker's context (which must have
// OES_texture_float); the rest is plain arrays.

/**
 * Float RGBA render targets (with a depth buffer) of `gl`, one per size, made once:
 * `target(width, height)` binds the one of that size and returns { fb, pixels } (pixels: a
 * Float32Array for its readPixels). `what` begins the error a target that is not complete throws.
 */
export function floatTargets(gl, what = '') {
  const targets = new Map(); // "w x h" -> { fb, pixels }
  return function target(width, height) {
    const key = `${width}x${height}`;
    let t = targets.get(key);
    if (!t) {
      const tex = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, tex);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, width, height, 0, gl.RGBA, gl.FLOAT, null);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      const depth = gl.createRenderbuffer();
      gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, width, height);
      const fb = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
      if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`${what}a ${key} float render target is not complete`);
      t = { fb, pixels: new Float32Array(width * height * 4) };
      targets.set(key, t);
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.fb);
    return t;
  };
}

/**
 * Float RGBA (row 0 at the bottom) -> { width, height, data: 8-bit RGBA (row 0 at the top),
 * nonFinite: how many pixels have a NaN or infinite channel, firstNonFinite: [x, y] | null }.
 */
export function floatToImage(px, width, height) {
  const data = new Uint8Array(width * height * 4);
  let nonFinite = 0, first = null;
  for (let y = 0; y < height; y++) {
    const src = (height - 1 - y) * width * 4, dst = y * width * 4;
    for (let x = 0; x < width; x++) {
      const s = src + x * 4, d = dst + x * 4;
      let bad = false;
      for (let c = 0; c < 3; c++) {
        const v = px[s + c];
        if (!Number.isFinite(v)) bad = true;
        data[d + c] = Math.round((v > 1 ? 1 : v > 0 ? v : 0) * 255);
      }
      data[d + 3] = 255;
      if (bad) { nonFinite++; if (!first) first = [x, y]; }
    }
  }
  return { width, height, data, nonFinite, firstNonFinite: first };
}

/** A second background that differs from `bg` in every channel. */
export const otherBackground = (bg) => bg.map((c) => (c < 0.5 ? c + 0.4 : c - 0.4));

/**
 * Adds to `image` (drawn on `background`) its coverage (1 where a pixel is the same in `other`,
 * the same drawing on otherBackground(background): something was drawn there) and the
 * background as 8 bits. Returns `image`.
 */
export function addCoverage(image, other, background) {
  const coverage = new Uint8Array(image.width * image.height);
  for (let k = 0; k < coverage.length; k++) {
    const o = k * 4;
    coverage[k] = image.data[o] === other.data[o] && image.data[o + 1] === other.data[o + 1] && image.data[o + 2] === other.data[o + 2] ? 1 : 0;
  }
  image.coverage = coverage;
  image.background = background.map((c) => Math.round(Math.min(Math.max(c, 0), 1) * 255));
  return image;
}
