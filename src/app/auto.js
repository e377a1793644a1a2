// Auto mode: for the current scene and an error budget, the cheapest shading mode and
// tessellation that meets it — from numbers measured here and now, not from a rule of thumb.
// Each candidate is drawn at a small size with the scene's camera: its frame time is the median
// of a few frames closed by a one-pixel readPixels, its error the 99th percentile of |Δ| over the
// interior pixels against the exact reference (ray-cast for a sphere, src/reference).
import { readImage } from '../gpu/pixels.js';
import { errorMeasures } from '../reference/errors.js';
import { referenceImage } from '../reference/reference.js';
import { sphere } from '../mesh/sphere.js';
import { SHADING_MODES } from '../shading/program-features.js';

const SPHERE_LEVELS = [8, 16, 32, 64, 128];

function medianMs(fn, runs) {
  const t = [];
  for (let k = 0; k < runs; k++) {
    const t0 = performance.now();
    fn();
    t.push(performance.now() - t0);
  }
  t.sort((a, b) => a - b);
  return t[Math.floor(t.length / 2)];
}

// Between candidates the page gets the main thread back (a frame, input), so measuring all
// fifteen never freezes it.
const yieldToPage = () => new Promise((r) => setTimeout(r, 0));

/**
 * Measure every candidate and choose. `current` is the uploaded mesh and `mesh` its CPU copy,
 * for scenes that are not a sphere (then only the mode varies). Resolves to { choice, rows,
 * budget, reason }.
 */
export async function chooseCheapest({ gl, renderer, scene, current, mesh, budget = 2, size = 160, runs = 5 }) {
  const px = new Uint8Array(4);
  const isSphere = scene.mesh.shape === 'sphere';
  const reference = referenceImage(scene, isSphere ? null : mesh, { width: size, height: size });
  const levels = isSphere ? SPHERE_LEVELS : [null];
  const rows = [];
  for (const segments of levels) {
    const gpu = segments ? renderer.upload(sphere({ segments, rings: segments / 2, radius: scene.mesh.radius })) : current;
    for (const mode of SHADING_MODES) {
      await yieldToPage();
      const frame = () => {
        renderer.draw(gpu, scene, { width: size, height: size, mode });
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      };
      frame(); // compile and warm up outside the timing
      const ms = medianMs(frame, runs);
      renderer.draw(gpu, scene, { width: size, height: size, mode });
      const e = errorMeasures(readImage(gl, size, size), reference);
      rows.push({ mode, segments, ms, p99: e.interior.p99, max: e.interior.max });
    }
    if (segments) renderer.release(gpu);
  }
  const ok = rows.filter((r) => r.p99 <= budget).sort((a, b) => a.ms - b.ms);
  const choice = ok[0] ?? null;
  const name = (r) => `${r.mode}${r.segments ? ` on ${r.segments} segments` : ''}`;
  let reason;
  if (!choice) {
    const best = [...rows].sort((a, b) => a.p99 - b.p99)[0];
    reason = `No candidate meets ${budget}/255; the most accurate is ${name(best)} (p99 ${best.p99}/255, ${best.ms.toFixed(2)} ms).`;
  } else {
    const cheaperFailing = rows.filter((r) => r.ms < choice.ms && r.p99 > budget).sort((a, b) => b.ms - a.ms)[0];
    reason = `${name(choice)}: p99 ${choice.p99}/255 (budget ${budget}) in ${choice.ms.toFixed(2)} ms, the cheapest of ${ok.length} that meet the budget` +
      (cheaperFailing ? `; the next cheaper, ${name(cheaperFailing)}, misses it (p99 ${cheaperFailing.p99}/255).` : '.');
  }
  return { choice, rows, budget, reason };
}
