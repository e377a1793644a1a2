// The page behind `npm run bench -- lighting`, part 2: the same sphere and point light drawn by
// the lab's renderer and by three.js MeshPhongMaterial, each on its own canvas of the same size.
import * as THREE from 'three';
import { createRenderer } from '../src/gpu/renderer.js';
import { sphere } from '../src/mesh/sphere.js';
import { readScene } from '../src/scene/scene.js';

const state = {};

window.benchSetup = ({ width, height, segments, rings, contextType = 'webgl', alpha = true, specular = 'blinn-phong', shading = 'phong' }) => {
  const mesh = sphere({ segments, rings });
  // The lab.
  const labCanvas = document.getElementById('lab');
  labCanvas.width = width; labCanvas.height = height;
  const gl = labCanvas.getContext(contextType, { antialias: false, alpha, preserveDrawingBuffer: false });
  const renderer = createRenderer(gl);
  const gpu = renderer.upload(mesh);
  const scene = readScene({
    camera: { eye: [0, 0, 3], at: [0, 0, 0], up: [0, 1, 0], projection: { type: 'perspective', fovy: 45, near: 0.1, far: 100 } },
    material: { ka: [0.2, 0.2, 0.2], kd: [0.6, 0.6, 0.6], ks: [0.5, 0.5, 0.5], alpha: 30, specular },
    lights: [{ type: 'point', position: [2, 2, 3], Ia: [0.1, 0.1, 0.1], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0, 0] }],
    shading,
  });
  const px = new Uint8Array(4);
  state.lab = () => {
    renderer.draw(gpu, scene, { width, height });
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  };

  // three.js: the same positions, indices and normals (so both shade the same vertex normals).
  const threeCanvas = document.getElementById('three');
  // three.js has needed WebGL 2 since r163; the lab runs on WebGL 1. Same canvas size, same GPU.
  const tr = new THREE.WebGLRenderer({ canvas: threeCanvas, antialias: false });
  tr.setSize(width, height, false);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(mesh.positions, 3));
  geometry.setIndex(new THREE.BufferAttribute(mesh.cells, 1));
  geometry.computeVertexNormals();
  const material = new THREE.MeshPhongMaterial({ color: 0x999999, specular: 0x808080, shininess: 30 });
  const tScene = new THREE.Scene();
  tScene.add(new THREE.Mesh(geometry, material));
  const light = new THREE.PointLight(0xcccccc, 1, 0, 0);
  light.position.set(2, 2, 3);
  tScene.add(light);
  tScene.add(new THREE.AmbientLight(0x1a1a1a));
  const camera = new THREE.PerspectiveCamera(45, width / height, 0.1, 100);
  camera.position.set(0, 0, 3);
  camera.lookAt(0, 0, 0);
  const tgl = tr.getContext();
  state.three = () => {
    tr.render(tScene, camera);
    tgl.readPixels(0, 0, 1, 1, tgl.RGBA, tgl.UNSIGNED_BYTE, px);
  };
  return { triangles: mesh.cells.length / 3, threeRevision: THREE.REVISION };
};

window.benchRun = (frames) => {
  const t = { lab: [], three: [] };
  for (let k = 0; k < 3; k++) { state.lab(); state.three(); } // warm up: compile, upload
  for (let k = 0; k < frames; k++) {
    for (const name of ['lab', 'three']) {
      const t0 = performance.now();
      state[name]();
      t[name].push(performance.now() - t0);
    }
  }
  const median = (a) => a.sort((x, y) => x - y)[Math.floor(a.length / 2)];
  return { lab: median(t.lab), three: median(t.three) };
};
