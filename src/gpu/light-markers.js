// Where the lights are: line segments (pairs of world-space points, with a colour per point)
// for each light of a scene. A point light is a small 3-axis cross; a spot is a cross, its axis
// and its cone at the cutoff angle (or at 45 degrees when it has no cutoff, drawn dashed-short);
// a directional light is an arrow towards the origin along the way it travels. Ambient lights
// have no place. Pure: returns { positions, colors, count } as Float32Arrays.

const SEGMENTS = 24;

export function lightMarkers(lights, { size = 0.05, coneLength = 0.8 } = {}) {
  const p = [];
  const c = [];
  const line = (a, b, color) => { p.push(...a, ...b); c.push(...color, ...color); };
  const cross = (o, s, color) => {
    for (let k = 0; k < 3; k++) {
      const a = [...o], b = [...o];
      a[k] -= s; b[k] += s;
      line(a, b, color);
    }
  };
  for (const L of lights) {
    const color = L.Id ? L.Id.map((x) => 0.4 + 0.6 * Math.min(1, x)) : [1, 1, 1];
    if (L.type === 'point') cross(L.position, size, color);
    if (L.type === 'spot') {
      cross(L.position, size, color);
      const u = normalize(L.direction);
      const tip = L.position.map((x, k) => x + coneLength * u[k]);
      line(L.position, tip, color);
      const half = Math.min(L.cutoff, 89) * (Math.PI / 180);
      const angle = L.cutoff >= 180 ? Math.PI / 4 : half;
      // An orthonormal frame (u, a, b) around the axis.
      const a = normalize(Math.abs(u[0]) < 0.9 ? cross3(u, [1, 0, 0]) : cross3(u, [0, 1, 0]));
      const b = cross3(u, a);
      const r = coneLength * Math.tan(angle);
      const rim = [];
      for (let k = 0; k <= SEGMENTS; k++) {
        const t = (2 * Math.PI * k) / SEGMENTS;
        rim.push(tip.map((x, i) => x + r * (Math.cos(t) * a[i] + Math.sin(t) * b[i])));
      }
      for (let k = 0; k < SEGMENTS; k++) line(rim[k], rim[k + 1], color);
      for (let k = 0; k < SEGMENTS; k += SEGMENTS / 4) line(L.position, rim[k], color);
    }
    if (L.type === 'directional') {
      const u = normalize(L.direction);
      const from = u.map((x) => -1.6 * x);
      const to = u.map((x) => -1.1 * x);
      line(from, to, color);
      const a = normalize(Math.abs(u[0]) < 0.9 ? cross3(u, [1, 0, 0]) : cross3(u, [0, 1, 0]));
      for (const s of [1, -1]) line(to, to.map((x, i) => x - 0.12 * u[i] + s * 0.06 * a[i]), color);
    }
  }
  return { positions: new Float32Array(p), colors: new Float32Array(c), count: p.length / 3 };
}

function normalize(v) {
  const l = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / l, v[1] / l, v[2] / l];
}

function cross3(a, b) {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
