// The text under the picture, derived from the state: one caption per pane (the formula drawn
// there), the mesh's counts and the frame time, why the picture is black when it is, and the
// difference map's legend (a colour bar with its numbers) or its progress. None of it lies over
// the picture.
import { panes as panesOf, darkness, glare } from './state.js';
import { vec3 } from 'gl-matrix';
import { modelOf } from './engine.js';
import { WIREFRAME_LIMIT } from './overlay2d.js';
import { count } from './words.js';

const $ = (id) => document.getElementById(id);

// What the exact reference is, for the map against it (src/reference/reference.js).
const EXACT = 'The exact reference is the same equation evaluated at every pixel on the true surface — ray-cast where the mesh is an analytic shape (sphere, ellipsoid, torus), else the mesh rasterized in float64 — with nothing interpolated but the position and the normal: the picture the shading modes approximate.';

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

/**
 * What the captions say: one { name, label, short, formula } per pane, or one for the difference
 * map (`what`: what its pixels measure, '…' while it is computed).
 */
export function captionList(state, what) {
  const { view } = state;
  if (view.difference === 'off') return panesOf(state).map((p) => ({ name: `${p.caption.name}:`, label: p.caption.name, short: p.caption.short, formula: p.caption.formula }));
  const exact = view.difference === 'mode vs exact reference';
  return [{
    name: 'Difference map:',
    label: `Difference map: ${view.difference}`,
    short: `${what} per pixel, the largest of |ΔR|, |ΔG|, |ΔB|${exact ? ' (exact: the lecture\'s equation on the true surface)' : ''}`,
    formula: `${view.difference} — ${what} per pixel, the largest of |ΔR|, |ΔG|, |ΔB| in 1/255 steps (${view.layout === 'single' ? '' : `the ${view.layout} layout returns when the map is off; `}d switches it off)` +
      (exact ? `. ${EXACT}` : ''),
  }];
}

// The difference map's legend: its numbers, the colour bar's ticks, its progress.
function legend(state, difference) {
  const on = state.view.difference !== 'off';
  const L = $('heat-legend');
  L.hidden = !on;
  if (!on) return;
  const heat = difference.heat;
  const text = $('heat-text');
  if (difference.error) text.textContent = difference.error;
  else if (!heat) text.textContent = 'Computing the difference map…';
  else text.textContent = `${heat.what}: max ${heat.max}/255, mean ${heat.mean.toFixed(2)}/255, ${count(heat.differing, 'pixel differs', 'pixels differ')}${difference.pending ? ' (updating…)' : ''}`;
  const s = heat?.scale ?? 1;
  const ticks = $('heat-ticks');
  const values = [0, s / 3, (2 * s) / 3, s].map((v) => `${Number(v.toFixed(v < 10 ? 1 : 0))}`);
  if (ticks.dataset.scale !== String(s)) {
    ticks.dataset.scale = String(s);
    ticks.replaceChildren(...values.map((v, k) => el('span', '', k === 3 ? `${v}/255` : v)));
  }
  $('heat-progress').hidden = !difference.pending;
}

export function createCaptionsView() {
  const box = $('captions');
  let shown = '';
  // The mesh's vertices in world space, for the glare note (made again when the mesh or its transform changes).
  let world = { mesh: null, transform: null, positions: null };
  function worldPositions(mesh, transform) {
    const key = JSON.stringify(transform);
    if (world.mesh !== mesh || world.transform !== key) {
      const M = modelOf(transform), P = mesh.positions, out = new Float32Array(P.length), v = [0, 0, 0];
      for (let i = 0; i < P.length; i += 3) {
        vec3.transformMat4(v, [P[i], P[i + 1], P[i + 2]], M);
        out[i] = v[0]; out[i + 1] = v[1]; out[i + 2] = v[2];
      }
      world = { mesh, transform: key, positions: out };
    }
    return world.positions;
  }

  // Under each pane its caption's short line, in a band of fixed height (a pitfall switched on
  // must not move the picture); the whole formula of every pane in the panel's "What each pane
  // draws", opened by a click on a caption or the Formulas button.
  const formulas = $('formulas-list');
  const labels = $('pane-labels');
  function paneCaptions(state, difference) {
    const list = captionList(state, difference.heat?.what ?? '…');
    const key = JSON.stringify(list);
    if (key === shown) return;
    shown = key;
    // The first caption keeps its ids (#mode-name, #formula): the single view's caption.
    const nodes = list.map((c, k) => {
      const d = k === 0 && box.firstElementChild ? box.firstElementChild : el('div', 'pane-caption');
      d.tabIndex = 0;
      d.setAttribute('role', 'button');
      d.setAttribute('aria-controls', 'formulas');
      d.title = `${c.name} ${c.formula}`;
      let name = d.querySelector('.pane-name'), formula = d.querySelector('.pane-formula');
      if (!name) { d.replaceChildren(); name = el('strong', 'pane-name'); formula = el('span', 'pane-formula'); d.append(name, ' ', formula); }
      if (k === 0) { name.id = 'mode-name'; formula.id = 'formula'; }
      name.textContent = c.name;
      formula.textContent = c.short;
      return d;
    });
    box.replaceChildren(...nodes);
    box.dataset.panes = String(list.length);
    // Picture only: the same names over the panes, for a projector (style.css shows them then).
    labels.replaceChildren(...list.map((c) => {
      const slot = el('div', 'pane-label-slot');
      slot.append(el('span', 'pane-label', c.label));
      return slot;
    }));
    formulas.replaceChildren(...list.map((c) => {
      const p = el('p', 'formula-entry');
      p.append(el('strong', '', c.name), ' ', el('span', 'pane-formula', c.formula));
      return p;
    }));
  }

  return {
    update(state, { difference, frame, meshes, wireframeDrawn }) {
      paneCaptions(state, difference);
      legend(state, difference);
      const mesh = meshes.current;
      let dark = darkness(state.scene, state.view);
      const g = !dark && mesh ? glare(state.scene, state.view, worldPositions(mesh, state.scene.transform)) : null;
      if (g) dark = `Light ${g.k + 1} is only ${g.distance.toFixed(2)} from the surface: its falloff 1/(a + b·d + c·d²) is ${g.factor.toFixed(1)} there, so the colour clips at white. Move it away (Lights → p0) or lower its falloff.`;
      $('darkness').hidden = !dark;
      $('darkness').textContent = dark ?? '';
      if (mesh) {
        const wf = state.view.wireframe !== 'off' && !wireframeDrawn && state.view.difference === 'off' ? ` · wireframe not drawn: over ${WIREFRAME_LIMIT} triangles` : '';
        const counts = `${count(mesh.triangleCount, 'triangle')}, ${count(mesh.vertexCount, 'vertex', 'vertices')}${mesh.notes.length ? ` (${mesh.notes.join('; ')})` : ''}${wf}`;
        const ms = `frame ${(frame?.ms ?? 0).toFixed(1)} ms`;
        if ($('stats-mesh').textContent !== counts) $('stats-mesh').textContent = counts;
        $('stats-frame').textContent = ms;
        $('stats').title = `${counts} · ${ms}`;
      }
    },
  };
}
