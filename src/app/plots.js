// Two small plots for the light being edited: its attenuation 1 / (a + b d + c d^2) against
// distance, and a spot's falloff cos^e(theta) (zero past the cutoff) against the angle off its
// axis. Canvas 2D; the curves come from the same JS functions the tests use (src/shading/lighting.js).
import { attenuation } from '../shading/lighting.js';

// The plot's box: the title has a band of its own above it (the curve starts at its top left,
// where the title was drawn over it), the x label a band below.
const TOP = 20;
const top = (pad) => TOP + pad / 4;

function axes(ctx, w, h, pad, title, xLabel) {
  ctx.clearRect(0, 0, w, h);
  ctx.fillStyle = 'rgba(0, 0, 0, 0.55)';
  ctx.fillRect(0, 0, w, h);
  ctx.strokeStyle = '#888';
  ctx.beginPath();
  ctx.moveTo(pad, top(pad)); ctx.lineTo(pad, h - pad); ctx.lineTo(w - pad / 2, h - pad);
  ctx.stroke();
  ctx.fillStyle = '#ccc';
  ctx.font = '11px system-ui, sans-serif';
  ctx.fillText(title, 4, 14, w - 8);
  ctx.fillText(xLabel, w - pad / 2 - ctx.measureText(xLabel).width, h - 6);
}

// The curve's pixel at t in [0, 1] and y in [0, 1] of the box.
const at = (w, h, pad, t, y) => [pad + t * (w - 1.5 * pad), h - pad - y * (h - pad - top(pad))];

function curve(ctx, w, h, pad, n, f, yMax, color) {
  ctx.strokeStyle = color;
  ctx.beginPath();
  for (let k = 0; k <= n; k++) {
    const t = k / n;
    const [px, py] = at(w, h, pad, t, Math.min(f(t) / yMax, 1));
    if (k === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
  }
  ctx.stroke();
}

/** Intensity factor against distance d in [0, dMax]; marks the light's current distance. */
export function plotAttenuation(canvas, abc, { dMax = 4, distance = null } = {}) {
  const ctx = canvas.getContext('2d');
  const { width: w, height: h } = canvas;
  const pad = 24;
  const f0 = attenuation(abc, 0);
  const yMax = Number.isFinite(f0) ? Math.max(1, Math.min(f0, 4)) : 4;
  axes(ctx, w, h, pad, `1/(${abc[0]} + ${abc[1]}d + ${abc[2]}d²)`, `d → ${dMax}`);
  ctx.fillText(yMax.toFixed(1), 2, top(pad) + 8); // the top of the y axis
  curve(ctx, w, h, pad, 120, (t) => attenuation(abc, t * dMax), yMax, '#ffd060');
  if (distance != null && distance <= dMax) {
    const [px] = at(w, h, pad, distance / dMax, 0);
    ctx.strokeStyle = '#6cf';
    ctx.beginPath(); ctx.moveTo(px, top(pad)); ctx.lineTo(px, h - pad); ctx.stroke();
  }
}

/** cos^e of the angle off the spot's axis, 0..90 degrees, zero beyond the cutoff. */
export function plotSpot(canvas, exponent, cutoff) {
  const ctx = canvas.getContext('2d');
  const { width: w, height: h } = canvas;
  const pad = 24;
  axes(ctx, w, h, pad, `cos^${exponent} θ, cutoff ${cutoff}°`, 'θ → 90°');
  curve(ctx, w, h, pad, 180, (t) => {
    const deg = t * 90;
    return deg > cutoff ? 0 : Math.cos((deg * Math.PI) / 180) ** exponent;
  }, 1, '#ffd060');
}

/** A plot's place kept with a note in it, for a light that has no such falloff. */
export function plotNote(canvas, text) {
  const ctx = canvas.getContext('2d');
  const { width: w, height: h } = canvas;
  ctx.clearRect(0, 0, w, h);
  ctx.fillStyle = 'rgba(0, 0, 0, 0.55)';
  ctx.fillRect(0, 0, w, h);
  ctx.fillStyle = '#999';
  ctx.font = '11px system-ui, sans-serif';
  // Word-wrapped to the plot's width, centred.
  const lines = [];
  for (const word of text.split(' ')) {
    const last = lines.length ? `${lines[lines.length - 1]} ${word}` : word;
    if (lines.length && ctx.measureText(last).width <= w - 16) lines[lines.length - 1] = last; else lines.push(word);
  }
  lines.forEach((line, k) => ctx.fillText(line, 8, h / 2 + 4 + 14 * (k - (lines.length - 1) / 2)));
}
