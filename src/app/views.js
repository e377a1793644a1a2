// The smaller views of the state: the page's layout classes (panel open, picture only), the
// help, the probe's numbers, the generated GLSL, the falloff plots, and the status line that
// tells a screen reader what changed (a mode, a layout, a pitfall; never a frame).
import { MODE_CAPTIONS, PITFALL_CAPTIONS, clampsVertexColor } from './captions.js';
import { panes as panesOf, drawnScene, anyPitfall } from './state.js';
import { mat4, vec4 } from 'gl-matrix';
import { probePixel, projectionOf } from './engine.js';
import { plotAttenuation, plotSpot, plotNote } from './plots.js';
import { SHORTCUTS } from './shortcuts.js';
import { count } from './words.js';
import { PITFALL_NAMES } from '../shading/program-features.js';

const $ = (id) => document.getElementById(id);
const f3 = (a) => `(${[...a].map((x) => x.toFixed(3)).join(', ')})`;
const sum3 = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];

/** The page's classes, the panel button and the overlays: derived from the view alone. */
export function layoutView(state) {
  const b = document.body.classList;
  b.toggle('panel-open', state.view.panelOpen);
  b.toggle('picture-only', !state.view.chrome);
  const t = $('panel-toggle');
  t.setAttribute('aria-expanded', String(state.view.panelOpen));
  t.textContent = state.view.panelOpen ? 'Hide controls' : 'Controls';
  $('chrome-hint').hidden = state.view.chrome;
  $('help').hidden = !state.view.help;
  $('formulas').hidden = !state.view.formulas;
  const f = String(state.view.formulas);
  $('formulas-toggle').setAttribute('aria-expanded', f);
  $('formulas-toggle').textContent = state.view.formulas ? 'Hide formulas' : 'Formulas';
  for (const c of document.querySelectorAll('#captions .pane-caption')) c.setAttribute('aria-expanded', f);
  overlaysView(state.view);
}

// A text written only when it changes (a <pre> rewritten each commit loses a selection in it).
function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

// The message, the notice, Auto's table and the probe's box: shown as the view says (ui-state.js).
export function overlaysView(view) {
  const { message, notice, autoResult } = view;
  if (message) { setText($('message-title'), message.title); setText($('message-text'), message.text); }
  $('message').hidden = !message;
  if (notice) setText($('notice'), notice);
  $('notice').hidden = !notice;
  if (autoResult !== null) setText($('auto-text'), autoResult);
  $('auto-result').hidden = autoResult === null;
  $('probe').hidden = !view.probe; // its numbers follow with the next frame
}

export function fillHelp() {
  $('help-list').replaceChildren(...SHORTCUTS.map(([key, what]) => {
    const row = document.createElement('div');
    const k = document.createElement('kbd');
    k.textContent = key;
    row.append(k, ` ${what}`);
    return row;
  }));
}

// The three terms of one light, summed over the lights: a vertex's colour split.
function split(terms) {
  return terms.reduce((acc, L) => ({ ambient: sum3(acc.ambient, L.ambient), diffuse: sum3(acc.diffuse, L.diffuse), specular: sum3(acc.specular, L.specular) }), { ambient: [0, 0, 0], diffuse: [0, 0, 0], specular: [0, 0, 0] });
}

/** The probe of the state's probed pixel (or null), computed from the state and the CPU mesh. */
export function probeOf(state, mesh, size) {
  const pr = state.view.probe;
  if (!pr || !mesh || state.view.difference !== 'off') return null;
  const pane = panesOf(state, size)[pr.pane];
  if (!pane) return null;
  const { rect } = pane;
  const px = Math.min(rect.width - 1, Math.floor(pr.u * rect.width));
  const py = Math.min(size.height - 1, Math.floor(pr.v * size.height));
  const result = probePixel(pane.scene, mesh, { width: rect.width, height: size.height, mode: pane.mode, pitfalls: pane.pitfalls }, px, py);
  return { pane, px: rect.x + px, py, result };
}

/**
 * Where the eye-space point `point` lies in pane `k` of the canvas at `size`: the probe { pane,
 * u, v } that reads it, or null when it is outside the pane or behind the eye. The probe keeps
 * its surface point this way when the canvas changes size under it (a tap that opens the
 * controls, a window resized): the camera, hence eye space, is the same, only the pane is not.
 */
export function probeAnchor(state, size, k, point) {
  const pane = panesOf(state, size)[k];
  if (!pane || !point) return null;
  const { rect } = pane;
  const P = projectionOf(pane.scene.camera.projection, rect.width / size.height);
  const [x, y, z] = point;
  const cx = P[0] * x + P[4] * y + P[8] * z + P[12];
  const cy = P[1] * x + P[5] * y + P[9] * z + P[13];
  const cw = P[3] * x + P[7] * y + P[11] * z + P[15];
  if (!(cw > 0)) return null;
  const u = (cx / cw) * 0.5 + 0.5, v = 0.5 - (cy / cw) * 0.5;
  if (!(u >= 0 && u < 1 && v >= 0 && v < 1)) return null;
  return { pane: k, u, v };
}

/**
 * A point on the eye ray through the probe's (u, v), in eye space, or null: what the probe keeps
 * when no surface is under it, so that a tap beside the mesh stays beside it when the canvas
 * changes size (every point of the ray projects to the same pixel under any of the pane's
 * projections, so probeAnchor finds the tapped place; its old (u, v) may lie on the mesh now).
 */
export function probeRayPoint(state, size) {
  const pr = state.view.probe;
  const pane = pr && panesOf(state, size)[pr.pane];
  if (!pane) return null;
  const P = mat4.invert(mat4.create(), projectionOf(pane.scene.camera.projection, pane.rect.width / size.height));
  if (!P) return null;
  const q = vec4.transformMat4(vec4.create(), [pr.u * 2 - 1, 1 - pr.v * 2, 0, 1], P);
  return q[3] ? [q[0] / q[3], q[1] / q[3], q[2] / q[3]] : null;
}

export function probeText(state, probe) {
  const lines = [];
  const r = probe?.result;
  if (!probe) return '';
  if (!r) return `No surface under this pixel (${probe.px}, ${probe.py}). Click or tap the surface.`;
  const { pane } = probe;
  const blinn = pane.scene.material.specular === 'blinn-phong';
  lines.push(`${MODE_CAPTIONS[r.mode].name}, triangle ${r.triangle}, pixel (${probe.px}, ${probe.py}), evaluated at ${f3(r.evaluatedAt)} (eye space: the camera at the origin, looking down −z)`);
  const on = PITFALL_NAMES.filter((p) => pane.pitfalls[p]);
  if (on.length) lines.push(`with ${on.map((p) => PITFALL_CAPTIONS[p].replace('pitfall: ', '')).join('; ')}`);
  if (r.vertexColors) {
    lines.push('Gouraud lit the three vertices of this triangle and blends their colours:');
    const clamps = clampsVertexColor(pane.scene);
    r.vertexColors.forEach((c, k) => {
      const t = split(r.vertexTerms[k]);
      const sum = [0, 1, 2].map((j) => t.ambient[j] + t.diffuse[j] + t.specular[j]);
      const outside = sum.some((x) => x > 1 || x < 0);
      // Said only where it happens: a corner outside [0, 1], clamped there or (the textbook's
      // gouraud.clampVertexColor: false) blended as it is.
      const note = !outside ? '' : clamps ? ` (the sum ${f3(sum)}, clamped to [0, 1] at the vertex)` : ' (outside [0, 1] and not clamped: blended as it is; each pixel is clamped)';
      lines.push(`  vertex ${k + 1}: ${f3(c)} = ambient ${f3(t.ambient)} + diffuse ${f3(t.diffuse)} + specular ${f3(t.specular)}${note}`);
    });
    lines.push(`  blended with weights ${f3(r.barycentric)}.`);
    lines.push('The per-pixel terms below are what Phong would compute at this pixel; Gouraud never computes them here:');
  }
  lines.push(`n = ${f3(r.normal)}   v = ${f3(r.view)}`);
  // The probe sees the drawn lights only; each keeps the number the panel gives it.
  const number = state.scene.lights.map((_, k) => k + 1).filter((_, k) => !state.view.lightsOff.includes(k));
  r.lights.forEach((L, k) => {
    if (L.type === 'ambient') { lines.push(`light ${number[k]} (ambient): ka·Ia = ${f3(L.ambient)}`); return; }
    lines.push(`light ${number[k]} (${L.type}): i = ${f3(L.i)}  cos θ = i·n = ${L.costheta.toFixed(3)}  ${blinn ? `h = ${f3(L.h)}` : `r = ${f3(L.r)}`}  f = ${L.attenuation.toFixed(3)}`);
    lines.push(`    ambient ${f3(L.ambient)}  diffuse ${f3(L.diffuse)}  specular ${f3(L.specular)}`);
  });
  lines.push(`colour = ${f3(r.color)} (×255: ${r.color.map((x) => Math.round(Math.min(1, Math.max(0, x)) * 255)).join(', ')})`);
  return lines.join('\n');
}

// The name of each pane's picture in a PNG's file name, by the kind of pane (state.js).
const PANE_FILE_NAMES = {
  'phong-specular': (mode) => `${mode}-phong-specular`,
  'blinn-specular': (mode) => `${mode}-blinn-phong-specular-4a`,
  correct: (mode) => `${mode}-correct`,
};

/**
 * The PNG's file name for what the canvas shows: its panes' modes in order
 * (shading-lab-gouraud-phong.png for Gouraud | Phong), or the difference map's two sides.
 */
export function pngName(state) {
  const { view, scene } = state;
  const d = view.difference;
  let what;
  if (d === 'mode vs exact reference') what = `difference-${scene.shading}-vs-exact`;
  else if (d === 'with pitfalls vs without') what = `difference-${scene.shading}-with-vs-without-pitfalls`;
  else if (d !== 'off') what = `difference-${d.toLowerCase().replaceAll(' ', '-')}`;
  else {
    what = panesOf(state).map((p) => PANE_FILE_NAMES[p.kind]?.(p.mode)
      ?? (p.kind === 'scene' && view.layout === 'correct | with pitfalls' ? `${p.mode}-with-pitfalls` : p.mode)).join('-');
  }
  return `shading-lab-${what}.png`;
}

export function programView(state, renderer) {
  $('program').hidden = !state.view.glsl;
  if (!state.view.glsl) return;
  const scene = drawnScene(state.scene, state.view);
  let current;
  try {
    current = renderer.programFor(scene.shading, scene, { pitfalls: panesOf(state)[0].pitfalls });
  } catch {
    return; // a shader error: the message says it
  }
  const all = renderer.programs();
  $('program-summary').textContent = `Generated program: ${scene.shading}${anyPitfall(state.view.pitfalls) ? ' with pitfalls' : ''}, ${all.length} program${all.length === 1 ? '' : 's'} compiled so far`;
  $('program-list').replaceChildren(...all.map((p) => {
    const row = document.createElement('div');
    row.textContent = `${p.key === current.key ? '▶ ' : ''}${String(p.key).replace('|', ': ')} — compile ${p.compileMs.toFixed(1)} ms, link ${p.linkMs.toFixed(1)} ms`;
    return row;
  }));
  if ($('glsl-vertex').textContent !== current.source.vertex) $('glsl-vertex').textContent = current.source.vertex;
  if ($('glsl-fragment').textContent !== current.source.fragment) $('glsl-fragment').textContent = current.source.fragment;
}

// The falloff plots of the selected light (they mark the distance to the camera's `at`). The
// section keeps its size whichever light is selected — a light without falloff or cone gets a
// note in that plot's place — so a click on a light's control, which selects it, never moves
// the panel under the pointer. Drawn again only when what they show changes.
let plotted = '';
export function plotsView(state) {
  const { scene, view } = state;
  $('plots').hidden = !view.plots;
  if (!view.plots) { plotted = ''; return; }
  const L = scene.lights[view.selectedLight] ?? scene.lights.find((l) => l.attenuation) ?? null;
  const k = L ? scene.lights.indexOf(L) : -1;
  const key = JSON.stringify([L, k, view.lightsOff.includes(k), scene.camera.at]);
  if (key === plotted) return;
  plotted = key;
  $('plots-title').textContent = L ? `Light ${k + 1} (${L.type})${view.lightsOff.includes(k) ? ', switched off' : ''}` : 'No light';
  const distance = L?.position ? Math.hypot(...L.position.map((x, i) => x - scene.camera.at[i])) : null;
  if (L?.attenuation) plotAttenuation($('plot-attenuation'), L.attenuation, { dMax: Math.max(4, Math.ceil((distance ?? 0) * 1.5)), distance });
  else plotNote($('plot-attenuation'), !L ? 'no light to plot' : L.type === 'directional' ? 'no falloff: a directional light is infinitely far' : 'no falloff: ambient light is the same everywhere');
  if (L?.type === 'spot') plotSpot($('plot-spot'), L.exponent, L.cutoff);
  else plotNote($('plot-spot'), !L ? '' : L.type === 'point' ? 'no cone: a point light shines every way' : L.type === 'directional' ? 'no cone: one direction, everywhere alike' : 'no cone');
}

// What a screen reader hears: a sentence when something the picture is about changes.
export function announcement(state, previous) {
  if (!previous) return null;
  const s = state.scene, p = previous.scene, v = state.view, q = previous.view;
  const said = [];
  if (s.shading !== p.shading) said.push(`${MODE_CAPTIONS[s.shading].name} shading`);
  if (s.material.specular !== p.material.specular) said.push(`${s.material.specular === 'phong' ? 'Phong' : 'Blinn-Phong'} specular`);
  if (v.layout !== q.layout) said.push(`views: ${v.layout}`);
  if (v.difference !== q.difference) said.push(`difference map ${v.difference}`);
  for (const name of PITFALL_NAMES) if (v.pitfalls[name] !== q.pitfalls[name]) said.push(`${PITFALL_CAPTIONS[name].replace('pitfall: ', '')} ${v.pitfalls[name] ? 'on' : 'off'}`);
  if (v.wireframe !== q.wireframe) said.push(`wireframe ${v.wireframe}`);
  if (v.markers !== q.markers) said.push(`light markers ${v.markers ? 'on' : 'off'}`);
  if (v.chrome !== q.chrome) said.push(v.chrome ? 'controls shown' : 'picture only; press F or Escape for the controls');
  if (v.panelOpen !== q.panelOpen) said.push(`controls ${v.panelOpen ? 'open' : 'closed'}`);
  if (s.lights.length !== p.lights.length) said.push(count(s.lights.length, 'light'));
  if (v.lightsOff.length !== q.lightsOff.length) said.push(`${s.lights.length - v.lightsOff.length} of ${count(s.lights.length, 'light')} on`);
  if (JSON.stringify(s.mesh) !== JSON.stringify(p.mesh)) said.push(`mesh: ${s.mesh.obj ?? s.mesh.shape}`);
  return said.length ? `${said.join(', ')}.` : null;
}
