// The caption of a pane: the equation that is actually drawn there, written from the pane's
// mode, specular model, exponent, falloff, spot cones, the lights' spaces, the material's sides,
// Gouraud's clamping and every pitfall that is on, so the text can never say "renormalized" over
// a picture that is not. In the lecture's notation: i towards the light, n the normal, v towards
// the eye, r = 2(i·n)n − i, cos θ = i·n. Pure.
export const MODE_CAPTIONS = Object.freeze({
  flat: { name: 'Flat', where: 'one colour per face, lit at its centroid with the face normal n_f' },
  gouraud: { name: 'Gouraud', where: 'lit at each vertex with n = n_v, the averaged vertex normal (vertex shader); the colours are interpolated across each triangle' },
  phong: { name: 'Phong', where: 'n interpolated and renormalized; lit per pixel (fragment shader)' },
});

// What each pitfall does to the formula, in the caption's words.
export const PITFALL_CAPTIONS = Object.freeze({
  noRenormalize: 'pitfall: n, v and i interpolated but not renormalized',
  modelMatrixNormals: 'pitfall: normals by M, not M^-T',
  noMax: 'pitfall: no max(…, 0) on the diffuse term',
  noSpecularGuard: 'pitfall: no i·n > 0 guard on the specular term',
});

const fmt = (x) => String(Number(x.toPrecision(4)));
const list = (ks) => (ks.length === 1 ? `light ${ks[0]}` : `lights ${ks.slice(0, -1).join(', ')} and ${ks[ks.length - 1]}`);

/** Does a light fall off with distance (an attenuation other than 1/(1 + 0·d + 0·d²))? */
const fallsOff = (L) => Boolean(L.attenuation) && !(L.attenuation[0] === 1 && L.attenuation[1] === 0 && L.attenuation[2] === 0);

/**
 * How Gouraud treats its corners' colours: clamped to [0, 1] and then interpolated (the lab's
 * default), or interpolated as computed and clamped per pixel (gouraud.clampVertexColor: false).
 */
export const clampsVertexColor = (scene) => scene.gouraud?.clampVertexColor !== false;

/**
 * { name, formula, short } of a pane ({ scene, mode, pitfalls }): the formula drawn, whole, and
 * `short`, the line under the pane that leads to it. `title` overrides the mode's name.
 * `numbers`: the panel's number of each of the scene's lights (a switched-off light keeps its
 * number; default 1, 2, ...).
 */
export function paneCaption({ scene, mode, pitfalls }, { title = null, numbers = null } = {}) {
  const m = scene.material;
  const blinn = m.specular === 'blinn-phong';
  const n = mode === 'flat' ? 'n_f' : 'n';
  const number = (k) => (numbers ? numbers[k] : k + 1);
  // No renormalization exists only where something is interpolated and then used: Phong.
  const noRenorm = pitfalls.noRenormalize && mode === 'phong';
  let where = noRenorm
    ? 'n, v and i interpolated and not renormalized (shorter than 1 between vertices); lit per pixel (fragment shader)'
    : MODE_CAPTIONS[mode].where;
  if (mode === 'gouraud') {
    where = clampsVertexColor(scene)
      ? 'lit at each vertex with n = n_v, the averaged vertex normal (vertex shader); each vertex colour is clamped to [0, 1], then interpolated across each triangle'
      : 'lit at each vertex with n = n_v, the averaged vertex normal (vertex shader); the vertex colours are interpolated unclamped (a corner above 1 brightens its neighbours) and clamped per pixel';
  }
  const cos = `i·${n}`;
  const diffuse = pitfalls.noMax ? `kd·Id·(${cos})` : `kd·Id·max(${cos}, 0)`;
  const spec = blinn ? `max(${n}·h, 0)^${fmt(m.alpha)}` : `max(r·v, 0)^${fmt(m.alpha)}`;
  const hasSpecular = m.ks.some((k) => k > 0);
  const guard = pitfalls.noSpecularGuard ? ' (no i·n > 0 guard)' : ` (0 where ${cos} ≤ 0)`;
  const specular = hasSpecular ? ` + ks·Is·${spec}${guard}` : '';
  const falloff = scene.lights.some(fallsOff);
  const spots = scene.lights.map((L, k) => [L, k]).filter(([L]) => L.type === 'spot');
  // A light's factor multiplies all it carries, its ambient part too (the lecture's Ia / d²):
  // the falloff f(d), and a spot's cone.
  const sum = falloff ? `R = Σ f(d)·(ka·Ia + ${diffuse}${specular})`
    : spots.length ? `R = Σ f·(ka·Ia + ${diffuse}${specular})`
      : `R = ka·Ia + Σ (${diffuse}${specular})`;
  const parts = [where, sum];
  if (blinn && hasSpecular) parts.push('h = (i + v)/|i + v| (Blinn-Phong)');
  if (falloff) parts.push('f(d) = 1/(a + b·d + c·d²)');
  const f = falloff ? 'f(d)' : 'f';
  for (const [L, k] of spots) {
    // lights.glsl: cos θ_s = u·(p − p0)/|p − p0| = −u·i; nothing outside the cone, nor behind the spot.
    const edge = Math.min(L.cutoff, 90);
    parts.push(`spot light ${number(k)}: ${f} × cos^${fmt(L.exponent)} θ_s, cos θ_s = u·(p − p0)/|p − p0|, 0 past ${fmt(edge)}°${L.cutoff > 90 ? ' (behind the spot)' : ' (its cutoff)'}`);
  }
  if (spots.length && !falloff && spots.length < scene.lights.length) parts.push('f = 1 for the other lights');
  const fixed = scene.lights.map((L, k) => [L, k]).filter(([L]) => L.space === 'eye' && L.type !== 'ambient').map(([, k]) => number(k));
  if (fixed.length) parts.push(`${list(fixed)} fixed to the camera (given in eye space)`);
  if (m.twoSided) parts.push(`two-sided: ${n} turned toward the viewer where ${n}·v < 0`);
  if (pitfalls.modelMatrixNormals) parts.push(PITFALL_CAPTIONS.modelMatrixNormals);
  if (noRenorm) parts.push(PITFALL_CAPTIONS.noRenormalize);
  if (pitfalls.noMax) parts.push(PITFALL_CAPTIONS.noMax);
  if (pitfalls.noSpecularGuard && hasSpecular) parts.push(PITFALL_CAPTIONS.noSpecularGuard);
  // The line that fits under a narrow pane: where it is lit, the specular term, what else
  // shapes the light, and each pitfall drawn; the formula is a click away.
  // The pitfalls come first after where it is lit: they are what a narrow pane must not cut.
  const short = [SHORT_WHERE[mode](scene, noRenorm)];
  const drawnPitfalls = [pitfalls.modelMatrixNormals && 'modelMatrixNormals', noRenorm && 'noRenormalize', pitfalls.noMax && 'noMax', pitfalls.noSpecularGuard && hasSpecular && 'noSpecularGuard'].filter(Boolean);
  if (drawnPitfalls.length) short.push(`${drawnPitfalls.length === 1 ? 'pitfall' : 'pitfalls'}: ${drawnPitfalls.map((p) => PITFALL_SHORT[p]).join(', ')}`);
  short.push(hasSpecular ? `specular ${blinn ? `(${n}·h)` : '(r·v)'}^${fmt(m.alpha)}` : 'no specular term');
  const extras = [falloff && 'falloff f(d)', spots.length && 'spot cone', fixed.length && 'light fixed to the camera', m.twoSided && 'two-sided'].filter(Boolean);
  if (extras.length) short.push(extras.join(', '));
  return { name: title ?? MODE_CAPTIONS[mode].name, formula: parts.join('; '), short: short.join(' · ') };
}

const SHORT_WHERE = {
  flat: () => 'one colour per face (n_f)',
  gouraud: (scene) => (clampsVertexColor(scene) ? 'lit per vertex, colours interpolated' : 'lit per vertex, colours interpolated unclamped'),
  phong: (scene, noRenorm) => (noRenorm ? 'lit per pixel' : 'lit per pixel, n renormalized'),
};

// Each pitfall in a word or two, for the short caption.
const PITFALL_SHORT = Object.freeze({
  noRenormalize: 'n not renormalized',
  modelMatrixNormals: 'normals by M, not M^-T',
  noMax: 'no max(…, 0)',
  noSpecularGuard: 'no i·n > 0 guard',
});
