// The cube [-1, 1]^3 (it circumscribes the unit sphere), welded: 8 corners, 12 triangles,
// counter-clockwise seen from outside. Welded means its smooth vertex normals are the
// averages of the faces at each corner (the lecture's recipe); flat shading un-welds it.

const CORNERS = [
  -1, -1, -1,  1, -1, -1,  1, 1, -1,  -1, 1, -1, // z = -1: 0 1 2 3
  -1, -1, 1,   1, -1, 1,   1, 1, 1,   -1, 1, 1,  // z = +1: 4 5 6 7
];

// Two triangles per face, each face's quad listed counter-clockwise from outside.
const FACES = [
  4, 5, 6, 4, 6, 7, // +z
  1, 0, 3, 1, 3, 2, // -z
  5, 1, 2, 5, 2, 6, // +x
  0, 4, 7, 0, 7, 3, // -x
  7, 6, 2, 7, 2, 3, // +y
  0, 1, 5, 0, 5, 4, // -y
];

export function cube() {
  return { positions: new Float32Array(CORNERS), cells: new Uint32Array(FACES) };
}
