// src/camera/orbit.js: the eye on a sphere about `at`. Each direction is pinned by geometry worked out
// by hand (not by calling orbit twice): a positive elevation lifts the eye towards `up`, over the
// target; a positive azimuth turns it about `up` by the right-hand rule; the tilt stops short of
// the poles; nothing becomes NaN. (orbit works in gl-matrix's float32 vec3: 6 digits.)
import { describe, it, expect } from 'vitest';
import { orbit } from '../../src/camera/orbit.js';

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const len = (a) => Math.hypot(a[0], a[1], a[2]);
// The angle (radians) between the eye's offset from `at` and `up`.
const polarOf = (eye, at, up) => Math.acos(dot(sub(eye, at), up) / (len(sub(eye, at)) * len(up)));
const expectVec = (a, b, digits = 6) => { for (let k = 0; k < 3; k++) expect(a[k]).toBeCloseTo(b[k], digits); };

describe('orbit: elevation (the vertical drag)', () => {
  it('lifts the eye towards up, over the target, by exactly the angle asked', () => {
    // From the equator at distance 3 on +z, up +y: +0.3 rad puts the eye at 3 (0, sin 0.3, cos 0.3).
    const eye = orbit([0, 0, 3], [0, 0, 0], [0, 1, 0], 0, 0.3);
    expectVec(eye, [0, 3 * Math.sin(0.3), 3 * Math.cos(0.3)]);
    expect(eye[1]).toBeGreaterThan(0); // above the target
  });

  it('lowers it for a negative elevation, symmetrically', () => {
    expectVec(orbit([0, 0, 3], [0, 0, 0], [0, 1, 0], 0, -0.3), [0, -3 * Math.sin(0.3), 3 * Math.cos(0.3)]);
  });

  it('tilts in the plane of up and the view direction, about a target off the origin, for any up', () => {
    // up +z, target (1, 2, 3), the eye 2 along +x from it: +pi/6 gives (1 + 2 cos 30, 2, 3 + 2 sin 30).
    const at = [1, 2, 3];
    const eye = orbit([3, 2, 3], at, [0, 0, 1], 0, Math.PI / 6);
    expectVec(eye, [1 + 2 * Math.cos(Math.PI / 6), 2, 3 + 1]);
    // A non-unit up means the same axis.
    expectVec(orbit([3, 2, 3], at, [0, 0, 7], 0, Math.PI / 6), eye);
  });

  it('stops short of either pole however far the drag goes, the eye still on its sphere', () => {
    for (const elevation of [Math.PI, 10, 1e6, -Math.PI, -10, -1e6]) {
      const eye = orbit([0, 0, 3], [0, 0, 0], [0, 1, 0], 0, elevation);
      expect(eye.every(Number.isFinite)).toBe(true);
      expect(len(eye)).toBeCloseTo(3, 6);
      const polar = polarOf(eye, [0, 0, 0], [0, 1, 0]);
      // Never on the pole (where up would be parallel to the view direction), never past it
      // (the drag does not flip the camera over), and close to it: within 2 degrees.
      if (elevation > 0) { expect(polar).toBeGreaterThan(0.005); expect(polar).toBeLessThan((2 * Math.PI) / 180); } else {
        expect(Math.PI - polar).toBeGreaterThan(0.005); expect(Math.PI - polar).toBeLessThan((2 * Math.PI) / 180);
      }
      // The eye stays on the side it came from (z > 0): it did not pass over the pole.
      expect(eye[2]).toBeGreaterThan(0);
    }
  });

  it('goes back down from the pole limit, and does not move where it is already held', () => {
    const top = orbit([0, 0, 3], [0, 0, 0], [0, 1, 0], 0, 10);
    expectVec(orbit(top, [0, 0, 0], [0, 1, 0], 0, 1), top, 6); // further up: held
    expect(polarOf(orbit(top, [0, 0, 0], [0, 1, 0], 0, -0.5), [0, 0, 0], [0, 1, 0])).toBeCloseTo(polarOf(top, [0, 0, 0], [0, 1, 0]) + 0.5, 6);
  });
});

describe('orbit: azimuth (the horizontal drag)', () => {
  it('turns the eye about up by the right-hand rule, keeping its height and distance', () => {
    // About +y by +90 deg, +z goes to +x: the eye at (0, 1, 3) ends at (3, 1, 0).
    expectVec(orbit([0, 1, 3], [0, 0, 0], [0, 1, 0], Math.PI / 2, 0), [3, 1, 0]);
    // By -90 deg, to -x; by 180 deg, behind the target.
    expectVec(orbit([0, 1, 3], [0, 0, 0], [0, 1, 0], -Math.PI / 2, 0), [-3, 1, 0]);
    expectVec(orbit([0, 1, 3], [0, 0, 0], [0, 1, 0], Math.PI, 0), [0, 1, -3]);
    // About +z by +90 deg, +x goes to +y.
    expectVec(orbit([2, 0, 5], [0, 0, 4], [0, 0, 1], Math.PI / 2, 0), [0, 2, 5]);
  });

  it('combines with elevation: turn first, then tilt', () => {
    // From (0, 0, 3) about +y by +90 deg to (3, 0, 0), then up 0.3 rad.
    expectVec(orbit([0, 0, 3], [0, 0, 0], [0, 1, 0], Math.PI / 2, 0.3), [3 * Math.cos(0.3), 3 * Math.sin(0.3), 0]);
  });
});

describe('orbit: degenerate input', () => {
  it('writes into out, which may be the eye itself (the app orbits in place), and returns it', () => {
    const eye = [0, 0, 3];
    expect(orbit(eye, [0, 0, 0], [0, 1, 0], Math.PI / 2, 0, eye)).toBe(eye);
    expectVec(eye, [3, 0, 0]);
    const out = [9, 9, 9];
    expect(orbit([0, 0, 3], [0, 0, 0], [0, 1, 0], 0, 0, out)).toBe(out);
    expectVec(out, [0, 0, 3]);
  });

  it('gives no NaN for an eye on the up axis or on the target', () => {
    for (const [eye, at] of [[[0, 3, 0], [0, 0, 0]], [[0, -3, 0], [0, 0, 0]], [[1, 1, 1], [1, 1, 1]]]) {
      for (const [az, el] of [[0, 0.5], [1, -0.5], [0.3, 0]]) {
        const out = orbit(eye, at, [0, 1, 0], az, el);
        expect(out.every(Number.isFinite), `${eye} ${az} ${el}: ${out}`).toBe(true);
        expect(len(sub(out, at))).toBeCloseTo(len(sub(eye, at)), 6);
      }
    }
  });
});
