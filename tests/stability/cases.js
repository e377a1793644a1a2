// The extremes: each case is a scene (plus, where needed, its own mesh) at a numerical edge,
// what can go wrong there (hazard), what the lab does about it (guard), and what must happen:
// `expect: 'image'` renders without NaN anywhere (JS pipeline and GPU), `expect: { error }`
// is refused with a clear message naming the field; `dark: true` where a black frame is the
// right answer (an empty cone, a beam narrower than a pixel); `mediump: 'fine' | 'breaks'` where
// the emulated mediump verdict (./mediump.js) is part of the case. docs/stability.md lists the table.

const tri = (positions, cells) => ({ positions: new Float32Array(positions), cells: new Uint32Array(cells) });
const light = (extra = {}) => ({ type: 'point', position: [2, 2, 3], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0, 0], ...extra });
const spot = (extra = {}) => ({ type: 'spot', position: [0, 0, 3], direction: [0, 0, -1], exponent: 10, cutoff: 30, Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0, 0], ...extra });
const sphereAt = (radius, eyeZ, near, far, extra = {}) => ({
  mesh: { shape: 'sphere', segments: 32, rings: 16, radius },
  camera: { eye: [0, 0, eyeZ], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'perspective', fovy: 45, near, far } },
  lights: [light({ position: [2 * radius, 2 * radius, 3 * radius] })],
  ...extra,
});

export const CASES = [
  // Degenerate geometry
  { name: 'zero-area triangle beside a good one', hazard: '|cross| = 0: normalizing divides by zero', guard: 'a zero-area face gets normal (0,0,0) and adds nothing to its vertices', mesh: tri([0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 2, 0], [0, 1, 2, 0, 3, 3]), expect: 'image' },
  { name: 'collinear triangle', hazard: 'a sliver with exactly zero area', guard: 'as zero area', mesh: tri([-1, -1, 0, 0, 0, 0, 1, 1, 0, -1, 1, 0], [0, 1, 2, 0, 2, 3]), expect: 'image' },
  { name: 'repeated vertex', hazard: 'p1 = p0: both edge vectors degenerate', guard: 'as zero area', mesh: tri([-1, -1, 0, 1, -1, 0, 0, 1, 0], [0, 0, 1, 0, 1, 2]), expect: 'image' },
  { name: 'two-sided sheet: adjacent normals cancel', hazard: 'the vertex sum is exactly zero', guard: 'fallback: the first non-degenerate face\'s normal', mesh: tri([-1, -1, 0, 1, -1, 0, 0, 1, 0], [0, 1, 2, 0, 2, 1]), expect: 'image' },
  { name: 'teapot (npm mesh, open, with pole fans)', hazard: 'open boundary, many thin triangles at the lid knob', guard: 'no culling for open meshes; degenerate faces skipped', scene: { mesh: { shape: 'teapot' } }, expect: 'image' },
  // Scale and position
  { name: 'coordinates at 1e-6', hazard: 'float32 cross products of 1e-6 edges are 1e-12: fine in float32, zero in mediump (2^-14)', guard: 'normals are computed in float64 on the CPU and normalized before upload', scene: sphereAt(1e-6, 3e-6, 1e-7, 1e-5), expect: 'image', mediump: 'breaks' },
  { name: 'coordinates at 1e6', hazard: 'squared lengths 1e12: fine in float32, past mediump\'s 2^14', guard: 'float64 on the CPU; highp in the fragment shader where the device has it', scene: sphereAt(1e6, 3e6, 1e4, 1e7), expect: 'image', mediump: 'breaks' },
  { name: 'mesh far from the origin (translate 1e5), camera near it', hazard: 'world coordinates lose float32 precision (1e5 has an ulp of 0.0078)', guard: 'the modelview is composed in float32 on the CPU, so eye-space positions are small', scene: { transform: { translate: [1e5, 0, 0] }, camera: { eye: [1e5, 0, 3], at: [1e5, 0, 0], up: [0, 1, 0] }, lights: [light({ position: [1e5 + 2, 2, 3] })] }, expect: 'image' },
  { name: 'near-singular scale (1e-5 on one axis)', hazard: 'M^-T has entries of 1e5', guard: 'cofactors / det, then each normal is renormalized', scene: { transform: { scale: [1, 1e-5, 1] }, camera: { eye: [0, 3, 1], at: [0, 0, 0], up: [0, 1, 0] }, lights: [light({ position: [0, 3, 0] })] }, expect: 'image' },
  { name: 'zero scale', hazard: 'M is singular: M^-T does not exist', guard: 'rejected by the scene reader', scene: { transform: { scale: [1, 0, 1] } }, expect: { error: /transform\.scale\[1\]: a zero scale/ } },
  { name: 'mirror scale (negative determinant)', hazard: 'the winding flips: back-face culling would show the inside', guard: 'front face set to CW when det(M) < 0; M^-T still gives outward normals', scene: { transform: { scale: [-1, 1, 1] } }, expect: 'image' },
  // Lights
  { name: 'light on the surface (d = 0), 1/d^2', hazard: 'i = toLight / 0, 1/d^2 = infinity, infinity * 0 = NaN', guard: 'i = n when d = 0; attenuation capped at 1e4', scene: { lights: [light({ position: [0, 0, 1], attenuation: [0, 0, 1] })] }, expect: 'image' },
  { name: 'light just above the surface (d = 1e-4), 1/d^2', hazard: '1/d^2 = 1e8', guard: 'attenuation capped at 1e4 (saturates white either way)', scene: { lights: [light({ position: [0, 0, 1.0001], attenuation: [0, 0, 1] })] }, expect: 'image' },
  { name: 'light very far (d = 1e4)', hazard: 'd^2 = 1e8: past mediump\'s range (in length() and in the attenuation)', guard: 'the distance is taken in a space scaled by the largest component, the attenuation in Horner form a + d (b + c d)', scene: { lights: [light({ position: [0, 0, 1e4], attenuation: [0, 0, 1e-8] })] }, expect: 'image', mediump: 'fine' },
  { name: 'attenuation [0, 0, 0]', hazard: '1 / 0 everywhere', guard: 'rejected by the scene reader', scene: { lights: [light({ attenuation: [0, 0, 0] })] }, expect: { error: /lights\[0\]\.attenuation: \[0, 0, 0\] divides by zero/ } },
  { name: 'spot exponent 0', hazard: 'cos^0 = 1 inside: a hard-edged cone; pow(0, 0) at its rim', guard: 'no pow where cos <= 0', scene: { lights: [spot({ exponent: 0 })] }, expect: 'image' },
  { name: 'spot exponent 1e4', hazard: 'cos^1e4 underflows to 0 off the axis', guard: 'underflow to 0 is the right answer', scene: { lights: [spot({ exponent: 1e4 })] }, expect: 'image', dark: true },
  { name: 'spot cutoff 0 degrees', hazard: 'an empty cone: cos >= 1 only on the axis', guard: 'none needed: dark but finite', scene: { lights: [spot({ cutoff: 0 })] }, expect: 'image', dark: true },
  { name: 'spot cutoff 180 degrees', hazard: 'cos(180) = -1: the whole sphere of directions', guard: 'cos > 0 also required, so the back half is dark', scene: { lights: [spot({ cutoff: 180 })] }, expect: 'image' },
  { name: 'directional light of zero length', hazard: 'normalize(0) is NaN', guard: 'rejected by the scene reader', scene: { lights: [{ type: 'directional', direction: [0, 0, 0] }] }, expect: { error: /lights\[0\]\.direction: the zero vector/ } },
  // Material
  { name: 'shininess 0', hazard: 'pow(0, 0) is undefined in GLSL ES', guard: 'no pow where r.v <= 0', scene: { material: { alpha: 0 } }, expect: 'image' },
  { name: 'shininess 1e-3', hazard: 'a highlight over the whole lit side', guard: 'none needed', scene: { material: { alpha: 1e-3 } }, expect: 'image' },
  { name: 'shininess 1e4', hazard: 'pow underflows to 0 except at the exact peak', guard: 'none needed (the peak can fall between pixels)', scene: { material: { alpha: 1e4 } }, expect: 'image' },
  { name: 'ks = 0', hazard: 'none: the specular code is not even compiled', guard: 'SPECULAR 0', scene: { material: { ks: [0, 0, 0] } }, expect: 'image' },
  { name: 'intensities above 1', hazard: 'the sum exceeds 1', guard: 'clamped once, after the sum', scene: { lights: [light({ Id: [5, 5, 5], Is: [5, 5, 5] })] }, expect: 'image' },
  { name: 'negative intensity', hazard: 'negative light is not physical', guard: 'rejected by the scene reader', scene: { lights: [light({ Id: [1, -1, 1] })] }, expect: { error: /lights\[0\]\.Id\[1\]: must be >= 0/ } },
  // Camera
  { name: 'look-at with eye = at', hazard: 'n = 0 / 0 (gl-matrix silently returns the identity)', guard: 'rejected with a message', scene: { camera: { eye: [1, 1, 1], at: [1, 1, 1] } }, expect: { error: /camera\.eye: eye and at are the same point/ } },
  { name: 'up parallel to the view direction', hazard: 'u = up x n = 0', guard: 'rejected with a message', scene: { camera: { eye: [0, 5, 0], at: [0, 0, 0], up: [0, 1, 0] } }, expect: { error: /camera\.up: up is parallel/ } },
  { name: 'zero-length up', hazard: 'u = 0 x n', guard: 'rejected with a message', scene: { camera: { up: [0, 0, 0] } }, expect: { error: /camera\.up: up is the zero vector/ } },
  { name: 'up nearly parallel (1e-3 rad)', hazard: 'u = up x n is short: a large relative error in its direction', guard: 'normalized in float64; accepted above 1e-6 rad', scene: { camera: { eye: [0, 3, 0.003], at: [0, 0, 0], up: [0, 1, 0] } }, expect: 'image' },
  { name: 'up within 1e-8 rad of the view direction', hazard: 'the roll is numerically undefined', guard: 'rejected below 1e-6 rad', scene: { camera: { eye: [0, 3, 3e-8], at: [0, 0, 0], up: [0, 1, 0] } }, expect: { error: /camera\.up: up is parallel/ } },
  { name: 'orthographic box of width 1e-6', hazard: 'a huge projection scale', guard: 'none needed: a zoomed-in finite image', scene: { camera: { projection: { type: 'orthographic', left: -5e-7, right: 5e-7, bottom: -5e-7, top: 5e-7, near: 0.1, far: 10 } } }, expect: 'image' },
  // Viewports
  { name: '1 x 1 viewport', hazard: 'aspect 1, one fragment', guard: 'none needed', scene: {}, size: [1, 1], expect: 'image' },
  { name: '4096 x 4096 viewport', hazard: 'a 64 MB drawing buffer', guard: 'none needed', scene: {}, size: [4096, 4096], expect: 'image' },
];
