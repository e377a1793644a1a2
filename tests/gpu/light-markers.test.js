// src/gpu/light-markers.js lightMarkers: where each light is drawn, checked by geometry: a point light's
// cross is centred on it, a spot's cone opens at its cutoff about its axis, a directional light's
// arrow points the way the light travels.
import { describe, it, expect } from 'vitest';
import { lightMarkers } from '../../src/gpu/light-markers.js';

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const len = (a) => Math.hypot(a[0], a[1], a[2]);
const unit = (a) => a.map((x) => x / len(a));
const angleDeg = (a, b) => (Math.acos(Math.max(-1, Math.min(1, dot(a, b) / (len(a) * len(b))))) * 180) / Math.PI;
// The segments of a marker set: [[a, b, colorA, colorB], ...].
function segments({ positions, colors, count }) {
  expect(positions).toBeInstanceOf(Float32Array);
  expect(positions).toHaveLength(count * 3);
  expect(colors).toHaveLength(count * 3);
  expect(count % 2).toBe(0);
  const out = [];
  const at = (arr, v) => [arr[v * 3], arr[v * 3 + 1], arr[v * 3 + 2]];
  for (let v = 0; v < count; v += 2) out.push([at(positions, v), at(positions, v + 1), at(colors, v), at(colors, v + 1)]);
  return out;
}
const close = (a, b, digits = 5) => { for (let k = 0; k < 3; k++) expect(a[k]).toBeCloseTo(b[k], digits); };

describe('lightMarkers', () => {
  it('draws a point light as three axis segments of length 2 size, centred on its position', () => {
    const P = [1, -2, 0.5];
    const s = segments(lightMarkers([{ type: 'point', position: P, Id: [0.5, 2, 0] }], { size: 0.1 }));
    expect(s).toHaveLength(3);
    s.forEach(([a, b], k) => {
      close([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2], P);
      const d = sub(b, a);
      expect(len(d)).toBeCloseTo(0.2, 5);
      expect(Math.abs(d[k])).toBeCloseTo(0.2, 5); // along axis k
    });
    // Its colour: the diffuse intensity lifted to 0.4 + 0.6 min(Id, 1), so a dim light still shows.
    for (const [, , ca, cb] of s) { close(ca, [0.7, 1, 0.4]); close(cb, ca); }
  });

  it('draws a spot\'s axis along its direction and its cone at the cutoff angle', () => {
    const P = [0.5, 1, 2], dir = [0.2, -1, -0.3], cutoff = 25, coneLength = 0.8;
    const s = segments(lightMarkers([{ type: 'spot', position: P, direction: dir, cutoff, Id: [1, 1, 1] }], { size: 0.05, coneLength }));
    // The cross (3), the axis (1), the rim (24) and four spokes from the apex.
    expect(s).toHaveLength(3 + 1 + 24 + 4);
    const [from, tip] = s[3];
    close(from, P);
    close(sub(tip, P), unit(dir).map((x) => x * coneLength));
    const rim = s.slice(4, 28);
    for (const [a, b] of rim) {
      for (const q of [a, b]) {
        // Every rim point: at the cutoff angle off the axis, seen from the apex, in the plane
        // through the tip perpendicular to the axis.
        expect(angleDeg(sub(q, P), dir)).toBeCloseTo(cutoff, 3);
        expect(dot(sub(q, tip), unit(dir))).toBeCloseTo(0, 5);
      }
    }
    // The rim is a closed loop: each segment starts where the last ended.
    rim.forEach(([a], k) => close(a, rim[(k + 23) % 24][1]));
    for (const [a, b] of s.slice(28)) { close(a, P); expect(angleDeg(sub(b, P), dir)).toBeCloseTo(cutoff, 3); }
  });

  it('draws a spot without a cone (cutoff 180) at 45 degrees, and caps a wide one below 90', () => {
    const at = (cutoff) => segments(lightMarkers([{ type: 'spot', position: [0, 0, 0], direction: [0, 0, -1], cutoff, Id: [1, 1, 1] }]))[4][0];
    expect(angleDeg(at(180), [0, 0, -1])).toBeCloseTo(45, 3);
    expect(angleDeg(at(120), [0, 0, -1])).toBeCloseTo(89, 3);
  });

  it('draws a directional light as an arrow towards the origin, pointing the way the light travels', () => {
    const dir = [1, -2, -2]; // unit (1, -2, -2) / 3
    const s = segments(lightMarkers([{ type: 'directional', direction: dir, Id: [1, 1, 1] }]));
    expect(s).toHaveLength(3);
    const [from, to] = s[0];
    const u = unit(dir);
    close(from, u.map((x) => -1.6 * x));
    close(to, u.map((x) => -1.1 * x));
    expect(angleDeg(sub(to, from), dir)).toBeCloseTo(0, 3); // the shaft runs along the light
    // The two barbs leave the head backwards, symmetric about the shaft.
    const barbs = s.slice(1).map(([a, b]) => { close(a, to); return sub(b, a); });
    for (const d of barbs) expect(dot(d, u)).toBeLessThan(0);
    expect(angleDeg(barbs[0], u.map((x) => -x))).toBeCloseTo(angleDeg(barbs[1], u.map((x) => -x)), 5);
    close(barbs[0].map((x, k) => x + barbs[1][k]), u.map((x) => -0.24 * x));
  });

  it('draws nothing for ambient light or no lights, and every light of a mixed list in order', () => {
    expect(lightMarkers([]).count).toBe(0);
    expect(lightMarkers([{ type: 'ambient', Ia: [1, 1, 1] }]).count).toBe(0);
    const mixed = lightMarkers([
      { type: 'ambient', Ia: [1, 1, 1] },
      { type: 'point', position: [0, 0, 1], Id: [1, 1, 1] },
      { type: 'directional', direction: [0, 0, -1], Id: [1, 1, 1] },
    ]);
    expect(mixed.count).toBe(2 * (3 + 3));
    close(segments(mixed)[3][1], [0, 0, 1.1]); // the directional arrow after the point cross
  });
});
