// The view's state in the URL, so a shared link reopens the same view: the scene (mesh, mode,
// camera, material, lights, transform, background) as base64url JSON in the hash,
// `#scene=...`. Reading goes through readScene: a bad or tampered link gives a SceneError, never
// a half-applied state.
import { readScene } from '../scene.js';

const KEY = 'scene=';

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

/** The hash for a scene: '#scene=...'. Numbers rounded to 6 significant digits to stay short. */
export function sceneToHash(scene) {
  const json = JSON.stringify(scene, (_, v) => (typeof v === 'number' ? Number(v.toPrecision(6)) : v));
  return `#${KEY}${toBase64Url(json)}`;
}

/** The scene in a hash, checked; null when the hash holds none. Throws SceneError when bad. */
export function sceneFromHash(hash) {
  const h = hash.startsWith('#') ? hash.slice(1) : hash;
  if (!h.startsWith(KEY)) return null;
  let text;
  try {
    text = fromBase64Url(h.slice(KEY.length));
  } catch {
    return readScene('not base64', { source: 'link' }); // reports "not valid JSON" with the source
  }
  return readScene(text, { source: 'link' });
}
