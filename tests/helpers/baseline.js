// Pixel baselines: reviewed PNGs under tests/render/baselines/. A render is compared with
// pixelmatch; on a mismatch the actual image and a diff image are written next to the test
// (tests/render/__actual__, __diff__) for review. UPDATE_BASELINES=1 rewrites the baselines:
// look at every one you rewrite before committing it. A missing baseline is a failure.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { encodePNG, decodePNG } from '../../src/headless/headless-gl.js';

const here = path.dirname(fileURLToPath(import.meta.url));
export const BASELINE_DIR = path.join(here, '..', 'render', 'baselines');
const ACTUAL_DIR = path.join(here, '..', 'render', '__actual__');
const DIFF_DIR = path.join(here, '..', 'render', '__diff__');

/**
 * Compare `image` with baseline `name`. Returns { differing, allowed, file }; the caller
 * asserts. `maxDiffFraction` of the pixels may differ by more than pixelmatch's `threshold`.
 */
export function compareWithBaseline(name, image, { threshold = 0.05, maxDiffFraction = 0.001 } = {}) {
  const file = path.join(BASELINE_DIR, `${name}.png`);
  const allowed = Math.floor(image.width * image.height * maxDiffFraction);
  if (process.env.UPDATE_BASELINES === '1') {
    mkdirSync(BASELINE_DIR, { recursive: true });
    writeFileSync(file, encodePNG(image));
    return { differing: 0, allowed, file, updated: true };
  }
  if (!existsSync(file)) {
    throw new Error(`no baseline ${path.relative(process.cwd(), file)}: render it with UPDATE_BASELINES=1 npm test, look at it, and commit it`);
  }
  const base = decodePNG(readFileSync(file));
  if (base.width !== image.width || base.height !== image.height) {
    throw new Error(`baseline ${name} is ${base.width}x${base.height}, the render is ${image.width}x${image.height}`);
  }
  const diff = new PNG({ width: image.width, height: image.height });
  const differing = pixelmatch(base.data, image.data, diff.data, image.width, image.height, { threshold });
  if (differing > allowed) {
    mkdirSync(ACTUAL_DIR, { recursive: true });
    mkdirSync(DIFF_DIR, { recursive: true });
    writeFileSync(path.join(ACTUAL_DIR, `${name}.png`), encodePNG(image));
    writeFileSync(path.join(DIFF_DIR, `${name}.png`), PNG.sync.write(diff));
  }
  return { differing, allowed, file };
}

/** Pixel (x, y) of an image as [r, g, b] in 0..1. */
export function pixel(image, x, y) {
  const o = (y * image.width + x) * 4;
  return [image.data[o] / 255, image.data[o + 1] / 255, image.data[o + 2] / 255];
}
