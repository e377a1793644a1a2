// The app's CPU meshes: loaded from a scene's mesh entry (cached, so Back and Forward do not
// reload), then prepared for the scene's normals (weighting, creases). The prepared mesh is what
// the GPU upload, the probe, the overlays, the reference worker and Auto all read:
// { positions, cells, normals, faceNormals, closed, bounds, counts, notes }.
import { loadMesh } from '../mesh/load.js';
import { withNormals } from '../mesh/prepare.js';
import { faceNormals } from '../mesh/normals.js';
import { isClosed } from '../mesh/closed.js';
import { analyticNormal } from '../mesh/analytic.js';
import { normalError } from '../mesh/normal-error.js';
import { boundsOf } from './navigate.js';

const RAW_CACHE = 6;
const key = (spec) => JSON.stringify(spec);

/**
 * How far the normals Phong interpolates are from the true normal across the faces: the
 * largest angle (degrees) between the renormalized blend of a triangle's vertex normals and the
 * shape's normal at the same point, over the centroid and the edge midpoints of every triangle
 * (the vertices are normalError's; the caption reports the larger of the two).
 */
function faceNormalError(positions, cells, normals, normalAt) {
  const SAMPLES = [[1 / 3, 1 / 3, 1 / 3], [0.5, 0.5, 0], [0, 0.5, 0.5], [0.5, 0, 0.5]];
  const t = [0, 0, 0];
  let max = 0;
  for (let c = 0; c < cells.length; c += 3) {
    const a = cells[c] * 3, b = cells[c + 1] * 3, e = cells[c + 2] * 3;
    for (const [wa, wb, we] of SAMPLES) {
      const x = wa * positions[a] + wb * positions[b] + we * positions[e];
      const y = wa * positions[a + 1] + wb * positions[b + 1] + we * positions[e + 1];
      const z = wa * positions[a + 2] + wb * positions[b + 2] + we * positions[e + 2];
      const nx = wa * normals[a] + wb * normals[b] + we * normals[e];
      const ny = wa * normals[a + 1] + wb * normals[b + 1] + we * normals[e + 1];
      const nz = wa * normals[a + 2] + wb * normals[b + 2] + we * normals[e + 2];
      normalAt(x, y, z, t);
      const cx = ny * t[2] - nz * t[1], cy = nz * t[0] - nx * t[2], cz = nx * t[1] - ny * t[0];
      const deg = (Math.atan2(Math.hypot(cx, cy, cz), nx * t[0] + ny * t[1] + nz * t[2]) * 180) / Math.PI;
      if (deg > max) max = deg;
    }
  }
  return max;
}

// What the caption says of a mesh: welded and split vertices, how far its normals are from the
// true ones (for shapes that have a closed form), and the reader's warnings.
function notesOf(mesh, spec, normals) {
  const parts = [];
  if (mesh.welded) parts.push(`${mesh.welded} welded`);
  if (mesh.split) parts.push(`${mesh.split} split at creases`);
  const truth = analyticNormal(spec);
  if (truth && !spec.fit) {
    const e = normalError(mesh.normals, mesh.positions, truth);
    const across = faceNormalError(mesh.positions, mesh.cells, mesh.normals, truth);
    parts.push(`${normals.source === 'computed' ? `${normals.weighting} normals` : `${normals.source} normals`} off the true one: ${e.mean.toFixed(3)}° mean, ${e.max.toFixed(3)}° max at the vertices, ${Math.max(e.max, across).toFixed(3)}° max across the faces`);
  }
  if (mesh.warningCount) {
    const [w] = mesh.warnings;
    parts.push(`${mesh.warningCount} warning${mesh.warningCount === 1 ? '' : 's'} (first: ${w.line != null ? `line ${w.line}: ` : ''}${w.reason})`);
  }
  return parts;
}

export function createMeshes({ readText }) {
  const raws = new Map(); // spec key -> raw mesh (most recent last)
  let current = null;
  let nextId = 1;

  return {
    /** Load (or find) the raw mesh of a mesh entry; rejects with the reader's error. */
    async load(spec) {
      const k = key(spec);
      let raw = raws.get(k);
      if (!raw) raw = await loadMesh(spec, { readText });
      raws.delete(k);
      raws.set(k, raw);
      while (raws.size > RAW_CACHE) raws.delete(raws.keys().next().value);
      return raw;
    },
    has(spec) { return raws.has(key(spec)); },
    /** The file `name` has new text (opened again, or a scene file's): its meshes are read anew. */
    forget(name) {
      for (const k of raws.keys()) if (JSON.parse(k).obj === name) raws.delete(k);
    },
    /** The prepared mesh for a scene (its mesh must have been loaded); the same object while nothing changed. */
    prepared(scene) {
      const k = `${key(scene.mesh)}|${key(scene.normals)}`;
      const raw = raws.get(key(scene.mesh));
      // The same entry read from a file's new text is a new raw mesh: prepared again.
      if (current?.key === k && (current.raw === raw || !raw)) return current.mesh;
      if (!raw) return current?.mesh ?? null;
      const m = withNormals(raw, scene.normals);
      const mesh = {
        ...m,
        id: nextId++,
        faceNormals: faceNormals(m.positions, m.cells),
        // Closed as loaded: splitting at creases or file normals opens the index, not the surface.
        closed: raw.closed ?? isClosed(raw),
        bounds: boundsOf(m.positions),
        vertexCount: m.positions.length / 3,
        triangleCount: m.cells.length / 3,
        notes: notesOf(m, scene.mesh, scene.normals),
        spec: scene.mesh,
      };
      current = { key: k, raw, mesh };
      return mesh;
    },
    get current() { return current?.mesh ?? null; },
  };
}
