// Scenes that each teach one thing, with the view that shows it: the scenes menu. A preset is a
// scene file's content (read by readScene like any other) and the view to open it in.
import { DEFAULT_SCENE } from '../scene/scene.js';

// The textbook's companion demos (Angel & Shreiner, Chap6), as scene files (scenes/textbook/,
// measured against the demos: docs/lecture.md). Bundled at build time; an OBJ they name is
// relative to the scene file, so it is named from the top of the repository here.
const TEXTBOOK = import.meta.glob('/scenes/textbook/*.json', { eager: true, import: 'default' });
const textbookPresets = Object.entries(TEXTBOOK).sort(([a], [b]) => a.localeCompare(b)).map(([file, scene]) => {
  const name = file.replace(/^.*\//, '').replace(/\.json$/, '');
  const mesh = scene.mesh.obj ? { ...scene.mesh, obj: `scenes/textbook/${scene.mesh.obj}` } : scene.mesh;
  return { id: `textbook-${name}`, name: `textbook: ${name}`, teaches: scene.description, scene: { ...scene, mesh }, view: { layout: 'single' } };
});

const white = (x) => [x, x, x];
const point = (position, I = 0.8, attenuation = [1, 0, 0], Ia = 0.1) => ({ type: 'point', position, Ia: white(Ia), Id: white(I), Is: white(I), attenuation });

export const PRESETS = Object.freeze([
  {
    id: 'teapot',
    name: "the lecture's teapot",
    teaches: 'The lecture\'s lab: one point light at p0 = (0, 0, 0.6), about one unit in front of the teapot, with 1/d² falloff, α = 10.',
    scene: DEFAULT_SCENE,
    view: { layout: 'single' },
  },
  {
    id: 'lost-highlight',
    name: 'lost highlight (16 × 8 sphere)',
    teaches: 'Gouraud lights only the vertices: the highlight of α = 32 falls between them and is lost; Phong lights every pixel and finds it. The dots are the vertices.',
    scene: {
      mesh: { shape: 'sphere', segments: 16, rings: 8 },
      camera: { eye: [0, 0.5, 3], at: [0, 0, 0], up: [0, 1, 0] },
      material: { ka: white(0.5), kd: white(0.5), ks: white(1), alpha: 32 },
      lights: [point([1, 1, 2])],
      shading: 'gouraud',
    },
    view: { layout: 'Gouraud | Phong', wireframe: 'edges + vertices' },
  },
  {
    id: 'normal-matrix',
    name: 'M vs M^-T (squashed sphere)',
    teaches: 'Squashed to 0.4 of its height, the sphere\'s normals must be transformed by M^-T; by M they lean away from the surface and the light falls in the wrong place (right).',
    scene: {
      mesh: { shape: 'sphere', segments: 48, rings: 24 },
      transform: { scale: [1.2, 0.4, 1.2], rotate: [0, 0, 0], translate: [0, 0, 0] },
      camera: { eye: [0, 1.2, 3.2], at: [0, 0, 0], up: [0, 1, 0] },
      material: { ka: white(0.3), kd: white(0.6), ks: white(0.6), alpha: 20 },
      lights: [point([1.5, 2, 1.5])],
      shading: 'phong',
    },
    view: { layout: 'correct | with pitfalls', pitfalls: { modelMatrixNormals: true } },
  },
  {
    id: 'spot',
    name: 'a spot light',
    teaches: 'A spot light: cos^e of the angle off its axis, nothing past the cutoff. Gouraud blurs and breaks the cone\'s edge; Phong draws it where the cutoff is. The plot shows the falloff.',
    scene: {
      mesh: { shape: 'sphere', segments: 32, rings: 16 },
      camera: { eye: [0, 0.4, 3], at: [0, 0, 0], up: [0, 1, 0] },
      material: { ka: white(0.4), kd: white(0.7), ks: white(0.5), alpha: 24 },
      lights: [
        { type: 'ambient', Ia: white(0.15) },
        { type: 'spot', position: [0.6, 1.2, 2.4], direction: [-0.6, -1.2, -2.4], exponent: 6, cutoff: 14, Ia: white(0), Id: white(1), Is: white(0.8), attenuation: [1, 0, 0] },
      ],
      shading: 'phong',
    },
    view: { layout: 'Gouraud | Phong' },
  },
  {
    id: 'blinn-phong',
    name: 'Phong vs Blinn-Phong',
    teaches: 'Blinn-Phong\'s n·h falls off about half as fast as Phong\'s r·v: with 4α the two highlights are about the same size.',
    scene: {
      mesh: { shape: 'sphere', segments: 64, rings: 32 },
      camera: { eye: [0, 0.5, 3], at: [0, 0, 0], up: [0, 1, 0] },
      material: { ka: white(0.4), kd: white(0.5), ks: white(1), alpha: 16 },
      lights: [point([2, 1.5, 1.5])],
      shading: 'phong',
    },
    view: { layout: 'Phong | Blinn-Phong (4α)' },
  },
  {
    id: 'several-lights',
    name: 'several lights',
    teaches: 'Each light adds its own diffuse and specular terms (R = ka·Ia + Σ over the lights): a warm point light, a cool directional one and a green spot, each with its own highlight.',
    scene: {
      mesh: { shape: 'torus', radius: 1, tube: 0.4, segments: 64, sides: 32 },
      transform: { scale: [1, 1, 1], rotate: [55, 0, 0], translate: [0, 0, 0] },
      camera: { eye: [0, 0.6, 3.6], at: [0, 0, 0], up: [0, 1, 0] },
      material: { ka: white(0.4), kd: white(0.6), ks: white(0.7), alpha: 30 },
      lights: [
        { type: 'ambient', Ia: white(0.1) },
        { type: 'point', position: [2, 1.2, 2], Ia: white(0), Id: [0.9, 0.6, 0.35], Is: [0.9, 0.7, 0.5], attenuation: [1, 0, 0] },
        { type: 'directional', direction: [1, -0.3, -0.6], Id: [0.25, 0.4, 0.8], Is: [0.3, 0.5, 0.9] },
        { type: 'spot', position: [-0.4, 2.2, 1.4], direction: [0.2, -1, -0.5], exponent: 4, cutoff: 25, Ia: white(0), Id: [0.3, 0.8, 0.35], Is: [0.4, 0.9, 0.4], attenuation: [1, 0, 0] },
      ],
      shading: 'phong',
    },
    view: { layout: 'single' },
  },
  {
    id: 'light-behind',
    name: 'light behind the surface',
    teaches: 'A light behind the sphere: i·n < 0 on the side you see. max(i·n, 0) keeps that side at ambient and the i·n > 0 guard keeps it free of highlights; without them (right) it goes darker than ambient — black, against the grey background — and a false highlight appears at the rim.',
    scene: {
      mesh: { shape: 'sphere', segments: 64, rings: 32 },
      camera: { eye: [0, 0.3, 3], at: [0, 0, 0], up: [0, 1, 0] },
      material: { ka: white(0.5), kd: white(0.6), ks: white(1), alpha: 4, specular: 'blinn-phong' },
      lights: [point([-1.6, 0.6, -2.2], 0.9, [1, 0, 0], 0.2)],
      shading: 'phong',
      // Grey, not black: the side the pitfalls darken below ambient (to black) stands out.
      background: white(0.3),
    },
    view: { layout: 'correct | with pitfalls', pitfalls: { noMax: true, noSpecularGuard: true } },
  },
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
