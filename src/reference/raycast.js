// The exact image of an analytic surface: one ray per pixel centre through the scene's camera,
// intersected with the surface in object space, where it has a closed form, so each pixel gets
// the true point and the true normal, not a triangle's interpolation of them. The lighting is
// then the shaders' (shade.js), in the precision asked for.
import { vec3 } from 'gl-matrix';
import { ELLIPSOID_RADII } from '../mesh/ellipsoid.js';
import { frameOf, createFrame } from '../shading/frame.js';
import { NO_PITFALLS } from '../shading/program-features.js';
import { pixelRay } from '../camera/rays.js';
import { frameInverses } from './space.js';
import { shaderStage, shade } from './shade.js';
import { precisionStages } from './precision.js';
import { blankImage, putPixel } from './reference-image.js';

// The object-space shapes, by scene mesh name: each takes the scene's mesh entry and returns
// { intersect(o, d): the entering t or NaN, normal(p, out): the outward normal (any length) }.
// `fit` (fitUnitSphere: the farthest point at distance 1) is applied here as a scale.
const ANALYTIC_SHAPES = {
  sphere: (spec) => sphereShape(spec.fit ? 1 : (spec.radius ?? 1)),
  // src/mesh/ellipsoid.js and torus.js, with their parameter names and defaults: radii
  // (x, y, z); a torus about the y axis, `radius` to the tube's centre circle, `tube` its radius.
  ellipsoid: (spec) => {
    const r = spec.radii ?? ELLIPSOID_RADII;
    const s = spec.fit ? 1 / Math.max(...r) : 1;
    return ellipsoidShape(r.map((x) => x * s));
  },
  torus: (spec) => {
    const R = spec.radius ?? 1, r = spec.tube ?? 0.25;
    const s = spec.fit ? 1 / (R + r) : 1;
    return torusShape(R * s, r * s);
  },
};

/** The analytic shape of a scene's mesh entry, or null when it has none (a mesh, an OBJ). */
export function analyticShape(meshSpec) {
  const make = meshSpec && meshSpec.shape !== undefined ? ANALYTIC_SHAPES[meshSpec.shape] : undefined;
  return make ? make(meshSpec) : null;
}

export function sphereShape(radius) {
  const r2 = radius * radius;
  return {
    intersect(o, d) {
      // |o + t d|^2 = r^2: a t^2 + 2 b t + c = 0, the smaller root enters.
      const a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
      const c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - r2;
      const disc = b * b - a * c;
      if (!(disc >= 0)) return NaN;
      // The stable form of the smaller root: no cancellation between -b and sqrt(disc).
      const q = -b - Math.sign(b || 1) * Math.sqrt(disc);
      const t1 = q / a, t2 = c / q;
      return Math.min(t1, t2);
    },
    normal(p, out) { return vec3.copy(out, p); },
  };
}

export function ellipsoidShape(radii) {
  const unit = sphereShape(1);
  const [a, b, c] = radii;
  const os = [0, 0, 0], ds = [0, 0, 0]; // the ray in the unit sphere's space (scratch)
  return {
    intersect(o, d) {
      os[0] = o[0] / a; os[1] = o[1] / b; os[2] = o[2] / c;
      ds[0] = d[0] / a; ds[1] = d[1] / b; ds[2] = d[2] / c;
      return unit.intersect(os, ds);
    },
    // The gradient of x^2/a^2 + y^2/b^2 + z^2/c^2.
    normal(p, out) { return vec3.set(out, p[0] / (a * a), p[1] / (b * b), p[2] / (c * c)); },
  };
}

export function torusShape(major, minor) {
  const R2 = major * major, k = R2 - minor * minor;
  // f < 0 inside the tube: (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2), a quartic along a ray.
  const f = (o, d, t) => {
    const x = o[0] + t * d[0], y = o[1] + t * d[1], z = o[2] + t * d[2];
    const s = x * x + y * y + z * z + k;
    return s * s - 4 * R2 * (x * x + z * z);
  };
  const bound = sphereShape(major + minor);
  return {
    intersect(o, d) {
      // The quartic's closed form cancels badly; instead march the ray across the bounding
      // sphere in steps of a tenth of the tube's radius (no entering root is missed unless the
      // ray grazes the tube within that), then bisect the first sign change to float64.
      // From where the ray enters the bounding sphere, or from the near plane (t = 0) if that
      // is inside it: a tube the near plane cuts shows its next entering face, as when culled.
      const tb = bound.intersect(o, d);
      if (Number.isNaN(tb)) return NaN;
      const dl = Math.hypot(d[0], d[1], d[2]);
      const t1 = tb + (2 * (major + minor)) / dl;
      const t0 = Math.max(tb, 0);
      if (!(t1 > t0)) return NaN;
      const steps = Math.ceil(((t1 - t0) * dl) / (minor / 10));
      let a = t0, fa = f(o, d, a);
      for (let s = 1; s <= steps; s++) {
        let b = t0 + ((t1 - t0) * s) / steps;
        const fb = f(o, d, b);
        if (fa >= 0 && fb < 0) {
          for (let it = 0; it < 80 && b - a > 1e-15 * Math.max(1, Math.abs(a)); it++) {
            const m = (a + b) / 2;
            if (f(o, d, m) > 0) a = m; else b = m;
          }
          return b;
        }
        a = b; fa = fb;
      }
      return NaN;
    },
    normal(p, out) {
      const s = p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + k;
      return vec3.set(out, 4 * s * p[0] - 8 * R2 * p[0], 4 * s * p[1], 4 * s * p[2] - 8 * R2 * p[2]);
    },
  };
}

/**
 * What casting rays through `frame` (src/shading/frame.js) needs: the frame and its float64 inverses.
 */
export function rayCaster(frame) {
  return { frame, ...frameInverses(frame), o: [0, 0, 0], d: [0, 0, 0], q: [0, 0, 0], no: [0, 0, 0], ray: { origin: [0, 0, 0], dir: [0, 0, 0] } };
}

/**
 * The surface seen at pixel (px, py) (row 0 at the top). The ray is built in eye space from the
 * inverse projection (perspective and orthographic cameras alike) and moved to object space by
 * the inverse modelview; t names the same point in both, the map being affine. It runs from the
 * near plane (t = 0) to the far plane (t = 1): a hit outside is clipped, as the GPU clips it.
 * Only the entering hit counts: the surfaces are closed and the renderer culls back faces, so
 * where the near plane cuts into a shape the GPU shows background, and so does this.
 * Returns { t, p, n } with p the eye-space point and n the eye-space normal (not unit length:
 * the object normal by the frame's normal matrix, so the "normals by M" pitfall is honoured),
 * or null where the ray misses or the hit is clipped. caster: rayCaster(frame); shape: from
 * analyticShape.
 */
export function surfaceAt(caster, shape, px, py, out = { t: 0, p: [0, 0, 0], n: [0, 0, 0] }) {
  const { frame, o, d, q, no } = caster;
  const ray = pixelRay(caster.inverseProjection, frame.width, frame.height, px, py, caster.ray);
  const Mi = caster.inverseModelView, N = frame.normalMatrix;
  const e = ray.origin, r = ray.dir;
  // To object space: the origin is a point (w = 1), the direction a vector (w = 0).
  o[0] = Mi[0] * e[0] + Mi[4] * e[1] + Mi[8] * e[2] + Mi[12];
  o[1] = Mi[1] * e[0] + Mi[5] * e[1] + Mi[9] * e[2] + Mi[13];
  o[2] = Mi[2] * e[0] + Mi[6] * e[1] + Mi[10] * e[2] + Mi[14];
  d[0] = Mi[0] * r[0] + Mi[4] * r[1] + Mi[8] * r[2];
  d[1] = Mi[1] * r[0] + Mi[5] * r[1] + Mi[9] * r[2];
  d[2] = Mi[2] * r[0] + Mi[6] * r[1] + Mi[10] * r[2];
  const t = shape.intersect(o, d);
  if (!(t >= 0 && t <= 1)) return null;
  q[0] = o[0] + t * d[0]; q[1] = o[1] + t * d[1]; q[2] = o[2] + t * d[2];
  shape.normal(q, no);
  // Eye space: the point along the eye ray, the normal by the normal matrix (column-major 3x3).
  out.t = t;
  out.p[0] = e[0] + t * r[0]; out.p[1] = e[1] + t * r[1]; out.p[2] = e[2] + t * r[2];
  out.n[0] = N[0] * no[0] + N[3] * no[1] + N[6] * no[2];
  out.n[1] = N[1] * no[0] + N[4] * no[1] + N[7] * no[2];
  out.n[2] = N[2] * no[0] + N[5] * no[1] + N[8] * no[2];
  return out;
}

/**
 * Ray-cast `scene`'s analytic shape at width x height: the exact image of the surface, lit in
 * the fragment stage's arithmetic of `precision` (precision.js), with `pitfalls` honoured as
 * the frame and the program have them (no max, no guard, normals by M; no renormalization has
 * nothing to act on: the exact normal is unit). Returns an image (reference-image.js).
 */
export function raycast(scene, { width, height, precision = 'float64', shape = analyticShape(scene.mesh), pitfalls = scene.pitfalls ?? NO_PITFALLS } = {}) {
  if (!shape) throw new Error(`raycast: the mesh ${JSON.stringify(scene.mesh)} has no analytic surface`);
  const stages = precisionStages(precision);
  const frame = frameOf(scene, { width, height, mode: 'phong', pitfalls: { ...pitfalls, noRenormalize: false } }, createFrame(stages.uniforms));
  const caster = rayCaster(frame);
  const stage = shaderStage(frame, stages.fragment);
  const image = blankImage(width, height, scene.background);
  const hit = { t: 0, p: [0, 0, 0], n: [0, 0, 0] };
  const c = [0, 0, 0];
  for (let py = 0; py < height; py++) {
    for (let px = 0; px < width; px++) {
      if (!surfaceAt(caster, shape, px, py, hit)) continue;
      shade(c, stage, hit.p, hit.n);
      putPixel(image, py * width + px, c);
    }
  }
  return image;
}
