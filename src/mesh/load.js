// From a scene's mesh entry to a mesh { positions, cells }.
// `readText(path)` fetches an OBJ file's text: the CLI reads the disk, the app its bundle.
import { sphere } from './sphere.js';
import { torus } from './torus.js';
import { ellipsoid } from './ellipsoid.js';
import { teapotFromPatches } from './teapot.js';
import { cube } from './cube.js';
import { teapot, bunny } from './models.js';
import { parseOBJ } from './obj.js';
import { fitUnitSphere } from './fit.js';

export async function loadMesh(spec, { readText } = {}) {
  let mesh;
  if (spec.obj !== undefined) {
    if (!readText) throw new Error(`cannot read ${spec.obj}: no file reader was given`);
    // parseOBJ merges repeated positions itself (exactly, as weld(mesh, { tolerance: 0 }) did
    // here before); its warnings and welded count ride along on the mesh.
    mesh = parseOBJ(await readText(spec.obj), { source: spec.obj });
  } else if (spec.shape === 'sphere') {
    mesh = sphere({ segments: spec.segments, rings: spec.rings, radius: spec.radius });
  } else if (spec.shape === 'cube') {
    mesh = cube();
  } else if (spec.shape === 'torus') {
    mesh = torus({ radius: spec.radius, tube: spec.tube, segments: spec.segments, sides: spec.sides });
  } else if (spec.shape === 'ellipsoid') {
    mesh = ellipsoid({ radii: spec.radii, segments: spec.segments, rings: spec.rings });
  } else if (spec.shape === 'teapot') {
    mesh = spec.tessellation ? teapotFromPatches({ tessellation: spec.tessellation }) : await teapot();
  } else if (spec.shape === 'bunny') {
    mesh = await bunny();
  } else {
    throw new Error(`unknown mesh: ${JSON.stringify(spec)}`);
  }
  return spec.fit ? fitUnitSphere(mesh) : mesh;
}
