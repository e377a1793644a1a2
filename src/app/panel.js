// The lil-gui panel: every control edits the scene object in place and asks for a redraw;
// the mesh controls ask for a new mesh; adding or removing a light rebuilds the light folders.
// lil-gui writes colour arrays [r, g, b] in place. View options live in `view`.
import GUI from 'lil-gui';
import { SHADING_MODES, LIGHT_TYPES, SPECULAR_MODELS, WEIGHTINGS } from '../scene.js';
import { MAX_LIGHTS } from '../program-features.js';
import { ELLIPSOID_RADII } from '../mesh/ellipsoid.js';


// What the canvas shows: one view, or several side by side with one shared camera.
export const VIEW_LAYOUTS = Object.freeze({
  single: ['scene'],
  'flat | Gouraud': ['flat', 'gouraud'],
  'Gouraud | Phong': ['gouraud', 'phong'],
  'flat | Gouraud | Phong': ['flat', 'gouraud', 'phong'],
  'Phong | Blinn-Phong (4α)': ['phong-specular', 'blinn-specular'],
});
// The difference map: off, or |A - B| between two shading modes (the pitfalls apply to A).
export const DIFFERENCES = Object.freeze(['off', 'mode vs exact reference', 'Gouraud vs Phong', 'flat vs Phong', 'flat vs Gouraud', 'with pitfalls vs without']);

// A new light of each type, placed where it shows on the default view.
export function newLight(type) {
  switch (type) {
    case 'ambient': return { type, Ia: [0.1, 0.1, 0.1] };
    case 'spot': return { type, position: [0.8, 0.8, 1.2], direction: [-0.6, -0.6, -1], exponent: 10, cutoff: 25, Ia: [0, 0, 0], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0, 0] };
    case 'directional': return { type, direction: [-1, -1, -1], Id: [0.5, 0.5, 0.5], Is: [0.5, 0.5, 0.5] };
    default: return { type: 'point', position: [1, 1, 1.5], Ia: [0, 0, 0], Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation: [1, 0, 0] };
  }
}

function vectorControls(folder, vec, label, min, max, onChange) {
  ['x', 'y', 'z'].forEach((axis, i) => folder.add(vec, String(i), min, max, 0.01).name(`${label}.${axis}`).onChange(onChange));
}

export function buildPanel({ scene, view, meshChoices, onChange, onMeshChange, onNormalsChange, onOpenFile, onLightsChange, onResetCamera, onSelectLight, onScreenshot, onHelp, onAuto }) {
  const gui = new GUI({ title: 'Shading lab' });
  const changed = () => onChange();

  const meshName = (spec) => (spec.obj ?? (spec.shape === 'teapot' && spec.tessellation ? 'teapot (Bézier patches)' : spec.shape));
  const meshState = {
    mesh: meshName(scene.mesh),
    segments: scene.mesh.segments ?? 32,
    rings: scene.mesh.rings ?? 16,
    tessellation: scene.mesh.tessellation ?? 8,
  };
  const meshFolder = gui.addFolder('Mesh');
  let meshCtl = meshFolder.add(meshState, 'mesh', meshChoices).name('mesh');
  const segCtl = meshFolder.add(meshState, 'segments', 3, 256, 1).name('segments');
  const ringCtl = meshFolder.add(meshState, 'rings', 2, 128, 1).name('rings');
  const tessCtl = meshFolder.add(meshState, 'tessellation', 1, 32, 1).name('patch tessellation');
  const showShapeControls = () => {
    const rings = ['sphere', 'ellipsoid'].includes(meshState.mesh);
    segCtl.show(rings || meshState.mesh === 'torus');
    ringCtl.show(rings);
    tessCtl.show(meshState.mesh === 'teapot (Bézier patches)');
  };
  const meshSpec = () => {
    const m = meshState.mesh;
    if (m === 'sphere') return { shape: 'sphere', segments: meshState.segments, rings: meshState.rings, radius: 1, fit: false };
    if (m === 'ellipsoid') return { shape: 'ellipsoid', radii: [...ELLIPSOID_RADII], segments: meshState.segments, rings: meshState.rings, fit: false };
    if (m === 'torus') return { shape: 'torus', radius: 1, tube: 0.25, segments: meshState.segments, sides: Math.max(3, Math.round(meshState.segments / 2)), fit: false };
    if (m === 'teapot (Bézier patches)') return { shape: 'teapot', tessellation: meshState.tessellation, fit: true };
    if (m.endsWith('.obj')) return { obj: m, fit: true };
    return { shape: m, fit: m === 'teapot' || m === 'bunny' };
  };
  const requestMesh = () => { showShapeControls(); onMeshChange(meshSpec()); };
  meshCtl.onChange(requestMesh);
  segCtl.onFinishChange(requestMesh);
  ringCtl.onFinishChange(requestMesh);
  tessCtl.onFinishChange(requestMesh);
  showShapeControls();
  meshFolder.add({ open: onOpenFile }, 'open').name('open an OBJ file… (or drop one)');
  // Normals: the lecture's average or a weighted one, and hard edges past a crease angle.
  const normalsState = { hardEdges: scene.normals.creaseAngle !== null, creaseAngle: scene.normals.creaseAngle ?? 30 };
  meshFolder.add(scene.normals, 'weighting', WEIGHTINGS).name('vertex normal weights').onChange(() => onNormalsChange());
  const hardCtl = meshFolder.add(normalsState, 'hardEdges').name('hard edges (crease)');
  const creaseCtl = meshFolder.add(normalsState, 'creaseAngle', 1, 179, 1).name('crease angle (deg)');
  const applyCrease = () => { scene.normals.creaseAngle = normalsState.hardEdges ? normalsState.creaseAngle : null; creaseCtl.enable(normalsState.hardEdges); onNormalsChange(); };
  hardCtl.onChange(applyCrease);
  creaseCtl.onFinishChange(applyCrease);
  creaseCtl.enable(normalsState.hardEdges);
  meshFolder.add(view, 'normalLines', ['none', 'face', 'vertex', 'both']).name('draw normals').onChange(changed);

  gui.add(scene, 'shading', SHADING_MODES).name('shading').onChange(changed);

  const tf = gui.addFolder('Transform');
  // A non-uniform scale is what makes M^-T differ from M: try it with the "normals by M" pitfall.
  ['x', 'y', 'z'].forEach((axis, i) => tf.add(scene.transform.scale, String(i), 0.1, 3, 0.01).name(`scale.${axis}`).onChange(changed));
  ['x', 'y', 'z'].forEach((axis, i) => tf.add(scene.transform.rotate, String(i), -180, 180, 1).name(`rotate.${axis} (deg)`).onChange(changed));
  tf.close();

  const mat = gui.addFolder('Material');
  mat.addColor(scene.material, 'ka').name('ka (ambient)').onChange(changed);
  mat.addColor(scene.material, 'kd').name('kd (diffuse)').onChange(changed);
  mat.addColor(scene.material, 'ks').name('ks (specular)').onChange(changed);
  const alphaCtl = mat.add(scene.material, 'alpha', 0.5, 1024, 0.5).name('α (shininess)').onChange(changed);
  mat.add(scene.material, 'specular', SPECULAR_MODELS).name('specular model').onChange(changed);
  // Blinn-Phong's n.h falls off about half as fast as Phong's r.v: 4α gives a similar highlight.
  mat.add({ x4: () => { scene.material.alpha = Math.min(1024, scene.material.alpha * 4); alphaCtl.updateDisplay(); changed(); } }, 'x4').name('α × 4 (Phong α → Blinn-Phong)');
  mat.add({ d4: () => { scene.material.alpha = Math.max(0.5, scene.material.alpha / 4); alphaCtl.updateDisplay(); changed(); } }, 'd4').name('α ÷ 4 (Blinn-Phong → Phong α)');

  const lightsFolder = gui.addFolder('Lights');
  const adder = { type: 'point' };
  lightsFolder.add(adder, 'type', LIGHT_TYPES).name('new light type');
  const addCtl = lightsFolder.add({ add: () => {
    if (scene.lights.length >= MAX_LIGHTS) return;
    scene.lights.push(newLight(adder.type));
    rebuildLights();
    onLightsChange();
  } }, 'add').name('add light');
  let lightFolders = [];
  function rebuildLights() {
    lightFolders.forEach((f) => f.destroy());
    lightFolders = scene.lights.map((L, k) => {
      const f = lightsFolder.addFolder(`${k + 1}: ${L.type}`);
      const lightChanged = () => { onSelectLight(k); onLightsChange(); };
      if (L.position) vectorControls(f, L.position, 'p0 (world)', -5, 5, lightChanged);
      if (L.direction) vectorControls(f, L.direction, L.type === 'spot' ? 'u, axis' : 'direction of travel', -1, 1, lightChanged);
      if (L.type === 'spot') {
        f.add(L, 'exponent', 0, 200, 0.5).name('e (cos^e)').onChange(lightChanged);
        f.add(L, 'cutoff', 0, 180, 0.5).name('cutoff (degrees)').onChange(lightChanged);
      }
      if (L.Ia) f.addColor(L, 'Ia').name('Ia').onChange(lightChanged);
      if (L.Id) f.addColor(L, 'Id').name('Id').onChange(lightChanged);
      if (L.Is) f.addColor(L, 'Is').name('Is').onChange(lightChanged);
      if (L.attenuation) ['a', 'b', 'c'].forEach((name, i) => f.add(L.attenuation, String(i), 0, 4, 0.01).name(`attenuation ${name}`).onChange(lightChanged));
      f.add({ remove: () => {
        scene.lights.splice(k, 1);
        rebuildLights();
        onLightsChange();
      } }, 'remove').name('remove this light');
      f.domElement.addEventListener('pointerdown', () => onSelectLight(k));
      return f;
    });
    addCtl.enable(scene.lights.length < MAX_LIGHTS);
  }
  rebuildLights();

  const cam = gui.addFolder('Camera');
  ['x', 'y', 'z'].forEach((axis, i) => cam.add(scene.camera.eye, String(i), -20, 20, 0.01).name(`eye.${axis}`).listen().onChange(changed));
  ['x', 'y', 'z'].forEach((axis, i) => cam.add(scene.camera.at, String(i), -5, 5, 0.01).name(`at.${axis}`).listen().onChange(changed));
  if (scene.camera.projection.type === 'perspective') cam.add(scene.camera.projection, 'fovy', 5, 150, 1).name('fovy (degrees)').onChange(changed);
  cam.add({ reset: onResetCamera }, 'reset').name('reset camera');
  cam.close();

  const viewFolder = gui.addFolder('View');
  viewFolder.add(view, 'layout', Object.keys(VIEW_LAYOUTS)).name('views').onChange(changed);
  viewFolder.add(view, 'difference', DIFFERENCES).name('difference map').onChange(changed);
  viewFolder.add(view, 'markers').name('light markers').onChange(changed);
  viewFolder.add(view, 'glsl').name('show generated GLSL').onChange(changed);
  viewFolder.add(view, 'plots').name('falloff plots').onChange(changed);
  viewFolder.addColor(scene, 'background').name('background').onChange(changed);
  viewFolder.add({ save: onScreenshot }, 'save').name('save PNG (s)');
  viewFolder.add({ help: onHelp }, 'help').name('keyboard shortcuts (?)');

  // Auto: the cheapest mode (and, for a sphere, tessellation) within an error budget, measured.
  const auto = gui.addFolder('Auto');
  auto.add(view, 'budget', 0.5, 20, 0.5).name('error budget (/255, p99)');
  auto.add({ choose: onAuto }, 'choose').name('choose the cheapest');
  auto.close();

  // The lecture's warnings, switched on to see what they do (the difference map shows how much).
  const pit = gui.addFolder('Pitfalls');
  pit.add(view.pitfalls, 'noRenormalize').name('no renormalization (Phong)').onChange(changed);
  pit.add(view.pitfalls, 'modelMatrixNormals').name('normals by M, not M^-T').onChange(changed);
  pit.add(view.pitfalls, 'noMax').name('no max(cos θ, 0)').onChange(changed);
  pit.add(view.pitfalls, 'noSpecularGuard').name('no cos θ > 0 guard').onChange(changed);
  pit.close();

  return {
    gui,
    /** Put the mesh selector back (after a mesh failed to load). */
    setMesh(spec) {
      meshState.mesh = meshName(spec);
      if (spec.segments) meshState.segments = spec.segments;
      if (spec.rings) meshState.rings = spec.rings;
      if (spec.tessellation) meshState.tessellation = spec.tessellation;
      meshCtl.updateDisplay(); segCtl.updateDisplay(); ringCtl.updateDisplay(); tessCtl.updateDisplay();
      showShapeControls();
    },
    /** Add a user's file to the mesh choices (after it loaded). */
    addMeshChoice(name) {
      if (!meshChoices.includes(name)) meshChoices.push(name);
      meshCtl = meshCtl.options(meshChoices).name('mesh').onChange(requestMesh);
      meshState.mesh = name;
      meshCtl.updateDisplay();
    },
    refresh() { gui.controllersRecursive().forEach((c) => c.updateDisplay()); },
    destroy() { gui.destroy(); },
  };
}
