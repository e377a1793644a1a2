// The state in the URL, so a shared link reopens the same picture: the scene (mesh, mode,
// camera, material, lights, transform, background) and the view's part that changes the picture
// (layout, difference map, pitfalls, switched-off lights, markers, wireframe, normals), each as
// base64url JSON: `#scene=...&view=...`. Reading goes through readScene and readView: a bad or
// tampered link gives an error that names the field, never a half-applied state. A saved scene
// file holds the same view (less the pitfalls, which are its own `pitfalls`), read by the same
// reader (scene.js readSceneView); a user's OBJ travels only in the file (mesh.text).
import { readScene, readSceneView, SceneError } from '../scene/scene.js';
import { VIEW_DEFAULTS, LINK_VIEW_KEYS } from './state.js';
import { PITFALL_NAMES, MAX_LIGHTS } from '../shading/program-features.js';

const KEY = 'scene=';
const VIEW_KEY = 'view=';

function toBase64Url(text) {
  const bytes = new TextEncoder().encode(text);
  let bin = '';
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(s) {
  const bin = atob(s.replace(/-/g, '+').replace(/_/g, '/'));
  return new TextDecoder().decode(Uint8Array.from(bin, (c) => c.charCodeAt(0)));
}

const round = (_, v) => (typeof v === 'number' ? Number(v.toPrecision(6)) : v);

function parts(hash) {
  const h = hash.startsWith('#') ? hash.slice(1) : hash;
  const out = {};
  for (const part of h.split('&')) {
    if (part.startsWith(KEY)) out.scene = part.slice(KEY.length);
    else if (part.startsWith(VIEW_KEY)) out.view = part.slice(VIEW_KEY.length);
  }
  return out;
}

/** The hash for a scene: '#scene=...'. Numbers rounded to 6 significant digits to stay short. */
export function sceneToHash(scene) {
  return `#${KEY}${toBase64Url(JSON.stringify(scene, round))}`;
}

/** The scene in a hash, checked; null when the hash holds none. Throws SceneError when bad. */
export function sceneFromHash(hash) {
  const { scene } = parts(hash);
  if (scene === undefined) return null;
  let text;
  try {
    text = fromBase64Url(scene);
  } catch {
    return readScene('not base64', { source: 'link' }); // reports "not valid JSON" with the source
  }
  return readScene(text, { source: 'link' });
}

/** The view's link part: only what differs from the defaults, only what changes the picture. */
export function linkView(view) {
  const out = {};
  for (const key of LINK_VIEW_KEYS) {
    if (key === 'pitfalls') {
      const on = PITFALL_NAMES.filter((p) => view.pitfalls[p]);
      if (on.length) out.pitfalls = on;
    } else if (key === 'lightsOff') {
      if (view.lightsOff.length) out.lightsOff = [...view.lightsOff];
    } else if (view[key] !== VIEW_DEFAULTS[key]) {
      out[key] = view[key];
    }
  }
  return out;
}

/** '#scene=...' plus '&view=...' when the view is not the default one. */
export function stateToHash(scene, view) {
  const v = linkView(view);
  return Object.keys(v).length ? `${sceneToHash(scene)}&${VIEW_KEY}${toBase64Url(JSON.stringify(v))}` : sceneToHash(scene);
}

/** Check a link's view part: { layout, difference, pitfalls, lightsOff, ... } with defaults filled in. */
export function readView(input, { source = 'link', lights = MAX_LIGHTS } = {}) {
  const fail = (field, message) => { throw new SceneError(message, { field: `view.${field}`, source }); };
  // The keys a saved scene's `view` has too are read as the scene reader reads them there.
  const isObject = input !== null && typeof input === 'object' && !Array.isArray(input);
  const { pitfalls: pit = [], ...rest } = isObject ? input : {};
  const out = readSceneView(isObject ? rest : input, { source, lights, allowed: LINK_VIEW_KEYS });
  if (!Array.isArray(pit)) fail('pitfalls', `expected a list of pitfall names (${PITFALL_NAMES.join(', ')})`);
  out.pitfalls = { ...VIEW_DEFAULTS.pitfalls };
  for (const p of pit) {
    if (!PITFALL_NAMES.includes(p)) fail('pitfalls', `unknown pitfall ${JSON.stringify(p)}; one of ${PITFALL_NAMES.join(', ')}`);
    out.pitfalls[p] = true;
  }
  return Object.fromEntries(LINK_VIEW_KEYS.map((k) => [k, out[k]]));
}

/** { scene, view } of a hash (view: the link's part only), null when it holds no scene. Throws SceneError. */
export function stateFromHash(hash) {
  const scene = sceneFromHash(hash);
  if (!scene) return null;
  const { view } = parts(hash);
  if (view === undefined) return { scene, view: readView({}) };
  let json;
  try {
    json = JSON.parse(fromBase64Url(view));
  } catch {
    throw new SceneError('not valid base64url JSON', { field: 'view', source: 'link' });
  }
  return { scene, view: readView(json, { lights: scene.lights.length }) };
}
