// The scene file: one JSON format for the app, the CLI and the tests.
//
// readScene(input, { source }) checks every field, fills in the documented defaults and
// returns a new, complete scene object (plain data). A bad field throws a SceneError that
// names it (`lights[0].attenuation`) and says what was expected. The defaults are written
// out below and in docs/scene.schema.json, from which docs/scene-format.md is generated
// (npm run docs:scene; tests/scene/scene/schema.test.js holds the three to agreeing).

import { jsonErrorPosition } from './json-error.js';
import { SHADING_MODES, MAX_LIGHTS, PITFALL_NAMES } from '../shading/program-features.js';
import { WEIGHTINGS } from '../mesh/normals.js';
import { ELLIPSOID_RADII } from '../mesh/ellipsoid.js';
import { TETRASPHERE_MAX_SUBDIVISIONS } from '../mesh/tetrasphere.js';
import { analyticNormal } from '../mesh/analytic.js';
import { WINDINGS } from '../mesh/winding.js';
import { NORMAL_SOURCES } from '../mesh/prepare.js';
import { OBJ_SIZE_LIMIT } from '../mesh/obj.js';

export { SHADING_MODES, WEIGHTINGS };

export class SceneError extends Error {
  constructor(message, { field = null, source = null, line = null } = {}) {
    const where = [source, line != null ? `line ${line}` : null, field].filter(Boolean).join(': ');
    super(where ? `${where}: ${message}` : message);
    this.name = 'SceneError';
    this.field = field;
    this.source = source;
    this.line = line;
    this.reason = message;
  }
}

export const SHAPES = Object.freeze(['sphere', 'cube', 'torus', 'ellipsoid', 'teapot', 'bunny', 'tetrasphere']);
const MODEL_SHAPES = new Set(['teapot', 'bunny']);

// The lecture's lab: a teapot lit by one point light at p0 = (0, 0, .6) with 1/d^2 falloff,
// ka = kd = .5, ks = 1, Ia = .1, Id = Is = .8, alpha = 10. The teapot is fitted into the unit
// sphere and pushed back to z = -1 so the light sits between it and the camera, about one
// unit in front of its body, where 1/d^2 is close to 1 (right where the lecture's picture is).
export const DEFAULT_SCENE = Object.freeze({
  mesh: { shape: 'teapot', fit: true },
  transform: { scale: [1, 1, 1], rotate: [0, 0, 0], translate: [0, 0, -1] },
  camera: {
    eye: [0, 0.35, 1.5],
    at: [0, 0, -1],
    up: [0, 1, 0],
    projection: { type: 'perspective', fovy: 45, near: 0.1, far: 100 },
  },
  material: { ka: [0.5, 0.5, 0.5], kd: [0.5, 0.5, 0.5], ks: [1, 1, 1], alpha: 10, specular: 'phong' },
  lights: [
    { type: 'point', position: [0, 0, 0.6], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [0, 0, 1] },
  ],
  shading: 'phong',
  background: [0, 0, 0],
});

// Defaults for absent keys (docs/scene-format.md). They describe a scene of their own, a unit
// sphere at the origin seen from z = 3 under one white light, so `{}` is a valid scene.
const DEFAULT_MESH = { shape: 'sphere' };
const DEFAULT_LIGHTS = [
  { type: 'point', position: [2, 2, 3], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0, 0] },
];
const IDENTITY_TRANSFORM = { scale: [1, 1, 1], rotate: [0, 0, 0], translate: [0, 0, 0] };
const DEFAULT_CAMERA = { eye: [0, 0, 3], at: [0, 0, 0], up: [0, 1, 0] };
const DEFAULT_PERSPECTIVE = { type: 'perspective', fovy: 45, near: 0.1, far: 100 };
const DEFAULT_ORTHO = { type: 'orthographic', left: -1, right: 1, bottom: -1, top: 1, near: 0.1, far: 100 };
const DEFAULT_MATERIAL = DEFAULT_SCENE.material;

function describe(v) {
  if (v === undefined) return 'nothing';
  if (typeof v === 'string') return JSON.stringify(v.length > 40 ? `${v.slice(0, 40)}...` : v);
  if (Array.isArray(v)) return `an array of ${v.length}`;
  if (v === null) return 'null';
  return typeof v === 'number' ? String(v) : typeof v;
}

// The allowed key a typo most likely meant: the same but for case, else the nearest by edit
// distance (insertions, deletions, substitutions, case-blind) within a third of its length.
function closest(key, allowed) {
  const k = key.toLowerCase();
  const same = allowed.find((a) => a.toLowerCase() === k);
  if (same) return same;
  if (k.length > 64) return null;
  let best = null, bestD = Infinity;
  for (const a of allowed) {
    const d = editDistance(k, a.toLowerCase());
    if (d < bestD && d <= Math.max(1, Math.floor(a.length / 3))) { best = a; bestD = d; }
  }
  return best;
}

function editDistance(a, b) {
  let prev = Array.from({ length: b.length + 1 }, (_, j) => j);
  for (let i = 1; i <= a.length; i++) {
    const row = [i];
    for (let j = 1; j <= b.length; j++) row[j] = Math.min(prev[j] + 1, row[j - 1] + 1, prev[j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1));
    prev = row;
  }
  return prev[b.length];
}

// A small checker bound to one source name, so every error says where it came from.
function checker(source) {
  const fail = (field, message) => { throw new SceneError(message, { field, source }); };
  const object = (v, field) => {
    if (v === null || typeof v !== 'object' || Array.isArray(v)) fail(field, `expected an object, got ${describe(v)}`);
    return v;
  };
  const keys = (v, field, allowed) => {
    for (const key of Object.keys(v)) {
      if (!allowed.includes(key)) {
        const hint = closest(key, allowed);
        fail(field ? `${field}.${key}` : key, `unknown key${hint ? ` (did you mean "${hint}"?)` : ''}; allowed: ${allowed.join(', ')}`);
      }
    }
  };
  const number = (v, field, { min = -Infinity, max = Infinity, exclusiveMin = false, integer = false } = {}) => {
    if (typeof v !== 'number' || !Number.isFinite(v)) fail(field, `expected a finite number, got ${describe(v)}`);
    if (integer && !Number.isInteger(v)) fail(field, `expected an integer, got ${v}`);
    if (exclusiveMin ? !(v > min) : v < min) fail(field, `must be ${exclusiveMin ? '>' : '>='} ${min}, got ${v}`);
    if (v > max) fail(field, `must be <= ${max}, got ${v}`);
    return v;
  };
  const vec3 = (v, field, opts) => {
    if (!Array.isArray(v) || v.length !== 3) fail(field, `expected an array of 3 numbers, got ${describe(v)}`);
    return v.map((x, k) => number(x, `${field}[${k}]`, opts));
  };
  const oneOf = (v, field, allowed) => {
    if (!allowed.includes(v)) fail(field, `expected one of ${allowed.map((a) => `"${a}"`).join(', ')}, got ${describe(v)}`);
    return v;
  };
  const boolean = (v, field) => {
    if (typeof v !== 'boolean') fail(field, `expected true or false, got ${describe(v)}`);
    return v;
  };
  return { fail, object, keys, number, vec3, oneOf, boolean };
}

function readMesh(c, mesh) {
  let m = mesh;
  if (m === undefined) m = DEFAULT_MESH;
  c.object(m, 'mesh');
  if ('obj' in m) {
    c.keys(m, 'mesh', ['obj', 'text', 'fit', 'winding']);
    if (typeof m.obj !== 'string' || m.obj.trim() === '') c.fail('mesh.obj', `expected a path to an OBJ file, got ${describe(m.obj)}`);
    const out = {
      obj: m.obj,
      fit: readFit(c, m.fit, true),
      // "auto": a closed mesh wound clockwise (negative signed volume) is flipped, with a warning.
      winding: m.winding === undefined ? 'auto' : c.oneOf(m.winding, 'mesh.winding', WINDINGS),
    };
    // The file's text, carried in the scene (a mesh the user opened travels with the scene
    // saved from it); `obj` is then its name only. The OBJ reader checks what it says.
    if (m.text !== undefined) {
      if (typeof m.text !== 'string') c.fail('mesh.text', `expected the OBJ file's text (a string), got ${describe(m.text)}`);
      if (m.text.length > OBJ_SIZE_LIMIT) c.fail('mesh.text', `at most ${OBJ_SIZE_LIMIT / 1048576} MB of OBJ text (the largest OBJ file the lab reads), got ${(m.text.length / 1048576).toFixed(1)} MB`);
      if (!/\S/.test(m.text)) c.fail('mesh.text', 'expected the OBJ file\'s text (v and f lines), got an empty string');
      out.text = m.text;
    }
    return out;
  }
  if (!('shape' in m)) c.fail('mesh', `expected "shape" (one of ${SHAPES.join(', ')}) or "obj" (a path)`);
  const shape = c.oneOf(m.shape, 'mesh.shape', SHAPES);
  if (shape === 'sphere') {
    c.keys(m, 'mesh', ['shape', 'segments', 'rings', 'radius', 'fit']);
    return {
      shape,
      segments: m.segments === undefined ? 32 : c.number(m.segments, 'mesh.segments', { min: 3, max: 4096, integer: true }),
      rings: m.rings === undefined ? 16 : c.number(m.rings, 'mesh.rings', { min: 2, max: 4096, integer: true }),
      radius: m.radius === undefined ? 1 : c.number(m.radius, 'mesh.radius', { min: 0, exclusiveMin: true }),
      fit: readFit(c, m.fit, false),
    };
  }
  if (shape === 'torus') {
    c.keys(m, 'mesh', ['shape', 'radius', 'tube', 'segments', 'sides', 'fit']);
    const out = {
      shape,
      radius: m.radius === undefined ? 1 : c.number(m.radius, 'mesh.radius', { min: 0, exclusiveMin: true }),
      tube: m.tube === undefined ? 0.25 : c.number(m.tube, 'mesh.tube', { min: 0, exclusiveMin: true }),
      segments: m.segments === undefined ? 48 : c.number(m.segments, 'mesh.segments', { min: 3, max: 4096, integer: true }),
      sides: m.sides === undefined ? 24 : c.number(m.sides, 'mesh.sides', { min: 3, max: 4096, integer: true }),
      fit: readFit(c, m.fit, false),
    };
    if (!(out.tube < out.radius)) c.fail('mesh.tube', `must be less than the radius (${out.radius}): a self-intersecting torus has no well-defined normals`);
    return out;
  }
  if (shape === 'ellipsoid') {
    c.keys(m, 'mesh', ['shape', 'radii', 'segments', 'rings', 'fit']);
    return {
      shape,
      radii: m.radii === undefined ? [...ELLIPSOID_RADII] : c.vec3(m.radii, 'mesh.radii', { min: 0, exclusiveMin: true }),
      segments: m.segments === undefined ? 32 : c.number(m.segments, 'mesh.segments', { min: 3, max: 4096, integer: true }),
      rings: m.rings === undefined ? 16 : c.number(m.rings, 'mesh.rings', { min: 2, max: 4096, integer: true }),
      fit: readFit(c, m.fit, false),
    };
  }
  if (shape === 'tetrasphere') {
    c.keys(m, 'mesh', ['shape', 'subdivisions', 'fit']);
    return {
      shape,
      subdivisions: m.subdivisions === undefined ? 3 : c.number(m.subdivisions, 'mesh.subdivisions', { min: 0, max: TETRASPHERE_MAX_SUBDIVISIONS, integer: true }),
      fit: readFit(c, m.fit, false),
    };
  }
  if (shape === 'teapot') {
    // Without a tessellation: the npm package's 992-triangle teapot; with one: Newell's patches.
    c.keys(m, 'mesh', ['shape', 'tessellation', 'fit']);
    const out = { shape, fit: readFit(c, m.fit, true) };
    if (m.tessellation !== undefined) out.tessellation = c.number(m.tessellation, 'mesh.tessellation', { min: 1, max: 64, integer: true });
    return out;
  }
  c.keys(m, 'mesh', ['shape', 'fit']);
  return { shape, fit: readFit(c, m.fit, MODEL_SHAPES.has(shape)) };
}

function readFit(c, v, dflt) {
  return v === undefined ? dflt : c.boolean(v, 'mesh.fit');
}

// The normals' defaults depend on the mesh. An OBJ file: its own `vn` when every face vertex
// has one, else what a modelling tool does with a file without normals (Blender's "smooth by
// angle": faces more than 30 degrees apart keep a hard edge, vertex normals weighted by the
// corner angle). A built-in shape: the lecture's plain average, no creases (the cube is the
// lesson in what that does to hard edges).
export const OBJ_NORMALS = Object.freeze({ source: 'file', weighting: 'angle', creaseAngle: 30 });
export const SHAPE_NORMALS = Object.freeze({ source: 'computed', weighting: 'unweighted', creaseAngle: null });

function readNormals(c, n, mesh) {
  const dflt = mesh.obj !== undefined ? OBJ_NORMALS : SHAPE_NORMALS;
  if (n === undefined) return { ...dflt };
  c.object(n, 'normals');
  c.keys(n, 'normals', ['source', 'weighting', 'creaseAngle']);
  const source = n.source === undefined ? dflt.source : c.oneOf(n.source, 'normals.source', NORMAL_SOURCES);
  if (source === 'file' && mesh.obj === undefined) c.fail('normals.source', `"file" needs an OBJ file (mesh.obj); the built-in ${mesh.shape} has no file normals: use "computed"${analyticNormal(mesh) ? ' or "analytic"' : ''}`);
  if (source === 'analytic' && (mesh.obj !== undefined || !analyticNormal(mesh))) {
    c.fail('normals.source', `"analytic" needs a shape with a closed-form normal (sphere, torus, ellipsoid, tetrasphere), not ${mesh.obj !== undefined ? 'an OBJ file' : `the ${mesh.shape}`}: use "computed"${mesh.obj !== undefined ? ' or "file"' : ''}`);
  }
  return {
    source,
    weighting: n.weighting === undefined ? dflt.weighting : c.oneOf(n.weighting, 'normals.weighting', WEIGHTINGS),
    // Faces meeting at more than creaseAngle degrees keep separate vertices (a hard edge); null: none.
    creaseAngle: n.creaseAngle === undefined ? dflt.creaseAngle : n.creaseAngle === null ? null : c.number(n.creaseAngle, 'normals.creaseAngle', { min: 0, max: 180 }),
  };
}

function readTransform(c, t) {
  if (t === undefined) return structuredClone(IDENTITY_TRANSFORM);
  c.object(t, 'transform');
  c.keys(t, 'transform', ['scale', 'rotate', 'translate']);
  const scale = t.scale === undefined ? [1, 1, 1] : c.vec3(t.scale, 'transform.scale');
  scale.forEach((s, k) => { if (s === 0) c.fail(`transform.scale[${k}]`, 'a zero scale flattens the mesh and leaves no normal matrix (M^-T does not exist)'); });
  return {
    scale,
    rotate: t.rotate === undefined ? [0, 0, 0] : c.vec3(t.rotate, 'transform.rotate'),
    translate: t.translate === undefined ? [0, 0, 0] : c.vec3(t.translate, 'transform.translate'),
  };
}

function readProjection(c, p) {
  if (p === undefined) return { ...DEFAULT_PERSPECTIVE };
  const f = 'camera.projection';
  c.object(p, f);
  const type = p.type === undefined ? 'perspective' : c.oneOf(p.type, `${f}.type`, ['perspective', 'orthographic']);
  let out;
  if (type === 'perspective') {
    c.keys(p, f, ['type', 'fovy', 'near', 'far']);
    out = { type, fovy: p.fovy === undefined ? DEFAULT_PERSPECTIVE.fovy : c.number(p.fovy, `${f}.fovy`, { min: 0, exclusiveMin: true, max: 179 }) };
  } else {
    c.keys(p, f, ['type', 'left', 'right', 'bottom', 'top', 'near', 'far']);
    out = { type };
    for (const k of ['left', 'right', 'bottom', 'top']) out[k] = p[k] === undefined ? DEFAULT_ORTHO[k] : c.number(p[k], `${f}.${k}`);
    if (!(out.right > out.left)) c.fail(`${f}.right`, `must be greater than left (${out.left}), got ${out.right}`);
    if (!(out.top > out.bottom)) c.fail(`${f}.top`, `must be greater than bottom (${out.bottom}), got ${out.top}`);
  }
  const dflt = type === 'perspective' ? DEFAULT_PERSPECTIVE : DEFAULT_ORTHO;
  out.near = p.near === undefined ? dflt.near : c.number(p.near, `${f}.near`, type === 'perspective' ? { min: 0, exclusiveMin: true } : {});
  out.far = p.far === undefined ? dflt.far : c.number(p.far, `${f}.far`);
  if (!(out.far > out.near)) c.fail(`${f}.far`, `must be greater than near (${out.near}), got ${out.far}`);
  return out;
}

function readCamera(c, cam) {
  if (cam === undefined) return { ...structuredClone(DEFAULT_CAMERA), projection: { ...DEFAULT_PERSPECTIVE } };
  c.object(cam, 'camera');
  c.keys(cam, 'camera', ['eye', 'at', 'up', 'projection']);
  const eye = cam.eye === undefined ? [...DEFAULT_CAMERA.eye] : c.vec3(cam.eye, 'camera.eye');
  const at = cam.at === undefined ? [...DEFAULT_CAMERA.at] : c.vec3(cam.at, 'camera.at');
  const up = cam.up === undefined ? [...DEFAULT_CAMERA.up] : c.vec3(cam.up, 'camera.up');
  const d = [eye[0] - at[0], eye[1] - at[1], eye[2] - at[2]];
  const dl = Math.hypot(...d);
  if (!(dl > 1e-9 * Math.max(1, Math.hypot(...eye), Math.hypot(...at)))) c.fail('camera.eye', 'eye and at are the same point: there is no view direction');
  const ul = Math.hypot(...up);
  if (ul === 0) c.fail('camera.up', 'up is the zero vector');
  const cx = up[1] * d[2] - up[2] * d[1], cy = up[2] * d[0] - up[0] * d[2], cz = up[0] * d[1] - up[1] * d[0];
  if (!(Math.hypot(cx, cy, cz) > 1e-6 * ul * dl)) c.fail('camera.up', 'up is parallel to the view direction (eye - at): the camera\'s roll is undefined');
  return { eye, at, up, projection: readProjection(c, cam.projection) };
}

function readMaterial(c, m) {
  if (m === undefined) return { ...structuredClone(DEFAULT_MATERIAL), twoSided: false };
  c.object(m, 'material');
  c.keys(m, 'material', ['ka', 'kd', 'ks', 'alpha', 'specular', 'twoSided']);
  const out = {};
  for (const k of ['ka', 'kd', 'ks']) out[k] = m[k] === undefined ? [...DEFAULT_MATERIAL[k]] : c.vec3(m[k], `material.${k}`, { min: 0 });
  out.alpha = m.alpha === undefined ? DEFAULT_MATERIAL.alpha : c.number(m.alpha, 'material.alpha', { min: 0 });
  out.specular = m.specular === undefined ? 'phong' : c.oneOf(m.specular, 'material.specular', SPECULAR_MODELS);
  // Two-sided: a back face is lit as a front face (n turned toward the viewer), for open meshes.
  out.twoSided = m.twoSided === undefined ? false : c.boolean(m.twoSided, 'material.twoSided');
  return out;
}

export const LIGHT_TYPES = Object.freeze(['ambient', 'point', 'spot', 'directional']);
export const SPECULAR_MODELS = Object.freeze(['phong', 'blinn-phong']);
/** Where a light's position and direction are given: the world, or the camera's eye space. */
export const LIGHT_SPACES = Object.freeze(['world', 'eye']);

// What each light type accepts, and its defaults. Positions and directions are in `space`:
// world space (default), or eye space, fixed to the camera (as the textbook's demos and a
// miner's lamp are).
const LIGHT_KEYS = {
  ambient: ['type', 'Ia'],
  point: ['type', 'space', 'position', 'Ia', 'Id', 'Is', 'attenuation'],
  spot: ['type', 'space', 'position', 'direction', 'aim', 'exponent', 'cutoff', 'Ia', 'Id', 'Is', 'attenuation'],
  directional: ['type', 'space', 'direction', 'Id', 'Is'],
};
const LIGHT_DEFAULTS = { Ia: [0, 0, 0], Id: [1, 1, 1], Is: [1, 1, 1], attenuation: [1, 0, 0] };

function readLight(c, l, k) {
  const f = `lights[${k}]`;
  c.object(l, f);
  const type = c.oneOf(l.type, `${f}.type`, LIGHT_TYPES);
  if (type === 'directional' && 'Ia' in l) c.fail(`${f}.Ia`, 'a directional light has no ambient part; add an {"type": "ambient"} light instead');
  c.keys(l, f, LIGHT_KEYS[type]);
  const out = { type };
  if (type === 'ambient') {
    out.Ia = l.Ia === undefined ? [0.1, 0.1, 0.1] : c.vec3(l.Ia, `${f}.Ia`, { min: 0 });
    return out;
  }
  const space = out.space = l.space === undefined ? 'world' : c.oneOf(l.space, `${f}.space`, LIGHT_SPACES);
  if (type === 'point' || type === 'spot') {
    if (l.position === undefined) c.fail(`${f}.position`, `a ${type} light needs a position (${space} space)`);
    out.position = c.vec3(l.position, `${f}.position`);
  }
  if (type === 'spot' && l.aim !== undefined) out.aim = readAim(c, l.aim, f, space);
  if (type === 'spot' || type === 'directional') {
    if (l.direction === undefined && out.aim === undefined) c.fail(`${f}.direction`, `a ${type} light needs a direction (${space} space${type === 'directional' ? ', the way the light travels' : ', the spot\'s axis; or an aim'})`);
    if (l.direction !== undefined) {
      out.direction = c.vec3(l.direction, `${f}.direction`);
      if (Math.hypot(...out.direction) === 0) c.fail(`${f}.direction`, 'the zero vector has no direction');
    } else {
      out.direction = null; // an aimed spot's, filled in by aimLights (here, so the keys keep one order)
    }
  }
  if (type === 'spot') {
    out.exponent = l.exponent === undefined ? 1 : c.number(l.exponent, `${f}.exponent`, { min: 0 });
    out.cutoff = l.cutoff === undefined ? 180 : c.number(l.cutoff, `${f}.cutoff`, { min: 0, max: 180 });
  }
  for (const key of type === 'directional' ? ['Id', 'Is'] : ['Ia', 'Id', 'Is']) {
    out[key] = l[key] === undefined ? [...LIGHT_DEFAULTS[key]] : c.vec3(l[key], `${f}.${key}`, { min: 0 });
  }
  if (type !== 'directional') {
    out.attenuation = l.attenuation === undefined ? [...LIGHT_DEFAULTS.attenuation] : c.vec3(l.attenuation, `${f}.attenuation`, { min: 0 });
    if (out.attenuation.every((x) => x === 0)) c.fail(`${f}.attenuation`, '[0, 0, 0] divides by zero: 1 / (a + b d + c d^2) needs one of a, b, c > 0 ([1, 0, 0] is no falloff)');
  }
  return out;
}

// A spot's aim: the point its axis passes through, kept as the light moves. "center": the
// mesh's centre (where the model transform puts the mesh's origin: the middle of a fitted mesh
// or of a built-in shape); [x, y, z]: a point in world space.
function readAim(c, a, f, space) {
  if (space !== 'world') c.fail(`${f}.aim`, 'only a world-space spot can be aimed: an eye-space one moves with the camera (give its direction)');
  if (a === 'center') return a;
  if (!Array.isArray(a)) c.fail(`${f}.aim`, `expected "center" (the mesh's centre) or a point [x, y, z], got ${describe(a)}`);
  return c.vec3(a, `${f}.aim`);
}

// The spots' axes where they are aimed: direction = the unit vector towards the aim point, and none aimed at its
// own position (it would have no axis).
function aimLights(c, lights, transform) {
  lights.forEach((L, k) => {
    if (L.aim === undefined) return;
    const axis = aimAxis(L, transform);
    if (!axis) c.fail(`lights[${k}].aim`, `the aim point ${JSON.stringify(aimPoint(L, transform))} is the light's own position: the spot has no axis`);
    L.direction = axis;
  });
  return lights;
}

/** The world point a spot `L` is aimed at under the model `transform`, or null when it is not aimed. */
function aimPoint(L, transform) {
  if (L.aim === undefined) return null;
  return L.aim === 'center' ? [...transform.translate] : [...L.aim];
}

/** A spot's unit axis from its aim (towards the aim point), or null: not aimed, or aimed at its own position. */
export function aimAxis(L, transform) {
  const p = aimPoint(L, transform);
  if (!p) return null;
  const d = p.map((x, i) => x - L.position[i]);
  const l = Math.hypot(...d);
  return l > 0 ? d.map((x) => x / l) : null;
}

function readLights(c, lights) {
  if (lights === undefined) return DEFAULT_LIGHTS.map((l, k) => readLight(c, l, k));
  if (!Array.isArray(lights)) c.fail('lights', `expected an array of lights, got ${describe(lights)}`);
  if (lights.length > MAX_LIGHTS) c.fail('lights', `at most ${MAX_LIGHTS} lights are supported, got ${lights.length}`);
  return lights.map((l, k) => readLight(c, l, k));
}

function parseJSON(text, source) {
  try {
    return JSON.parse(text);
  } catch (err) {
    const at = jsonErrorPosition(text);
    // Keep what V8 says went wrong, without its excerpt or offset: the line number says where.
    const reason = err.message.replace(/ (in JSON )?at position \d+[\s\S]*$/, '').replace(/, (\.\.\.)?"[\s\S]*" is not valid JSON$/, '');
    throw new SceneError(`not valid JSON: ${reason}`, { source, line: at ? at.line : null });
  }
}

/**
 * Read and validate a scene: `input` is JSON text or an already-parsed object.
 * Returns a complete scene with every default filled in; never mutates `input`.
 */
export function readScene(input, { source = null } = {}) {
  const raw = typeof input === 'string' ? parseJSON(input, source) : input;
  const c = checker(source);
  c.object(raw, 'scene');
  c.keys(raw, '', SCENE_KEYS);
  // `$schema` tells an editor where docs/scene.schema.json is; the scene does not use it.
  if (raw.$schema !== undefined && typeof raw.$schema !== 'string') c.fail('$schema', `expected the address of the scene schema (a string), got ${describe(raw.$schema)}`);
  const mesh = readMesh(c, raw.mesh);
  const transform = readTransform(c, raw.transform);
  const lights = aimLights(c, readLights(c, raw.lights), transform);
  const scene = {
    ...readDescription(c, raw.description),
    mesh,
    normals: readNormals(c, raw.normals, mesh),
    transform,
    camera: readCamera(c, raw.camera),
    material: readMaterial(c, raw.material),
    lights,
    shading: raw.shading === undefined ? 'phong' : c.oneOf(raw.shading, 'shading', SHADING_MODES),
    background: raw.background === undefined ? [0, 0, 0] : c.vec3(raw.background, 'background', { min: 0, max: 1 }),
    pitfalls: readPitfalls(c, raw.pitfalls),
    gouraud: readGouraud(c, raw.gouraud),
  };
  if (raw.view !== undefined) scene.view = readSceneView(raw.view, { source, lights: lights.length });
  return scene;
}

/** The keys a scene file may have at its top level. */
export const SCENE_KEYS = Object.freeze(['$schema', 'description', 'mesh', 'normals', 'transform', 'camera', 'material', 'lights', 'shading', 'background', 'pitfalls', 'gouraud', 'view']);

// How the app shows the scene, where that changes the picture: the views side by side, the
// difference map, the lights switched off, the markers, the wireframe, the normals drawn. The
// app's link holds the same (with the pitfalls); the CLI draws without the switched-off lights.
export const LAYOUTS = Object.freeze(['single', 'flat | Gouraud', 'Gouraud | Phong', 'flat | Gouraud | Phong', 'Phong | Blinn-Phong (4α)', 'correct | with pitfalls']);
export const DIFFERENCES = Object.freeze(['off', 'mode vs exact reference', 'Gouraud vs Phong', 'flat vs Phong', 'flat vs Gouraud', 'with pitfalls vs without']);
export const WIREFRAMES = Object.freeze(['off', 'edges', 'edges + vertices']);
export const NORMAL_LINES = Object.freeze(['none', 'face', 'vertex', 'both']);
export const SCENE_VIEW_DEFAULTS = Object.freeze({ layout: 'single', difference: 'off', lightsOff: Object.freeze([]), markers: true, wireframe: 'off', normalLines: 'none' });

/**
 * Check a scene's `view` (the scene file's, or a link's less its pitfalls): every key of
 * SCENE_VIEW_DEFAULTS, defaults filled in. `lights`: how many lights the scene has.
 */
export function readSceneView(input, { source = null, lights = MAX_LIGHTS, allowed = Object.keys(SCENE_VIEW_DEFAULTS) } = {}) {
  const fail = (field, message) => { throw new SceneError(message, { field: `view.${field}`, source }); };
  if (input === null || typeof input !== 'object' || Array.isArray(input)) fail('', `expected an object, got ${describe(input)}`);
  for (const key of Object.keys(input)) if (!allowed.includes(key)) fail(key, `unknown key; allowed: ${allowed.join(', ')}`);
  const oneOf = (key, names) => {
    if (input[key] === undefined) return SCENE_VIEW_DEFAULTS[key];
    if (!names.includes(input[key])) fail(key, `expected one of ${names.map((a) => `"${a}"`).join(', ')}, got ${JSON.stringify(input[key])}`);
    return input[key];
  };
  const out = {
    layout: oneOf('layout', LAYOUTS),
    difference: oneOf('difference', DIFFERENCES),
    lightsOff: [],
    markers: input.markers === undefined ? SCENE_VIEW_DEFAULTS.markers : input.markers,
    wireframe: oneOf('wireframe', WIREFRAMES),
    normalLines: oneOf('normalLines', NORMAL_LINES),
  };
  if (typeof out.markers !== 'boolean') fail('markers', 'expected true or false');
  const off = input.lightsOff ?? [];
  if (!Array.isArray(off) || off.some((k) => !Number.isInteger(k) || k < 0 || k >= lights)) fail('lightsOff', lights ? `expected a list of light indices from 0 to ${lights - 1}` : 'the scene has no lights to switch off');
  out.lightsOff = [...new Set(off)].sort((a, b) => a - b);
  return out;
}

/** The scene as drawn headless: without the lights its `view` switches off, and without the view. */
export function litScene(scene) {
  if (!scene.view) return scene;
  const { view, ...rest } = scene;
  return { ...rest, lights: scene.lights.filter((_, k) => !view.lightsOff.includes(k)) };
}

/** The longest `description` accepted: one line for a menu or a caption, not a document. */
const MAX_DESCRIPTION_LENGTH = 300;

// `description`: one line on what the scene shows and how it differs from the lab's defaults
// (the textbook presets say why each switch is set). Kept in the scene when given, for menus
// and captions; it changes nothing that is drawn.
function readDescription(c, d) {
  if (d === undefined) return {};
  if (typeof d !== 'string') c.fail('description', `expected one line of text (a string), got ${describe(d)}`);
  if (d.trim() === '') c.fail('description', 'expected one line of text, got an empty string');
  if (/[\r\n]/.test(d)) c.fail('description', 'expected one line: it contains a line break');
  const length = [...d].length; // code points, as JSON Schema's maxLength counts
  if (length > MAX_DESCRIPTION_LENGTH) c.fail('description', `at most ${MAX_DESCRIPTION_LENGTH} characters (one line), got ${length}`);
  return { description: d };
}

// The lecture's mistakes, drawn on purpose (src/shading/program-features.js PITFALL_NAMES): all off.
function readPitfalls(c, p) {
  const out = {};
  for (const k of PITFALL_NAMES) out[k] = false;
  if (p === undefined) return out;
  c.object(p, 'pitfalls');
  c.keys(p, 'pitfalls', PITFALL_NAMES);
  for (const k of PITFALL_NAMES) if (p[k] !== undefined) out[k] = c.boolean(p[k], `pitfalls.${k}`);
  return out;
}

// Gouraud shading's vertex colour: clamped to [0, 1] at each vertex before it is interpolated
// (the lab's default), or interpolated as computed and clamped per fragment (the textbook's
// demos, whose vertex shaders write the sum to a varying unclamped).
function readGouraud(c, g) {
  if (g === undefined) return { clampVertexColor: true };
  c.object(g, 'gouraud');
  c.keys(g, 'gouraud', ['clampVertexColor']);
  return { clampVertexColor: g.clampVertexColor === undefined ? true : c.boolean(g.clampVertexColor, 'gouraud.clampVertexColor') };
}

/** The default scene, as readScene returns it (a fresh copy each call). */
export function defaultScene() {
  return readScene(DEFAULT_SCENE);
}
