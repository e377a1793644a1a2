// The lil-gui panel: every control edits the scene object in place and asks for a redraw;
// the mesh controls ask for a new mesh. lil-gui writes colour arrays [r, g, b] in place.
import GUI from 'lil-gui';
import { SHADING_MODES } from '../scene.js';

export function buildPanel({ scene, meshChoices, onChange, onMeshChange, onResetCamera }) {
  const gui = new GUI({ title: 'Shading lab' });
  const changed = () => onChange();

  const meshState = {
    mesh: scene.mesh.obj ?? scene.mesh.shape,
    segments: scene.mesh.segments ?? 32,
    rings: scene.mesh.rings ?? 16,
  };
  const meshFolder = gui.addFolder('Mesh');
  const meshCtl = meshFolder.add(meshState, 'mesh', meshChoices).name('mesh');
  const segCtl = meshFolder.add(meshState, 'segments', 3, 256, 1).name('segments');
  const ringCtl = meshFolder.add(meshState, 'rings', 2, 128, 1).name('rings');
  const showSphereControls = () => {
    const isSphere = meshState.mesh === 'sphere';
    segCtl.show(isSphere);
    ringCtl.show(isSphere);
  };
  const meshSpec = () => {
    if (meshState.mesh === 'sphere') return { shape: 'sphere', segments: meshState.segments, rings: meshState.rings, radius: 1, fit: false };
    if (meshState.mesh.endsWith('.obj')) return { obj: meshState.mesh, fit: true };
    return { shape: meshState.mesh, fit: meshState.mesh === 'teapot' || meshState.mesh === 'bunny' };
  };
  const requestMesh = () => { showSphereControls(); onMeshChange(meshSpec()); };
  meshCtl.onChange(requestMesh);
  segCtl.onFinishChange(requestMesh);
  ringCtl.onFinishChange(requestMesh);
  showSphereControls();

  gui.add(scene, 'shading', SHADING_MODES).name('shading').onChange(changed);

  const mat = gui.addFolder('Material');
  mat.addColor(scene.material, 'ka').name('ka (ambient)').onChange(changed);
  mat.addColor(scene.material, 'kd').name('kd (diffuse)').onChange(changed);
  mat.addColor(scene.material, 'ks').name('ks (specular)').onChange(changed);
  mat.add(scene.material, 'alpha', 0.5, 256, 0.5).name('α (shininess)').onChange(changed);

  const lightFolders = scene.lights.map((L, k) => {
    const f = gui.addFolder(scene.lights.length > 1 ? `Point light ${k + 1}` : 'Point light');
    ['x', 'y', 'z'].forEach((axis, i) => f.add(L.position, String(i), -5, 5, 0.01).name(`p0.${axis} (world)`).onChange(changed));
    f.addColor(L, 'Ia').name('Ia').onChange(changed);
    f.addColor(L, 'Id').name('Id').onChange(changed);
    f.addColor(L, 'Is').name('Is').onChange(changed);
    ['a', 'b', 'c'].forEach((name, i) => f.add(L.attenuation, String(i), 0, 4, 0.01).name(`attenuation ${name}`).onChange(changed));
    return f;
  });

  const cam = gui.addFolder('Camera');
  ['x', 'y', 'z'].forEach((axis, i) => cam.add(scene.camera.eye, String(i), -20, 20, 0.01).name(`eye.${axis}`).listen().onChange(changed));
  ['x', 'y', 'z'].forEach((axis, i) => cam.add(scene.camera.at, String(i), -5, 5, 0.01).name(`at.${axis}`).listen().onChange(changed));
  if (scene.camera.projection.type === 'perspective') cam.add(scene.camera.projection, 'fovy', 5, 150, 1).name('fovy (degrees)').onChange(changed);
  cam.add({ reset: onResetCamera }, 'reset').name('reset camera');
  cam.close();

  gui.addColor(scene, 'background').name('background').onChange(changed);

  return {
    gui,
    lightFolders,
    /** Put the mesh selector back (after a mesh failed to load). */
    setMesh(spec) {
      meshState.mesh = spec.obj ?? spec.shape;
      if (spec.shape === 'sphere') { meshState.segments = spec.segments; meshState.rings = spec.rings; }
      meshCtl.updateDisplay(); segCtl.updateDisplay(); ringCtl.updateDisplay();
      showSphereControls();
    },
    refresh() { gui.controllersRecursive().forEach((c) => c.updateDisplay()); },
    destroy() { gui.destroy(); },
  };
}
