// The step between loading a mesh and drawing it: the vertex normals the scene asks for, in
// `normals` (what renderer.upload draws with), and the counts the app reports.
//
// normals.source:
//   "file"     the OBJ's own `vn` (mesh.fileNormals, from parseOBJ): a vertex whose corners
//              name different normals is split into one vertex per normal, so a cube with one
//              `vn` per face keeps its hard edges; weighting and creaseAngle are not used.
//   "analytic" the shape's true normal at each vertex (mesh.analyticNormals, from loadMesh).
//   "computed" the scene's weighting of the face normals, after splitting hard edges where
//              the scene gives a crease angle.
// A source the mesh cannot give ("file" for a mesh read without usable `vn`; "analytic" for a
// mesh with no closed form) falls back to "computed": `normalsSource` says what was used and
// `normalsFallback` why; when the file meant to give normals and could not (parseOBJ's
// normalsIssue: a face names an undefined `vn`, ...), that reason joins the mesh's warnings.
import { splitCreases } from './creases.js';
import { weldMap } from './weld.js';
import { vertexNormals, faceNormals } from './normals.js';

export const NORMAL_SOURCES = Object.freeze(['file', 'computed', 'analytic']);

export function withNormals(mesh, { source = 'computed', weighting = 'unweighted', creaseAngle = null } = {}) {
  const welded = mesh.welded ?? 0;
  if (source === 'file' && mesh.fileNormals) {
    const s = splitByFileNormals(mesh.positions, mesh.cells, mesh.fileNormals);
    return { ...mesh, positions: s.positions, cells: s.cells, normals: s.normals, split: s.split, welded, normalsSource: 'file', normalsFallback: null };
  }
  if (source === 'analytic' && mesh.analyticNormals) {
    return { ...mesh, normals: mesh.analyticNormals, split: 0, welded, normalsSource: 'analytic', normalsFallback: null };
  }
  let normalsFallback = null;
  let m = mesh;
  if (source === 'file') {
    normalsFallback = mesh.normalsIssue ? "the file's normals are unusable" : 'the file has none';
    // The reader's reason, once, among the mesh's warnings (the CLI prints them, the app's caption shows them).
    if (mesh.normalsIssue) m = { ...mesh, warnings: [...(mesh.warnings ?? []), mesh.normalsIssue], warningCount: (mesh.warningCount ?? 0) + 1 };
  } else if (source === 'analytic') {
    normalsFallback = 'this mesh has no closed-form normal';
  }
  let split = 0;
  if (creaseAngle !== null && creaseAngle !== undefined) {
    const s = splitCreases(m, { angle: creaseAngle });
    m = { ...m, positions: s.positions, cells: s.cells };
    split = s.split;
  }
  const fn = faceNormals(m.positions, m.cells);
  const normals = vertexNormals(m.positions, m.cells, { weighting, faceNormals: fn });
  return { ...m, normals, split, welded, normalsSource: 'computed', normalsFallback };
}

/**
 * One vertex per distinct (position, file normal) pair: the first pair of vertex v keeps index
 * v (so a mesh whose normals agree at every vertex keeps its arrays' layout), each further one
 * is appended. Normals that repeat a value exactly are one normal, however many `vn` lines
 * spell it. Returns { positions, cells, normals (unit length), split }.
 */
export function splitByFileNormals(positions, cells, { values, corners }) {
  const V = (positions.length / 3) | 0;
  const E = cells.length;
  const { remap, source } = weldMap(values, 0); // remap[vn] = its distinct value's id
  const normalOf = new Int32Array(V + E).fill(-1); // the distinct normal of each output vertex
  const next = new Int32Array(V + E).fill(-1); // the next output vertex at the same position
  const origin = new Uint32Array(V + E);
  let count = V;
  const out = new Uint32Array(E);
  for (let c = 0; c < E; c++) {
    const v = cells[c], n = remap[corners[c]];
    let w = v;
    if (normalOf[v] < 0) {
      normalOf[v] = n;
    } else {
      while (normalOf[w] !== n && next[w] >= 0) w = next[w];
      if (normalOf[w] !== n) {
        const fresh = count++;
        next[w] = fresh; normalOf[fresh] = n; origin[fresh] = v;
        w = fresh;
      }
    }
    out[c] = w;
  }
  const P = new Float32Array(count * 3);
  P.set(positions.subarray(0, V * 3));
  const normals = new Float32Array(count * 3);
  for (let w = 0; w < count; w++) {
    if (w >= V) {
      const o = origin[w] * 3;
      P[w * 3] = positions[o]; P[w * 3 + 1] = positions[o + 1]; P[w * 3 + 2] = positions[o + 2];
    }
    if (normalOf[w] < 0) continue; // a vertex no face uses: no normal
    const s = source[normalOf[w]] * 3;
    const x = values[s], y = values[s + 1], z = values[s + 2];
    const len = Math.sqrt(x * x + y * y + z * z); // > 0: parseOBJ drops files that use a zero vn
    normals[w * 3] = x / len; normals[w * 3 + 1] = y / len; normals[w * 3 + 2] = z / len;
  }
  return { positions: P, cells: out, normals, split: count - V };
}

const WEIGHTING_WORDS = { unweighted: "the lecture's plain average", area: 'area-weighted', angle: 'angle-weighted', max: "Max's weights" };

/**
 * One line for a caption: where the drawn normals come from. `prepared` is withNormals' result
 * (its normalsSource, normalsFallback, split and normalCount), `scene` the scene it was made for.
 */
export function normalsCaption(scene, prepared) {
  const { weighting, creaseAngle } = scene.normals;
  const source = prepared.normalsSource ?? 'computed';
  if (source === 'file') {
    const n = prepared.normalCount ?? 0;
    return `normals from the file (${n} vn${prepared.split ? `; ${prepared.split} vertices split where their faces' normals differ` : ''})`;
  }
  if (source === 'analytic') return `analytic normals: the true normal of the ${scene.mesh.shape ?? 'shape'}${scene.mesh.shape === 'tetrasphere' ? ', p/|p|' : ''}`;
  const how = creaseAngle !== null && creaseAngle !== undefined
    ? `computed normals: smooth by angle, hard edges past ${creaseAngle}° (${WEIGHTING_WORDS[weighting]})`
    : `computed normals: smooth everywhere (${WEIGHTING_WORDS[weighting]})`;
  const plain = weighting === 'unweighted' && (creaseAngle === null || creaseAngle === undefined) ? '' : '; plain average: weighting "unweighted", creaseAngle null';
  return `${how}${prepared.normalsFallback ? `, as ${prepared.normalsFallback}` : ''}${plain}`;
}
