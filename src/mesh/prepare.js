// The step between loading a mesh and drawing it: hard edges split where the scene asks for a
// crease angle, and vertex normals with the scene's weighting. Returns a new mesh with
// `normals` (what renderer.upload draws with) and the counts the app reports.
import { splitCreases } from './creases.js';
import { vertexNormals, faceNormals } from '../normals.js';

export function withNormals(mesh, { weighting = 'unweighted', creaseAngle = null } = {}) {
  let m = mesh;
  let split = 0;
  if (creaseAngle !== null && creaseAngle !== undefined) {
    const s = splitCreases(mesh, { angle: creaseAngle });
    m = { ...mesh, positions: s.positions, cells: s.cells };
    split = s.split;
  }
  const fn = faceNormals(m.positions, m.cells);
  const normals = vertexNormals(m.positions, m.cells, { weighting, faceNormals: fn });
  return { ...m, normals, split, welded: mesh.welded ?? 0 };
}
