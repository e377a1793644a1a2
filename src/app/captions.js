// The caption of a pane: the equation that is actually drawn there, written from the pane's
// mode, specular model, exponent, falloff and every pitfall that is on, so the text can never
// say "renormalized" over a picture that is not. Pure.
export const MODE_CAPTIONS = Object.freeze({
  flat: { name: 'Flat', where: 'one colour per face, lit at its centroid with the face normal n_f' },
  gouraud: { name: 'Gouraud', where: 'lit at each vertex with the averaged vertex normal n_v (vertex shader); the colours are interpolated across each triangle' },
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

/** { name, formula } of a pane ({ scene, mode, pitfalls }); `title` overrides the mode's name. */
export function paneCaption({ scene, mode, pitfalls }, { title = null } = {}) {
  const m = scene.material;
  const blinn = m.specular === 'blinn-phong';
  const n = mode === 'flat' ? 'n_f' : 'n';
  // No renormalization exists only where something is interpolated and then used: Phong.
  const noRenorm = pitfalls.noRenormalize && mode === 'phong';
  const where = noRenorm
    ? 'n, v and i interpolated and not renormalized (shorter than 1 between vertices); lit per pixel (fragment shader)'
    : MODE_CAPTIONS[mode].where;
  const cos = `i·${n}`;
  const diffuse = pitfalls.noMax ? `kd·Id·(${cos})` : `kd·Id·max(${cos}, 0)`;
  const spec = blinn ? `max(${n}·h, 0)^${fmt(m.alpha)}` : `max(r·v, 0)^${fmt(m.alpha)}`;
  const hasSpecular = m.ks.some((k) => k > 0);
  const guard = pitfalls.noSpecularGuard ? ' (no i·n > 0 guard)' : ` (0 where ${cos} ≤ 0)`;
  const specular = hasSpecular ? ` + ks·Is·${spec}${guard}` : '';
  const falloff = scene.lights.some((L) => L.attenuation && !(L.attenuation[0] === 1 && L.attenuation[1] === 0 && L.attenuation[2] === 0));
  // A light that falls off carries its ambient part down with it (the lecture's Ia / d²).
  const sum = falloff ? `R = Σ f(d)·(ka·Ia + ${diffuse}${specular})` : `R = ka·Ia + Σ (${diffuse}${specular})`;
  const parts = [where, `${sum}`];
  if (blinn && hasSpecular) parts.push('h = (i + v)/|i + v| (Blinn-Phong)');
  if (falloff) parts.push('f(d) = 1/(a + b·d + c·d²)');
  if (pitfalls.modelMatrixNormals) parts.push(PITFALL_CAPTIONS.modelMatrixNormals);
  if (noRenorm) parts.push(PITFALL_CAPTIONS.noRenormalize);
  if (pitfalls.noMax) parts.push(PITFALL_CAPTIONS.noMax);
  if (pitfalls.noSpecularGuard && hasSpecular) parts.push(PITFALL_CAPTIONS.noSpecularGuard);
  return { name: title ?? MODE_CAPTIONS[mode].name, formula: parts.join('; ') };
}
