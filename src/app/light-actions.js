// Lights added, removed, switched and aimed, each one commit; a new light's place and tint
// (newLight) keeps every marker in view and every highlight apart.
import { MAX_LIGHTS } from '../shading/program-features.js';
import { aimChange } from './state.js';

// Lights added from the panel: saturated hues that tell their highlights and markers apart,
// placed around the view direction.
const TINTS = [[1, 0.55, 0.15], [0.25, 0.55, 1], [0.3, 1, 0.35], [1, 0.3, 0.85], [1, 0.9, 0.2], [0.2, 0.95, 1], [1, 0.25, 0.25], [0.65, 0.4, 1]];

/**
 * How bright a new light is: what the lights already there leave of the picture's range (the
 * sum of their strongest Id), between 0.25 and 0.6 — so the fourth light added to a lit sphere
 * does not wash it out white, and a light added to an empty scene still lights it.
 */
function newLightStrength(scene) {
  const used = scene.lights.filter((L) => L.type !== 'ambient' && L.Id).reduce((s, L) => s + Math.max(...L.Id), 0);
  return Math.min(0.6, Math.max(0.25, 1 - used));
}

/**
 * A new light of `type` for `scene`: in view (three quarters of the way to the edge of the
 * field of view, seen from the eye), between the camera and the mesh, at an angle around the
 * view axis that differs for each light already there, so each marker is seen and each
 * highlight falls in its own place; in its own tint. `wb`: the mesh's world bounding sphere.
 */
export function newLight(type, scene, wb) {
  const k = scene.lights.filter((L) => L.type !== 'ambient').length;
  const strength = newLightStrength(scene);
  const tint = TINTS[k % TINTS.length].map((x) => Number((strength * x).toFixed(3)));
  if (type === 'ambient') return { type, Ia: [0.1, 0.1, 0.1] };
  const cam = scene.camera;
  const unit = (v) => { const l = Math.hypot(...v); return v.map((x) => x / l); };
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const n = unit(cam.eye.map((x, i) => x - cam.at[i])); // towards the eye
  const right = unit(cross(cam.up, n));
  const up = cross(n, right);
  const toCentre = Math.hypot(...cam.eye.map((x, i) => x - wb.center[i]));
  const halfFov = cam.projection.type === 'perspective' ? (cam.projection.fovy * Math.PI) / 360 : 0.35;
  const beta = 0.75 * halfFov;
  const fromEye = Math.max(0.3 * toCentre, toCentre - 1.8 * wb.radius);
  const place = (j) => {
    const angle = ((45 + 90 * j + 22.5 * Math.floor(j / 4)) * Math.PI) / 180;
    const d = [0, 1, 2].map((i) => -n[i] * Math.cos(beta) + Math.sin(beta) * (Math.cos(angle) * right[i] + Math.sin(angle) * up[i]));
    return cam.eye.map((e, i) => e + fromEye * d[i]);
  };
  // The first free place: no light of the scene within half a radius of it. When every place
  // around the view axis is taken (the ring holds about four), the one farthest from the lights
  // there, never one on top of another.
  const nearest = (q) => Math.min(Infinity, ...scene.lights.filter((L) => L.position).map((L) => Math.hypot(...L.position.map((x, i) => x - q[i]))));
  let p = place(k), far = nearest(p);
  for (let j = k + 1; far < 0.5 * wb.radius && j < k + 16; j++) {
    const q = place(j), d = nearest(q);
    if (d > far) { p = q; far = d; }
  }
  const position = p.map((x) => Number(x.toFixed(3)));
  const toMesh = wb.center.map((c, i) => Number((c - position[i]).toFixed(3)));
  if (type === 'directional') return { type, direction: toMesh, Id: tint, Is: tint };
  const base = { position, Ia: [0, 0, 0], Id: tint, Is: tint, attenuation: [1, 0, 0] };
  if (type === 'spot') return { type, position, direction: toMesh, exponent: 8, cutoff: 20, Ia: base.Ia, Id: tint, Is: tint, attenuation: base.attenuation };
  return { type: 'point', ...base };
}

/**
 * The light actions: `boundsFor(scene)` the mesh's world bounding sphere, `probedPoint()` the
 * world point under the probe (or null).
 */
export function lightActions({ store, boundsFor, probedPoint }) {
  return {
    addLight(type) {
      const scene = store.state.scene;
      if (scene.lights.length >= MAX_LIGHTS) return;
      const L = newLight(type, scene, boundsFor(scene));
      store.commit((d) => { d.scene.lights.push(L); d.view.selectedLight = d.scene.lights.length - 1; }, { source: 'add-light' });
    },
    removeLight(k) {
      store.commit((d) => {
        d.scene.lights.splice(k, 1);
        d.view.lightsOff = d.view.lightsOff.filter((j) => j !== k).map((j) => (j > k ? j - 1 : j));
        d.view.selectedLight = Math.min(d.view.selectedLight, Math.max(0, d.scene.lights.length - 1));
      }, { source: 'remove-light' });
    },
    switchLight(k, on) {
      store.commit((d) => {
        const off = new Set(d.view.lightsOff);
        if (on) off.delete(k); else off.add(k);
        d.view.lightsOff = [...off].sort((a, b) => a - b);
      }, { source: `switch-light${k}` });
    },
    /** Aim spot `k` at "center", at the probed point ("probe"), or nowhere (null: its axis stays). */
    aimLight(k, aim) {
      const at = aim === 'probe' ? probedPoint() : aim;
      if (aim === 'probe' && !at) return false;
      store.commit(aimChange(k, at), { source: `panel:light${k}.aim` });
      return true;
    },
  };
}
