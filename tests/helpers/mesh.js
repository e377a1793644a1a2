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
