// The app's camera moves (src/app/navigate.js): bounds, framing, zoom limits, orbit and pan,
// checked with gl-matrix's own look-at and perspective (independent of src/camera/camera.js).
import { describe, it, expect } from 'vitest';
import { mat4, vec3, vec4 } from 'gl-matrix';
import { boundsOf, worldBounds, frameCamera, zoomLimits, zoomCamera, orbitCamera, panCamera, ZOOM_MIN_MARGIN, ZOOM_MAX_RADII } from '../../src/app/navigate.js';
import { readScene } from '../../src/scene/scene.js';
import { sphere } from '../../src/mesh/sphere.js';

const rad = (d) => (d * Math.PI) / 180;
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const persp = (over = {}) => readScene({ camera: { eye: [0.5, 1, 4], at: [0, 0, 0], up: [0, 1, 0], ...over } }).camera;
const ortho = () => readScene({ camera: { eye: [0, 0, 5], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'orthographic', left: -2, right: 2, bottom: -1, top: 1, near: 0.5, far: 20 } } }).camera;

/** Pixel (x right, y down) of world point p in a W x H view of `camera`, by gl-matrix. */
function pixelOf(camera, p, W, H) {
  const V = mat4.lookAt([], camera.eye, camera.at, camera.up);
  const pr = camera.projection;
  const P = pr.type === 'perspective'
    ? mat4.perspective([], rad(pr.fovy), W / H, pr.near, pr.far)
    : mat4.ortho([], pr.left, pr.right, pr.bottom, pr.top, pr.near, pr.far);
  const c = vec4.transformMat4([], [...p, 1], mat4.multiply([], P, V));
  return [((c[0] / c[3] + 1) / 2) * W, ((1 - c[1] / c[3]) / 2) * H];
}

describe('boundsOf and worldBounds', () => {
  it('give the box centre and the farthest vertex from it', () => {
    const b = boundsOf(new Float32Array([1, 2, 3, 3, 2, 3, 2, 5, 3, 2, 2, 7]));
    expect(b.center).toEqual([2, 3.5, 5]);
    expect(b.radius).toBeCloseTo(Math.hypot(1, 1.5, 2), 12);
    // A unit sphere mesh: centre 0, radius 1.
    const s = boundsOf(sphere({ segments: 16, rings: 8 }).positions);
    for (const x of s.center) expect(Math.abs(x)).toBeLessThan(1e-7);
    expect(s.radius).toBeCloseTo(1, 6);
  });

  it('fall back to the unit sphere for no vertices and a radius of 1 for one point', () => {
    expect(boundsOf(new Float32Array(0))).toEqual({ center: [0, 0, 0], radius: 1 });
    expect(boundsOf(new Float32Array([4, 5, 6]))).toEqual({ center: [4, 5, 6], radius: 1 });
  });

  it('move the sphere with the model transform, its radius by the largest scale', () => {
    const wb = worldBounds({ center: [1, 0, 0], radius: 2 }, { scale: [0.5, -3, 1], rotate: [0, 90, 0], translate: [0, 1, -2] });
    // S then Ry(90°) then T: (1, 0, 0) -> (0.5, 0, 0) -> (0, 0, -0.5) -> (0, 1, -2.5).
    expect(wb.center[0]).toBeCloseTo(0, 12);
    expect(wb.center[1]).toBeCloseTo(1, 12);
    expect(wb.center[2]).toBeCloseTo(-2.5, 12);
    expect(wb.radius).toBe(6);
  });
});

describe('frameCamera', () => {
  const wb = { center: [1, -2, 0.5], radius: 0.7 };

  it('looks at the sphere from the same direction, the sphere filling 90% of the field of view', () => {
    for (const fovy of [20, 45, 90]) {
      const cam = persp({ projection: { type: 'perspective', fovy, near: 0.1, far: 100 } });
      const f = frameCamera(cam, wb);
      expect(f.at).toEqual(wb.center);
      const before = vec3.normalize([], vec3.sub([], cam.eye, cam.at));
      const after = vec3.normalize([], vec3.sub([], f.eye, f.at));
      for (let k = 0; k < 3; k++) expect(after[k]).toBeCloseTo(before[k], 12);
      // The half-angle the sphere subtends is asin(r / d).
      const d = dist(f.eye, wb.center);
      expect(Math.asin(wb.radius / d)).toBeCloseTo(0.9 * rad(fovy / 2), 10);
      // The near plane is outside the sphere, and framing is inside the zoom range.
      expect(d - cam.projection.near).toBeGreaterThan(wb.radius);
      const { min, max } = zoomLimits(wb, f);
      expect(d).toBeGreaterThanOrEqual(min);
      expect(d).toBeLessThanOrEqual(max);
      expect(f.up).toEqual(cam.up);
      expect(f.projection).toEqual(cam.projection);
    }
  });

  it('projects the framed sphere\'s top and bottom 90% of the way to the edges (gl-matrix)', () => {
    const cam = persp();
    const f = frameCamera({ ...cam, eye: [0, 0, 10], at: [0, 0, 0] }, { center: [0, 0, 0], radius: 1 });
    // The tangent points of the silhouette seen from the eye: at angle asin(r/d) off the axis.
    const d = dist(f.eye, f.at);
    const a = Math.asin(1 / d);
    const L = Math.sqrt(d * d - 1);
    const t = [0, L * Math.sin(a), f.eye[2] - L * Math.cos(a)]; // where the eye's ray touches the sphere
    expect(Math.hypot(...t)).toBeCloseTo(1, 12);
    const [, y] = pixelOf(f, t, 1000, 1000);
    expect(Math.abs(y - 500) / 500).toBeCloseTo(Math.tan(0.9 * rad(22.5)) / Math.tan(rad(22.5)), 6);
  });

  it('looks down +z when the eye sits on the target', () => {
    const f = frameCamera({ ...persp(), eye: [2, 1, 0], at: [2, 1, 0] }, { center: [0, 0, 0], radius: 1 });
    expect(f.eye[0]).toBe(0);
    expect(f.eye[1]).toBe(0);
    expect(f.eye[2]).toBeGreaterThan(1);
  });

  it('sizes an orthographic view to the sphere, keeping its aspect, with the sphere between near and far', () => {
    const cam = ortho();
    const f = frameCamera(cam, wb);
    const p = f.projection;
    expect(p.top - p.bottom).toBeCloseTo((2 * wb.radius) / 0.9, 12);
    expect((p.right - p.left) / (p.top - p.bottom)).toBeCloseTo(2, 12);
    const d = dist(f.eye, wb.center);
    expect(p.near).toBeLessThanOrEqual(d - wb.radius);
    expect(p.far).toBeGreaterThanOrEqual(d + wb.radius);
    expect(f.at).toEqual(wb.center);
  });
});

describe('zoom', () => {
  const wb = { center: [0, 0, 0], radius: 2 };

  it('stops just outside the bounding sphere (and its near plane) and at 20 radii', () => {
    const cam = persp({ eye: [0, 0, 10], at: [0, 0, 0] });
    const { min, max } = zoomLimits(wb, cam);
    expect(ZOOM_MAX_RADII).toBe(20);
    expect(max).toBe(40);
    // Outside the sphere by a small margin plus the near distance, so the near plane never cuts it.
    expect(min).toBeCloseTo(2 * (1 + ZOOM_MIN_MARGIN) + 0.1, 12);
    expect(min - cam.projection.near).toBeGreaterThan(wb.radius);
    expect(min).toBeLessThan(wb.radius * 1.25 + cam.projection.near);

    const near = zoomCamera(cam, 1e-6, wb);
    expect(near.limit).toBe('near');
    expect(dist(near.camera.eye, wb.center)).toBeCloseTo(min, 9);
    const far = zoomCamera(cam, 1e6, wb);
    expect(far.limit).toBe('far');
    expect(dist(far.camera.eye, wb.center)).toBeCloseTo(max, 9);
    const free = zoomCamera(cam, 0.5, wb);
    expect(free.limit).toBe(null);
    expect(free.camera.eye).toEqual([0, 0, 5]);
    expect(free.camera.at).toEqual([0, 0, 0]);
    expect(cam.eye).toEqual([0, 0, 10]); // a new camera; the old one untouched
  });

  it('moves along the view line, and stops a panned camera at the same sphere', () => {
    // Looking at a point beside the mesh: the limits are distances from the mesh's centre.
    const cam = persp({ eye: [1, 0.5, 12], at: [1, 0.5, 0] });
    const { min, max } = zoomLimits(wb, cam);
    for (const factor of [1e-6, 1e6]) {
      const { camera, limit } = zoomCamera(cam, factor, wb);
      expect(camera.eye[0]).toBeCloseTo(1, 12); // on the view line
      expect(camera.eye[1]).toBeCloseTo(0.5, 12);
      expect(dist(camera.eye, wb.center)).toBeCloseTo(factor < 1 ? min : max, 9);
      expect(limit).toBe(factor < 1 ? 'near' : 'far');
    }
  });

  it('along a slanted view line, zoomed in all the way, stays outside the sphere', () => {
    const cam = persp({ eye: [3, 4, 5], at: [0.3, -0.2, 0.1] });
    const { camera } = zoomCamera(cam, 0, wb);
    expect(dist(camera.eye, wb.center)).toBeCloseTo(zoomLimits(wb, cam).min, 9);
    // Zooming back out from there lands where the same factor says.
    const out = zoomCamera(camera, 2, wb);
    expect(dist(out.camera.eye, out.camera.at)).toBeCloseTo(2 * dist(camera.eye, camera.at), 9);
  });
});

describe('orbitCamera', () => {
  // gl-matrix's vectors (src/camera/orbit.js) are float32: 6 digits.
  it('turns the eye about up through at, keeping its distance', () => {
    const cam = persp({ eye: [0, 0, 3], at: [0, 0, 0] });
    const o = orbitCamera(cam, Math.PI / 2, 0);
    expect(o.eye[0]).toBeCloseTo(3, 6);
    expect(o.eye[1]).toBeCloseTo(0, 6);
    expect(o.eye[2]).toBeCloseTo(0, 6);
    expect(o.at).toEqual(cam.at);
    expect(cam.eye).toEqual([0, 0, 3]);
  });

  it('tilts towards up by the elevation, and stops short of the pole', () => {
    const cam = persp({ eye: [1, 2, 5], at: [1, 2, 2] });
    const up = orbitCamera(cam, 0, rad(30));
    expect(dist(up.eye, up.at)).toBeCloseTo(3, 6);
    expect(up.eye[1] - 2).toBeCloseTo(3 * Math.sin(rad(30)), 6);
    const top = orbitCamera(cam, 0, rad(120));
    const cosToUp = (top.eye[1] - 2) / dist(top.eye, top.at);
    expect(cosToUp).toBeLessThan(1);
    expect(cosToUp).toBeGreaterThan(Math.cos(0.05));
  });
});

describe('panCamera', () => {
  it('keeps the point at the depth of at under the fingers (perspective, checked with gl-matrix)', () => {
    for (const cam of [persp(), persp({ eye: [-3, 2, -1], at: [0.5, 0, 0.2], projection: { type: 'perspective', fovy: 30, near: 0.1, far: 100 } })]) {
      const W = 800, H = 600;
      for (const [dx, dy] of [[40, 0], [0, -25], [-17, 33]]) {
        const p = panCamera(cam, dx, dy, H);
        // Eye and at move together: same view direction, same distance.
        expect(vec3.sub([], p.eye, p.at).map((x) => Number(x.toFixed(9)))).toEqual(vec3.sub([], cam.eye, cam.at).map((x) => Number(x.toFixed(9))));
        const [x, y] = pixelOf(p, cam.at, W, H);
        expect(x).toBeCloseTo(W / 2 + dx, 6);
        expect(y).toBeCloseTo(H / 2 + dy, 6);
      }
    }
  });

  it('keeps every point under the fingers in an orthographic view', () => {
    const cam = ortho();
    const W = 400, H = 200; // the projection's aspect (4 x 2)
    const q = [0.7, -0.3, 1];
    const [x0, y0] = pixelOf(cam, q, W, H);
    const p = panCamera(cam, 12, -7, H);
    const [x1, y1] = pixelOf(p, q, W, H);
    expect(x1 - x0).toBeCloseTo(12, 6);
    expect(y1 - y0).toBeCloseTo(-7, 6);
  });
});
