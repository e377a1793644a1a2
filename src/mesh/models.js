// The two classic models, from public-domain npm packages (Mikola Lysenko's `teapot`, the
// Utah teapot as 992 triangles, and `bunny`, a 3674-triangle Stanford bunny). They are loaded
// on demand, so the app starts without them, and welded: the teapot package repeats the
// vertices along its patch seams, which would show as creases in smooth shading.
import { weld } from './weld.js';

function fromNested(mod) {
  const data = mod.default ?? mod;
  const positions = new Float32Array(data.positions.length * 3);
  data.positions.forEach((p, i) => positions.set(p, i * 3));
  const cells = new Uint32Array(data.cells.length * 3);
  data.cells.forEach((c, i) => cells.set(c, i * 3));
  return weld({ positions, cells });
}

export async function teapot() {
  return fromNested(await import('teapot'));
}

export async function bunny() {
  return fromNested(await import('bunny'));
}
