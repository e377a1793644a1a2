// The light sets the triangle scene (tests/scenes/triangle.json) is drawn with, one per light type
// and one with several: shared by the light-type pixel tests and the renderer's program tests.
export const LIGHTS = {
  ambient: [{ type: 'ambient', Ia: [0.3, 0.5, 0.7] }],
  point: [{ type: 'point', position: [0.3, 0.2, 1], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.6, 0.4], Is: [0.4, 0.4, 0.4], attenuation: [0.5, 0.2, 0.5] }],
  // Its cone (30 degrees about a slanted axis) crosses the triangle: part lit, part dark.
  spot: [{ type: 'spot', position: [-0.2, 0, 1.2], direction: [0.3, 0.1, -1], exponent: 4, cutoff: 30, Ia: [0.05, 0.05, 0.05], Id: [0.9, 0.9, 0.9], Is: [0.5, 0.5, 0.5], attenuation: [1, 0, 0.3] }],
  directional: [{ type: 'directional', direction: [-0.4, -0.3, -1], Id: [0.7, 0.7, 0.9], Is: [0.5, 0.5, 0.5] }],
  multi: [
    { type: 'ambient', Ia: [0.05, 0.05, 0.1] },
    { type: 'point', position: [0.5, -0.5, 0.8], Ia: [0.05, 0, 0], Id: [0.6, 0.2, 0.2], Is: [0.3, 0.3, 0.3], attenuation: [1, 0, 1] },
    { type: 'point', position: [-0.6, 0.4, 1.5], Id: [0.2, 0.5, 0.2], Is: [0.2, 0.2, 0.2], attenuation: [1, 0, 0] },
    { type: 'spot', position: [0, 0.6, 1], direction: [0, -0.2, -1], exponent: 10, cutoff: 40, Id: [0.2, 0.2, 0.6], Is: [0.3, 0.3, 0.3], attenuation: [1, 0.1, 0] },
    { type: 'directional', direction: [0.2, 0.2, -1], Id: [0.2, 0.2, 0.2], Is: [0.1, 0.1, 0.1] },
  ],
};
