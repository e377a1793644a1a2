// Mesh checks shared by the unit tests.

/** Every edge of a closed, consistently oriented mesh is used exactly twice, once each way. */
export function edgeReport(cells) {
  const directed = new Map();
  for (let c = 0; c < cells.length; c += 3) {
    for (let k = 0; k < 3; k++) {
      const key = `${cells[c + k]}>${cells[c + ((k + 1) % 3)]}`;
      directed.set(key, (directed.get(key) ?? 0) + 1);
    }
  }
  let unmatched = 0, repeated = 0;
  for (const [key, n] of directed) {
    const [a, b] = key.split('>');
    if (n > 1) repeated++;
    if (!directed.has(`${b}>${a}`)) unmatched++;
  }
  return { unmatched, repeated };
}

/**
 * A UV sphere as many generators and exporters write it: a (rings + 1) x (segments + 1) grid
 * of vertices, so each pole is repeated segments + 1 times and the seam twice, and every quad
 * split in two, so each pole band has a zero-area triangle per quad. Counter-clockwise from
 * outside. `bands` (default all) keeps only the first bands from the north pole: rings / 2 is
 * the open northern hemisphere.
 */
export function exportedSphere({ segments = 16, rings = 8, bands = rings } = {}) {
  const positions = [];
  for (let i = 0; i <= bands; i++) {
    const theta = (Math.PI * i) / rings;
    for (let j = 0; j <= segments; j++) {
      const phi = (2 * Math.PI * j) / segments;
      positions.push(Math.sin(theta) * Math.sin(phi), Math.cos(theta), Math.sin(theta) * Math.cos(phi));
    }
  }
  const cells = [];
  const at = (i, j) => i * (segments + 1) + j;
  for (let i = 0; i < bands; i++) {
    for (let j = 0; j < segments; j++) {
      cells.push(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return { positions: new Float32Array(positions), cells: new Uint32Array(cells) };
}
