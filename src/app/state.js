// What the state means for the picture: the view's defaults, the layouts, the difference maps,
// the scene that is drawn (the scene without its switched-off lights) and the panes of the
// canvas, each with its scene, mode, pitfalls and caption. Pure: no DOM, no `gl`.
import { NO_PITFALLS, PITFALL_NAMES } from '../shading/program-features.js';
import { LAYOUTS, DIFFERENCES, WIREFRAMES, NORMAL_LINES, SCENE_VIEW_DEFAULTS, aimAxis } from '../scene/scene.js';
import { paneCaption, MODE_CAPTIONS } from './captions.js';

// The view's menus are the scene file's `view` (src/scene/scene.js): a saved scene opens in them.
export { DIFFERENCES, WIREFRAMES, NORMAL_LINES };

// What the canvas shows: one view, or several side by side with one shared camera.
const PANE_KINDS = {
  single: ['scene'],
  'flat | Gouraud': ['flat', 'gouraud'],
  'Gouraud | Phong': ['gouraud', 'phong'],
  'flat | Gouraud | Phong': ['flat', 'gouraud', 'phong'],
  'Phong | Blinn-Phong (4α)': ['phong-specular', 'blinn-specular'],
  'correct | with pitfalls': ['correct', 'scene'],
};
export const VIEW_LAYOUTS = Object.freeze(Object.fromEntries(LAYOUTS.map((name) => [name, PANE_KINDS[name]])));

// The difference map: off, or |A - B| between two pictures (the pitfalls apply to A).
export const DIFFERENCE_PAIRS = Object.freeze({
  'Gouraud vs Phong': ['gouraud', 'phong'], 'flat vs Phong': ['flat', 'phong'], 'flat vs Gouraud': ['flat', 'gouraud'],
});

// The view state. Everything above the line changes the picture and goes into the link (and,
// but for the pitfalls, which are the scene's own there, into a saved scene's `view`).
export const VIEW_DEFAULTS = Object.freeze({
  layout: SCENE_VIEW_DEFAULTS.layout,
  difference: SCENE_VIEW_DEFAULTS.difference,
  pitfalls: Object.freeze(Object.fromEntries(PITFALL_NAMES.map((p) => [p, NO_PITFALLS[p]]))), // NO_PITFALLS' switches (all off)
  lightsOff: SCENE_VIEW_DEFAULTS.lightsOff,
  markers: SCENE_VIEW_DEFAULTS.markers,
  wireframe: SCENE_VIEW_DEFAULTS.wireframe,
  normalLines: SCENE_VIEW_DEFAULTS.normalLines,
  // ---- not in the link: they show more about the picture, not a different one
  glsl: false,
  plots: true,
  selectedLight: 0,
  probe: null,          // { pane, u, v }: the probed pixel, in the pane's 0..1 coordinates
  formulas: false,      // every pane's whole formula shown in the panel
  panelOpen: true,
  chrome: true,         // false: everything but the picture hidden (projecting in a lecture)
  help: false,
  budget: 2,
  // ---- what is shown around the picture (ui-state.js): committed with UI_META
  message: null,        // { title, text, from }: the message box, and what showed it
  notice: null,         // a zoom limit's note, shown for a moment
  autoResult: null,     // Auto's table (its text), while open
  probeAnchor: null,    // { key, size, point }: the surface point the probe last read, and under what
});
export const LINK_VIEW_KEYS = Object.freeze(['layout', 'difference', 'pitfalls', 'lightsOff', 'markers', 'wireframe', 'normalLines']);
/** The view keys a scene file's `view` holds: the link's, less the pitfalls. */
const SCENE_VIEW_KEYS = Object.freeze(LINK_VIEW_KEYS.filter((k) => k !== 'pitfalls'));

/** A scene file's `view` of the state's view: every key, so the file opens in this view whatever is on screen. */
export function sceneView(view) {
  return Object.fromEntries(SCENE_VIEW_KEYS.map((k) => [k, structuredClone(view[k])]));
}

// What a preset is, for its note: the scene but for the camera (orbiting keeps the lesson) and
// the shading mode (comparing the modes is the lesson), its one-line description and its
// pitfalls (switched in the view, withScenePitfalls).
const lesson = (scene) => JSON.stringify({ ...scene, camera: null, shading: null, description: null, view: null, pitfalls: null });

/** Is `scene` still the scene `preset` (both read): the same but for the camera and the shading mode? */
export function isPresetScene(preset, scene) {
  return lesson(preset) === lesson(scene);
}

/**
 * The commit that aims spot `k` at `aim` ("center", a world point [x, y, z], or null: no aim, the
 * axis stays where it points now), with its axis written into its direction.
 */
export function aimChange(k, aim) {
  return (d) => {
    const L = d.scene.lights[k];
    if (!L || L.type !== 'spot') return;
    if (aim === null) { delete L.aim; return; }
    const axis = aimAxis({ ...L, aim }, d.scene.transform);
    if (!axis) return; // aimed at its own position: no axis, nothing changes
    L.aim = Array.isArray(aim) ? [...aim] : aim;
    L.direction = axis.map((x) => Number(x.toFixed(6)));
    d.view.selectedLight = k;
  };
}

/** The commit that moves light `k` to `position`; an aimed spot turns to keep its aim. */
export function moveLight(k, position) {
  return (d) => {
    const L = d.scene.lights[k];
    L.position = [...position];
    const axis = L.aim !== undefined ? aimAxis(L, d.scene.transform) : null;
    if (axis) L.direction = axis.map((x) => Number(x.toFixed(6)));
    d.view.selectedLight = k;
  };
}

const MODE_KINDS = new Set(['flat', 'gouraud', 'phong']);
const SPECULAR_KINDS = new Set(['phong-specular', 'blinn-specular']);

/** Does `layout` give each of its panes its own shading mode (so the scene's mode is not drawn)? */
export const layoutFixesMode = (layout) => (VIEW_LAYOUTS[layout] ?? []).some((k) => MODE_KINDS.has(k));
/** Does `layout` give each of its panes its own specular model? */
export const layoutFixesSpecular = (layout) => (VIEW_LAYOUTS[layout] ?? []).some((k) => SPECULAR_KINDS.has(k));

/**
 * The commit that shows the scene in shading `mode` (a key 1/2/3, the panel's shading menu,
 * Auto's choice). Where the picture would not show it — a split whose panes each have their own
 * mode, a difference map between two fixed modes — the view goes to what does: the single view,
 * the map off. A mode that is asked for is always a mode that is drawn.
 */
export function modeChange(state, mode) {
  const change = { scene: { shading: mode } };
  const view = {};
  if (layoutFixesMode(state.view.layout)) view.layout = 'single';
  if (DIFFERENCE_PAIRS[state.view.difference]) view.difference = 'off';
  if (Object.keys(view).length) change.view = view;
  return change;
}

/** The commit that shows the specular model `specular` ('phong' | 'blinn-phong'); as modeChange. */
export function specularChange(state, specular) {
  const change = { scene: { material: { specular } } };
  if (layoutFixesSpecular(state.view.layout)) change.view = { layout: 'single' };
  return change;
}

/** The pitfalls as the renderer takes them (NO_PITFALLS' shape, debugNaN off). */
export function drawPitfalls(pitfalls) {
  return { ...NO_PITFALLS, ...pitfalls };
}

export function anyPitfall(pitfalls) {
  return PITFALL_NAMES.some((p) => pitfalls[p]);
}

/**
 * A scene's own pitfalls (a scene file's `pitfalls`, as the textbook's demos ask for) as the app
 * draws them: switched on among the view's toggles, which the panes, captions, panel and link
 * read, and taken out of the scene, so each pitfall has one switch. Returns { scene, view }.
 */
export function withScenePitfalls(scene, view) {
  const on = PITFALL_NAMES.filter((p) => scene.pitfalls?.[p]);
  if (!on.length) return { scene, view };
  const pitfalls = { ...VIEW_DEFAULTS.pitfalls, ...view.pitfalls };
  for (const p of on) pitfalls[p] = true;
  return { scene: { ...scene, pitfalls: { ...VIEW_DEFAULTS.pitfalls } }, view: { ...view, pitfalls } };
}

/** The scene that is drawn: the state's scene less the lights that are switched off. */
export function drawnScene(scene, view) {
  if (!view.lightsOff.length) return scene;
  return { ...scene, lights: scene.lights.filter((_, k) => !view.lightsOff.includes(k)) };
}

/**
 * The lights as their markers draw them: each in its own colour at full brightness (its Id over
 * its largest component), so a dim light's marker shows its hue as brightly as a strong one's
 * and two lights of different tints never look alike; a switched-off light has no colour (its
 * marker is grey, src/gpu/light-markers.js).
 */
export function markerLights(scene, view) {
  return scene.lights.map((L, k) => {
    if (!L.Id) return L;
    const top = Math.max(...L.Id);
    const Id = view.lightsOff.includes(k) || !(top > 0) ? [0, 0, 0] : L.Id.map((x) => x / top);
    return { ...L, Id };
  });
}

/** Why the picture has no shading, or null: no light at all, or ambient light only. */
export function darkness(scene, view) {
  const on = drawnScene(scene, view).lights;
  if (scene.lights.length === 0) return 'No lights: the surface reflects nothing, so only the background is drawn. Add one under Lights (or choose a scene).';
  if (on.length === 0) return `${scene.lights.length === 1 ? 'The only light is' : `All ${scene.lights.length} lights are`} switched off: only the background is drawn. Switch ${scene.lights.length === 1 ? 'it' : 'one'} on under Lights.`;
  if (on.every((L) => L.type === 'ambient')) return 'Ambient light only: every point gets the same ka·Ia, so the surface is one flat colour with no shading. Add a point, spot or directional light.';
  return null;
}

/**
 * The scene as a pane of `aspect` (width / height) draws it: a pane taller than it is wide
 * keeps the scene's field of view across its width (a split pane or a phone held upright would
 * otherwise crop the sides of what the camera frames). An orthographic box (which the renderer
 * maps onto the pane exactly as given, src/camera/projection.js) is widened about its centre to the
 * pane's aspect, across or up, so it is never cropped and a circle stays round; a pane of the
 * box's own aspect draws it exactly.
 */
export function fitView(scene, aspect) {
  const p = scene.camera.projection;
  if (p.type === 'orthographic') {
    const w = p.right - p.left, h = p.top - p.bottom;
    if (!(aspect > 0) || !(w > 0 && h > 0) || w === aspect * h) return scene;
    const cx = (p.left + p.right) / 2, cy = (p.bottom + p.top) / 2;
    const half = w > aspect * h ? { x: w / 2, y: w / aspect / 2 } : { x: (aspect * h) / 2, y: h / 2 };
    const box = { left: cx - half.x, right: cx + half.x, bottom: cy - half.y, top: cy + half.y };
    return { ...scene, camera: { ...scene.camera, projection: { ...p, ...box } } };
  }
  if (p.type !== 'perspective' || !(aspect < 1)) return scene;
  const fovy = (2 * Math.atan(Math.tan((p.fovy * Math.PI) / 360) / aspect) * 180) / Math.PI;
  return { ...scene, camera: { ...scene.camera, projection: { ...p, fovy: Math.min(fovy, 170) } } };
}

/**
 * The panes of the canvas: for each, { kind, scene, mode, pitfalls, caption: { name, formula } },
 * and with `size` ({ width, height } in pixels) its `rect` ({ x, width }) and its scene fitted
 * to the pane (fitView).
 */
export function panes(state, size = null) {
  const { scene, view } = state;
  const drawn = drawnScene(scene, view);
  const pit = drawPitfalls(view.pitfalls);
  const kinds = VIEW_LAYOUTS[view.layout] ?? VIEW_LAYOUTS.single;
  // The panel's number of each drawn light (a switched-off one keeps its number).
  const numbers = scene.lights.map((_, k) => k + 1).filter((_, k) => !view.lightsOff.includes(k));
  return kinds.map((kind, k) => {
    const m = drawn.material;
    let s = drawn, mode = drawn.shading, pitfalls = pit;
    if (kind === 'phong-specular') s = { ...drawn, material: { ...m, specular: 'phong' } };
    else if (kind === 'blinn-specular') s = { ...drawn, material: { ...m, specular: 'blinn-phong', alpha: 4 * m.alpha } };
    else if (kind === 'correct') pitfalls = NO_PITFALLS;
    else if (kind !== 'scene') mode = kind;
    const pane = { kind, scene: s, mode, pitfalls };
    const name = MODE_CAPTIONS[mode].name;
    const title = { 'phong-specular': `${name} shading, specular r·v (Phong)`, 'blinn-specular': `${name} shading, specular n·h (Blinn-Phong, 4α)`, correct: `${name}, correct` }[kind] ?? null;
    pane.caption = paneCaption(pane, { title: title ?? (view.layout === 'correct | with pitfalls' ? `${name}, with the pitfalls` : null), numbers });
    if (size) {
      pane.rect = paneRect(k, kinds.length, size.width);
      pane.scene = fitView(pane.scene, pane.rect.width / size.height);
    }
    return pane;
  });
}

/** The x range of pane k of n in a width w (pixels): as the canvas is split. */
export function paneRect(k, n, width) {
  const x = Math.floor((k * width) / n);
  return { x, width: Math.floor(((k + 1) * width) / n) - x };
}

/**
 * A light so close to the mesh that its falloff multiplies it well past 1 there (the colour
 * clips at white), or null: { k, distance, factor } for the worst such light. `worldPositions`:
 * the mesh's vertices in world space (the nearest one gives the distance).
 */
export function glare(scene, view, worldPositions) {
  let worst = null;
  scene.lights.forEach((L, k) => {
    if (!L.position || !L.attenuation || view.lightsOff.includes(k)) return;
    const [a, b, c] = L.attenuation;
    if (b === 0 && c === 0) return;
    const [x, y, z] = L.position, P = worldPositions;
    let d2 = Infinity;
    for (let i = 0; i < P.length; i += 3) {
      const dx = P[i] - x, dy = P[i + 1] - y, dz = P[i + 2] - z;
      const e = dx * dx + dy * dy + dz * dz;
      if (e < d2) d2 = e;
    }
    const d = Math.sqrt(d2);
    const f = 1 / (a + b * d + c * d * d);
    if (f > 2 && (!worst || f > worst.factor)) worst = { k, distance: d, factor: f };
  });
  return worst;
}
