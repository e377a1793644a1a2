// The app's difference map: the accuracy lab's heat map (src/reference/errors.js: black for 0,
// through red and yellow to white at the scale) with the numbers its legend states.
import { heatMap } from '../reference/errors.js';

export function differenceHeatmap(a, b, { scale } = {}) {
  const h = heatMap(a, b, { scale });
  let max = 0, sum = 0, differing = 0;
  for (let k = 0; k < h.delta.length; k++) {
    const d = h.delta[k];
    if (d > max) max = d;
    if (d > 0) differing++;
    sum += d;
  }
  const data = new Uint8ClampedArray(h.data.buffer, h.data.byteOffset, h.data.byteLength);
  return { image: { width: h.width, height: h.height, data }, max, mean: sum / h.delta.length, differing, scale: h.scale };
}
