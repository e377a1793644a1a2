// The difference map's worker: the exact reference (src/reference: pure modules, no shader text)
// and the heat map, computed off the page's main thread. Messages:
//   { type: 'mesh', id, mesh: { positions, cells, normals, closed } }          (buffers transferred)
//   { type: 'difference', job, key, what, width, height, a, b | null, reference: { scene, meshId } | null }
// Answers { type: 'progress', job, stage } and { type: 'result', job, key, image, max, mean,
// differing, scale, ms, referenceMs } (image transferred), or { type: 'error', job, message }.
// Requests that arrive while one is computed replace each other: only the newest is done.
import { referenceImage } from '../reference/reference.js';
import { differenceHeatmap } from './heatmap.js';

const meshes = new Map();
let reference = null; // { key, image }: the last exact reference, kept while the scene stays
let latest = null;
let scheduled = false;

self.onmessage = ({ data }) => {
  if (data.type === 'mesh') {
    meshes.clear(); // one mesh on screen at a time
    meshes.set(data.id, data.mesh);
    return;
  }
  latest = data;
  if (!scheduled) {
    scheduled = true;
    setTimeout(run, 0);
  }
};

function run() {
  scheduled = false;
  const m = latest;
  latest = null;
  if (!m) return;
  const t0 = performance.now();
  let referenceMs = 0;
  try {
    const { width, height } = m;
    const a = { width, height, data: new Uint8Array(m.a) };
    let b;
    if (m.reference) {
      const refKey = JSON.stringify([m.reference.scene, m.reference.meshId, width, height]);
      if (reference?.key !== refKey) {
        self.postMessage({ type: 'progress', job: m.job, stage: 'reference' });
        const t = performance.now();
        reference = { key: refKey, image: referenceImage(m.reference.scene, meshes.get(m.reference.meshId) ?? null, { width, height }) };
        referenceMs = performance.now() - t;
      }
      b = reference.image;
    } else {
      b = { width, height, data: new Uint8Array(m.b) };
    }
    const heat = differenceHeatmap(a, b);
    const image = heat.image.data.buffer;
    self.postMessage({ type: 'result', job: m.job, key: m.key, what: m.what, width, height, image, max: heat.max, mean: heat.mean, differing: heat.differing, scale: heat.scale, ms: performance.now() - t0, referenceMs }, [image]);
  } catch (err) {
    self.postMessage({ type: 'error', job: m.job, message: `${err.name ?? 'Error'}: ${err.message}` });
  }
}
