// From a scene's mesh entry to a mesh { positions, cells } and what is known about it.
// `readText(path)` fetches an OBJ file's text: the CLI reads the disk, the app its bundle.
//
// Besides positions and cells the mesh carries what src/mesh/prepare.js (withNormals) and the
// captions need: `warnings` and `warningCount` (the OBJ reader's, plus one for an inside-out
// mesh), `fileNormals` and `normalCount` (an OBJ's `vn`), `analyticNormals` (a built-in shape
// with a closed-form normal: its true normal at each vertex), and for an OBJ `winding`
// ({ winding, closed, volume, flipped, warning }, from winding.js orient: a closed mesh whose
// signed volume is negative is turned counter-clockwise under mesh.winding "auto") and
// `closed` (whether the renderer may cull back faces).
import { sphere } from './sphere.js';
import { torus } from './torus.js';
import { ellipsoid } from './ellipsoid.js';
import { teapotFromPatches } from './teapot.js';
import { cube } from './cube.js';
import { tetrasphere } from './tetrasphere.js';
import { teapot, bunny } from './models.js';
import { parseOBJ } from './obj.js';
import { fitUnitSphere } from './fit.js';
import { analyticNormal } from './analytic.js';
import { orient, flipCells } from './winding.js';

export async function loadMesh(spec, { readText } = {}) {
  let mesh;
  if (spec.obj !== undefined) {
    if (!readText) throw new Error(`cannot read ${spec.obj}: no file reader was given`);
    // parseOBJ merges repeated positions itself (exactly, as weld(mesh, { tolerance: 0 }) did
    // here before); its warnings and welded count ride along on the mesh.
    mesh = orientOBJ(parseOBJ(await readText(spec.obj), { source: spec.obj }), spec.winding ?? 'auto');
  } else if (spec.shape === 'sphere') {
    mesh = sphere({ segments: spec.segments, rings: spec.rings, radius: spec.radius });
  } else if (spec.shape === 'cube') {
    mesh = cube();
  } else if (spec.shape === 'torus') {
    mesh = torus({ radius: spec.radius, tube: spec.tube, segments: spec.segments, sides: spec.sides });
  } else if (spec.shape === 'ellipsoid') {
    mesh = ellipsoid({ radii: spec.radii, segments: spec.segments, rings: spec.rings });
  } else if (spec.shape === 'tetrasphere') {
    mesh = tetrasphere({ subdivisions: spec.subdivisions });
  } else if (spec.shape === 'teapot') {
    mesh = spec.tessellation ? teapotFromPatches({ tessellation: spec.tessellation }) : await teapot();
  } else if (spec.shape === 'bunny') {
    mesh = await bunny();
  } else {
    throw new Error(`unknown mesh: ${JSON.stringify(spec)}`);
  }
  if (spec.obj === undefined) {
    // The true normal, before fitting: fitting moves and scales uniformly, which keeps normals.
    const normalAt = analyticNormal(spec);
    if (normalAt) mesh = { ...mesh, analyticNormals: analyticNormals(mesh.positions, normalAt) };
  }
  // Fitting changes the positions only: everything else the mesh carries stays.
  return spec.fit ? { ...mesh, positions: fitUnitSphere(mesh).positions } : mesh;
}

// Turn an OBJ counter-clockwise as mesh.winding says; the file's normals follow their corners.
function orientOBJ(parsed, winding) {
  const { mesh, info } = orient(parsed, winding);
  // `closed` is the welded mesh's: the renderer culls back faces by it, and the vertices split
  // for the file's normals or for creases leave the surface as closed as it was.
  const out = { ...mesh, winding: info, closed: info.closed };
  if (info.flipped && parsed.fileNormals) out.fileNormals = { values: parsed.fileNormals.values, corners: flipCells(parsed.fileNormals.corners) };
  if (info.warning) {
    out.warnings = [...parsed.warnings, info.warning];
    out.warningCount = parsed.warningCount + 1;
  }
  return out;
}

function analyticNormals(positions, normalAt) {
  const out = new Float32Array(positions.length);
  const n = new Float64Array(3);
  for (let o = 0; o < positions.length; o += 3) {
    normalAt(positions[o], positions[o + 1], positions[o + 2], n);
    out[o] = n[0]; out[o + 1] = n[1]; out[o + 2] = n[2];
  }
  return out;
}
