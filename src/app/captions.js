// One line per shading mode, so the picture and the lecture meet: where the equation runs and
// which normal it sees.
export const MODE_CAPTIONS = Object.freeze({
  flat: {
    name: 'Flat',
    formula: 'one R per face: R = ka·Ia + kd·Id·max(i·n_f, 0) + ks·Is·max(r·v, 0)^α at the face centroid, n_f = the face normal',
  },
  gouraud: {
    name: 'Gouraud',
    formula: 'R per vertex (vertex shader) with the averaged vertex normal n_v; the colours are interpolated across each triangle',
  },
  phong: {
    name: 'Phong',
    formula: 'n interpolated and renormalized; R = ka·Ia + kd·Id·max(i·n, 0) + ks·Is·max(r·v, 0)^α per pixel (fragment shader)',
  },
});
