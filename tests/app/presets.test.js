// The scenes menu (src/app/presets.js): each preset is a scene file the reader accepts and a view
// a link could hold, and it shows what its sentence says. The lighting here is the lecture's
// formula written out in the test (not src/shading/lighting.js):
//   diffuse max(i·n, 0), specular max(r·v, 0)^α (Phong) or max(n·h, 0)^α (Blinn-Phong),
//   r = 2(i·n)n − i, h = (i + v)/|i + v|, zero where i·n ≤ 0.
import { describe, it, expect } from 'vitest';
import { mat4, vec3 } from 'gl-matrix';
import { PRESETS, presetById, PITFALL_PRESETS, PITFALL_EXPLANATIONS, PITFALL_LABELS } from '../../src/app/presets.js';
import { readView } from '../../src/app/url-state.js';
import { LINK_VIEW_KEYS, VIEW_DEFAULTS, panes } from '../../src/app/state.js';
import { readScene } from '../../src/scene/scene.js';
import { PITFALL_NAMES } from '../../src/shading/program-features.js';
import { loadMesh } from '../../src/mesh/load.js';
import { sphere } from '../../src/mesh/sphere.js';

const unit = (a) => { const l = Math.hypot(...a); return a.map((x) => x / l); };
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub = (a, b) => a.map((x, k) => x - b[k]);
const rad = (d) => (d * Math.PI) / 180;
const deg = (r) => (r * 180) / Math.PI;

/** The specular factor at point p with unit normal n (the lecture's, guarded). */
function specular(p, n, light, eye, alpha, model = 'phong') {
  const i = unit(sub(light, p)), v = unit(sub(eye, p));
  const c = dot(i, n);
  if (c <= 0) return 0;
  const cos = model === 'phong' ? dot(n.map((x, k) => 2 * c * x - i[k]), v) : dot(n, unit(i.map((x, k) => x + v[k])));
  return Math.max(cos, 0) ** alpha;
}

/** Unit-sphere points on a dense latitude-longitude grid, with their area weights. */
function* sphereSamples(N = 300) {
  for (let a = 0; a < N; a++) {
    const th = (Math.PI * (a + 0.5)) / N;
    for (let b = 0; b < 2 * N; b++) {
      const ph = (Math.PI * b) / N;
      yield { n: [Math.sin(th) * Math.sin(ph), Math.cos(th), Math.sin(th) * Math.cos(ph)], w: Math.sin(th) };
    }
  }
}

const read = (p) => readScene(p.scene, { source: p.name });
// The preset's view as a link writes it (pitfalls as a list of names).
const asLink = (view) => ({ ...view, ...(view.pitfalls ? { pitfalls: PITFALL_NAMES.filter((k) => view.pitfalls[k]) } : {}) });

describe('every preset', () => {
  it('is a scene the reader accepts and a view a link may hold, with a unique id', () => {
    expect(new Set(PRESETS.map((p) => p.id)).size).toBe(PRESETS.length);
    for (const p of PRESETS) {
      expect(() => read(p), p.id).not.toThrow();
      for (const key of Object.keys(p.view)) expect(LINK_VIEW_KEYS, `${p.id}: view.${key}`).toContain(key);
      const scene = read(p);
      expect(() => readView(asLink(p.view), { lights: scene.lights.length }), p.id).not.toThrow();
      expect(presetById(p.id)).toBe(p);
      expect(p.teaches.length).toBeGreaterThan(20);
    }
    expect(presetById('nope')).toBe(null);
  });

  it('says the α its scene has, and names the layout\'s modes it relies on', () => {
    for (const p of PRESETS) {
      const scene = read(p);
      for (const m of p.teaches.matchAll(/α = (\d+(?:\.\d+)?)/g)) expect(Number(m[1]), p.id).toBe(scene.material.alpha);
      const modes = panes({ scene, view: { ...VIEW_DEFAULTS, ...p.view, pitfalls: { ...VIEW_DEFAULTS.pitfalls, ...p.view.pitfalls } } }).map((q) => q.mode);
      if (/Gouraud/.test(p.teaches) && /Phong lights|Phong draws/.test(p.teaches)) expect(modes, p.id).toEqual(['gouraud', 'phong']);
    }
  });
});

describe("the lecture's teapot", () => {
  it('is the lecture\'s lab: one point light at (0, 0, 0.6) with 1/d², ka = kd = .5, ks = 1, Ia = .1, Id = Is = .8, α = 10', () => {
    const p = presetById('teapot');
    const s = read(p);
    expect(s.mesh.shape).toBe('teapot');
    expect(s.material).toMatchObject({ ka: [0.5, 0.5, 0.5], kd: [0.5, 0.5, 0.5], ks: [1, 1, 1], alpha: 10, specular: 'phong' });
    expect(s.lights).toHaveLength(1);
    expect(s.lights[0]).toMatchObject({ type: 'point', position: [0, 0, 0.6], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [0, 0, 1] });
    expect(p.view.layout).toBe('single');
  });

  it('has the light between the camera and the teapot, as far in front of it as the sentence says', async () => {
    const p = presetById('teapot');
    const s = read(p);
    const mesh = await loadMesh(s.mesh);
    const M = mat4.fromTranslation([], s.transform.translate);
    expect(s.transform.scale).toEqual([1, 1, 1]);
    expect(s.transform.rotate).toEqual([0, 0, 0]);
    const L = s.lights[0].position;
    let nearest = Infinity, front = -Infinity;
    for (let i = 0; i < mesh.positions.length; i += 3) {
      const q = vec3.transformMat4([], [mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]], M);
      nearest = Math.min(nearest, Math.hypot(...sub(L, q)));
      front = Math.max(front, q[2]);
    }
    expect(L[2]).toBeGreaterThan(front); // in front of every vertex
    expect(L[2]).toBeLessThan(s.camera.eye[2]); // and behind the camera's eye
    // 1/d² close to 1 on the teapot's front, as in the lecture's picture.
    expect(nearest).toBeGreaterThan(0.8);
    expect(nearest).toBeLessThan(1.2);
    // What the sentence claims for the distance ("0.6 in front", "one unit in front") holds.
    const said = p.teaches.match(/(\d+(?:\.\d+)?|one|half a) (?:units? )?in front/);
    if (said) {
      const d = { one: 1, 'half a': 0.5 }[said[1]] ?? Number(said[1]);
      expect(Math.abs(d - nearest) / nearest, `"${said[0]}": the light is ${nearest.toFixed(3)} from the teapot`).toBeLessThan(0.15);
    }
  });
});

describe('lost highlight', () => {
  const p = presetById('lost-highlight');
  const s = read(p);

  it('is a 16 × 8 sphere, α = 32, one light at (1, 1, 2) without falloff, Gouraud beside Phong with the vertices shown', () => {
    expect(s.mesh).toMatchObject({ shape: 'sphere', segments: 16, rings: 8 });
    expect(s.material.alpha).toBe(32);
    expect(s.material.specular).toBe('phong');
    expect(Math.max(...s.material.ks)).toBeGreaterThan(0);
    expect(s.lights.filter((L) => L.type !== 'ambient')).toHaveLength(1);
    expect(s.lights[0]).toMatchObject({ type: 'point', position: [1, 1, 2], attenuation: [1, 0, 0] });
    expect(s.transform).toEqual({ scale: [1, 1, 1], rotate: [0, 0, 0], translate: [0, 0, 0] });
    expect(p.view).toMatchObject({ layout: 'Gouraud | Phong', wireframe: 'edges + vertices' });
  });

  it('puts the highlight between the vertices: no vertex gets a twentieth of its peak', () => {
    const mesh = sphere({ segments: 16, rings: 8 });
    const L = s.lights[0].position, E = s.camera.eye;
    let atVertices = 0;
    for (let i = 0; i < mesh.positions.length; i += 3) {
      const q = [mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]];
      atVertices = Math.max(atVertices, specular(q, unit(q), L, E, 32));
    }
    let peak = 0;
    for (const { n } of sphereSamples(200)) peak = Math.max(peak, specular(n, n, L, E, 32));
    expect(peak).toBeGreaterThan(0.95);
    expect(atVertices).toBeLessThan(peak / 20);
  });
});

describe('M vs M^-T', () => {
  it('squashes the sphere to 0.4 of its height, where normals by M lean far from those by M^-T', () => {
    const p = presetById('normal-matrix');
    const s = read(p);
    const [sx, sy, sz] = s.transform.scale;
    expect(sy).toBe(0.4); // 0.4 of its height
    expect(sx).toBeGreaterThan(sy);
    expect(sz).toBe(sx);
    // A normal n of the unit sphere: the true normal of the squashed one is M^-T n, M n leans away.
    let worst = 0;
    for (const { n } of sphereSamples(60)) {
      const good = unit([n[0] / sx, n[1] / sy, n[2] / sz]), bad = unit([n[0] * sx, n[1] * sy, n[2] * sz]);
      worst = Math.max(worst, deg(Math.acos(Math.min(1, dot(good, bad)))));
    }
    expect(worst).toBeGreaterThan(45);
    expect(p.view).toMatchObject({ layout: 'correct | with pitfalls', pitfalls: { modelMatrixNormals: true } });
    expect(PITFALL_NAMES.filter((k) => p.view.pitfalls[k])).toEqual(['modelMatrixNormals']);
  });
});

describe('a spot light', () => {
  it('aims at the sphere with a cone narrower than the sphere, so the cone\'s edge lies on it', () => {
    const p = presetById('spot');
    const s = read(p);
    const spot = s.lights.find((L) => L.type === 'spot');
    expect(spot.cutoff).toBe(14);
    expect(spot.exponent).toBeGreaterThan(0);
    const toCentre = unit(sub([0, 0, 0], spot.position));
    expect(dot(unit(spot.direction), toCentre)).toBeCloseTo(1, 12);
    // The sphere seen from the light spans asin(r / D); the cone is narrower.
    const D = Math.hypot(...spot.position);
    expect(rad(spot.cutoff)).toBeLessThan(Math.asin(1 / D));
    // The edge's rays, all round the cone, hit the sphere, most of them where the camera sees it.
    const u = unit(vec3.cross([], toCentre, [1, 0, 0])), w = vec3.cross([], toCentre, u);
    let seen = 0;
    for (let k = 0; k < 16; k++) {
      const a = (2 * Math.PI * k) / 16, tc = Math.tan(rad(spot.cutoff));
      const edge = unit(toCentre.map((x, j) => x + tc * (Math.cos(a) * u[j] + Math.sin(a) * w[j])));
      const b = dot(edge, spot.position), c = dot(spot.position, spot.position) - 1;
      expect(b * b - c, `edge ray ${k}`).toBeGreaterThan(0);
      const t = -b - Math.sqrt(b * b - c);
      const hit = spot.position.map((x, j) => x + t * edge[j]);
      if (dot(hit, unit(sub(s.camera.eye, hit))) > 0) seen++;
    }
    expect(seen).toBeGreaterThanOrEqual(12);
    expect(p.view.layout).toBe('Gouraud | Phong');
  });
});

describe('Phong vs Blinn-Phong', () => {
  it('draws highlights of about the same size with 4α, and Blinn-Phong\'s much larger with α', () => {
    const p = presetById('blinn-phong');
    const s = read(p);
    expect(s.material.specular).toBe('phong');
    expect(p.view.layout).toBe('Phong | Blinn-Phong (4α)');
    const [a, b] = panes({ scene: s, view: { ...VIEW_DEFAULTS, ...p.view } });
    expect([a.scene.material.specular, a.scene.material.alpha]).toEqual(['phong', 16]);
    expect([b.scene.material.specular, b.scene.material.alpha]).toEqual(['blinn-phong', 64]);
    const L = s.lights[0].position, E = s.camera.eye;
    // The area of the visible sphere where the specular factor is over 1/2.
    const size = (alpha, model) => {
      let area = 0;
      for (const { n, w } of sphereSamples(300)) if (dot(n, unit(sub(E, n))) > 0 && specular(n, n, L, E, alpha, model) > 0.5) area += w;
      return area;
    };
    const phong = size(16, 'phong');
    expect(size(64, 'blinn-phong') / phong).toBeGreaterThan(0.7);
    expect(size(64, 'blinn-phong') / phong).toBeLessThan(1.3);
    expect(size(16, 'blinn-phong') / phong).toBeGreaterThan(2);
  });
});

describe('several lights', () => {
  it('has a point, a directional and a spot light, each of its own colour and with a specular part', () => {
    const s = read(presetById('several-lights'));
    const lit = s.lights.filter((L) => L.type !== 'ambient');
    expect(lit.map((L) => L.type).sort()).toEqual(['directional', 'point', 'spot']);
    const colours = new Set(lit.map((L) => unit(L.Id).map((x) => x.toFixed(2)).join()));
    expect(colours.size).toBe(3);
    for (const L of lit) expect(Math.max(...L.Is), L.type).toBeGreaterThan(0);
    expect(Math.max(...s.material.ks)).toBeGreaterThan(0);
  });
});

describe('light behind the surface', () => {
  it('lights the sphere from behind, so the side the camera sees has i·n < 0 and, unguarded, a highlight', () => {
    const p = presetById('light-behind');
    const s = read(p);
    const L = s.lights[0].position, E = s.camera.eye;
    expect(dot(unit(L), unit(E))).toBeLessThan(0); // light and eye on opposite sides of the centre
    let backSide = 0, falseHighlight = 0;
    for (const { n, w } of sphereSamples(120)) {
      if (dot(n, unit(sub(E, n))) <= 0) continue; // not seen
      const i = unit(sub(L, n)), v = unit(sub(E, n));
      if (dot(i, n) >= 0) continue;
      backSide += w;
      // Without the guard: Blinn-Phong's n·h can be positive where i·n < 0.
      const h = unit(i.map((x, k) => x + v[k]));
      if (Math.max(dot(n, h), 0) ** s.material.alpha > 0.1) falseHighlight += w;
    }
    expect(backSide).toBeGreaterThan(0);
    expect(falseHighlight).toBeGreaterThan(0);
    expect(s.material.specular).toBe('blinn-phong');
    expect(p.view).toMatchObject({ layout: 'correct | with pitfalls', pitfalls: { noMax: true, noSpecularGuard: true } });
  });
});

describe('the pitfalls\' presets, explanations and labels', () => {
  it('cover every pitfall, each with a preset that shows it', () => {
    for (const name of PITFALL_NAMES) {
      expect(PITFALL_EXPLANATIONS[name], name).toBeTruthy();
      expect(PITFALL_LABELS[name], name).toBeTruthy();
      const p = presetById(PITFALL_PRESETS[name]);
      expect(p, name).not.toBe(null);
      const s = read(p);
      const modes = panes({ scene: s, view: { ...VIEW_DEFAULTS, ...p.view, pitfalls: { ...VIEW_DEFAULTS.pitfalls, ...p.view.pitfalls, [name]: true } } }).map((q) => q.mode);
      if (name === 'noRenormalize') expect(modes, name).toContain('phong'); // it changes Phong only
      if (name === 'modelMatrixNormals') expect(new Set(s.transform.scale).size, name).toBeGreaterThan(1); // a non-uniform scale
      if (name === 'noSpecularGuard') expect(Math.max(...s.material.ks), name).toBeGreaterThan(0);
    }
    expect(Object.keys(PITFALL_PRESETS).sort()).toEqual([...PITFALL_NAMES].sort());
  });
});
