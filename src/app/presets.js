// Scenes that each teach one thing, with the view that shows it: the scenes menu. A preset is a
// scene file's content (read by readScene like any other) and the view to open it in.
import { DEFAULT_SCENE } from '../scene/scene.js';
// The lessons after the lecture's own teapot: data, in the menu's order (lessons.json).
import LESSONS from './lessons.json' with { type: 'json' };

// The textbook's companion demos (Angel & Shreiner, Chap6), as scene files (scenes/textbook/,
// measured against the demos: docs/lecture.md). Bundled at build time; an OBJ they name is
// relative to the scene file, so it is named from the top of the repository here.
const TEXTBOOK = import.meta.glob('/scenes/textbook/*.json', { eager: true, import: 'default' });
const textbookPresets = Object.entries(TEXTBOOK).sort(([a], [b]) => a.localeCompare(b)).map(([file, scene]) => {
  const name = file.replace(/^.*\//, '').replace(/\.json$/, '');
  const mesh = scene.mesh.obj ? { ...scene.mesh, obj: `scenes/textbook/${scene.mesh.obj}` } : scene.mesh;
  return { id: `textbook-${name}`, name: `textbook: ${name}`, teaches: scene.description, scene: { ...scene, mesh }, view: { layout: 'single' } };
});

export const PRESETS = Object.freeze([
  {
    id: 'teapot',
    name: "the lecture's teapot",
    teaches: 'The lecture\'s lab: one point light at p0 = (0, 0, 0.6), about one unit in front of the teapot, with 1/d² falloff, α = 10.',
    scene: DEFAULT_SCENE,
    view: { layout: 'single' },
  },
  ...LESSONS,
  ...textbookPresets,
]);

export const presetById = (id) => PRESETS.find((p) => p.id === id) ?? null;

// The preset that shows each pitfall (offered when it changes no pixel of the current scene).
export const PITFALL_PRESETS = Object.freeze({
  noRenormalize: 'lost-highlight',
  modelMatrixNormals: 'normal-matrix',
  noMax: 'light-behind',
  noSpecularGuard: 'light-behind',
});

// The shading modes in which each pitfall changes the picture: no renormalization exists only
// where n, v and i are interpolated and then used (Phong, src/shading/program-features.js); the others
// are in the lighting every mode evaluates, at a face's centroid, a vertex or a pixel.
export const PITFALL_MODES = Object.freeze({
  noRenormalize: Object.freeze(['phong']),
  modelMatrixNormals: Object.freeze(['flat', 'gouraud', 'phong']),
  noMax: Object.freeze(['flat', 'gouraud', 'phong']),
  noSpecularGuard: Object.freeze(['flat', 'gouraud', 'phong']),
});
const MODE_WORDS = { flat: 'flat', gouraud: 'Gouraud', phong: 'Phong' };
/** 'Phong', 'flat and Gouraud', 'flat, Gouraud and Phong': modes in words. */
export const modesInWords = (modes) => {
  const w = modes.map((m) => MODE_WORDS[m]);
  return w.length < 2 ? w.join('') : `${w.slice(0, -1).join(', ')} and ${w[w.length - 1]}`;
};
const modesLead = (name) => (PITFALL_MODES[name].length === 3 ? 'In every mode (flat, Gouraud and Phong)' : `${modesInWords(PITFALL_MODES[name])} only`);

// What each pitfall breaks, in one sentence, and where to look; first, in which modes.
const BREAKS = {
  noRenormalize: 'the interpolated n (and v, i) is shorter than 1 between the vertices, so every dot product shrinks; look for dark patches in the middle of large triangles and a dimmer, smaller highlight.',
  modelMatrixNormals: 'normals moved by M instead of M^-T lean away from the surface under a non-uniform scale; look where a squashed shape\'s light and highlight sit (no change at all under a uniform scale).',
  noMax: 'without max(i·n, 0) the diffuse term goes negative where the surface faces away from the light; look at the unlit side, which turns darker than the ambient colour.',
  noSpecularGuard: 'without the i·n > 0 guard a highlight can appear on a surface lit from behind; look at the rim of the side facing away from the light.',
};
export const PITFALL_EXPLANATIONS = Object.freeze(Object.fromEntries(Object.entries(BREAKS).map(([name, text]) => [name, `${modesLead(name)}: ${text}`])));

export const PITFALL_LABELS = Object.freeze({
  noRenormalize: 'no renormalization (Phong)',
  modelMatrixNormals: 'normals by M, not M^-T',
  noMax: 'no max(cos θ, 0)',
  noSpecularGuard: 'no cos θ > 0 guard',
});
