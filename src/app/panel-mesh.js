// The panel's Mesh folder (the shape and its tessellation, OBJ files, the vertex normals, the
// wireframe) and the shading menu under it, whose note says when a split view or a difference
// map would not show the mode chosen.
import { SHADING_MODES, WEIGHTINGS } from '../scene/scene.js';
import { ELLIPSOID_RADII } from '../mesh/ellipsoid.js';
import { DIFFERENCE_PAIRS, WIREFRAMES, NORMAL_LINES, modeChange, layoutFixesMode } from './state.js';
import { showNote, noteAfter } from './panel-model.js';

const meshName = (spec) => (spec.obj ?? (spec.shape === 'teapot' && spec.tessellation ? 'teapot (Bézier patches)' : spec.shape));

/** The scene's mesh entry for the menu's choice `ui.mesh` and its parameters. */
function meshSpec(ui) {
  const m = ui.mesh;
  if (m === 'sphere') return { shape: 'sphere', segments: ui.segments, rings: ui.rings, radius: 1, fit: false };
  if (m === 'ellipsoid') return { shape: 'ellipsoid', radii: [...ELLIPSOID_RADII], segments: ui.segments, rings: ui.rings, fit: false };
  if (m === 'torus') return { shape: 'torus', radius: 1, tube: 0.25, segments: ui.segments, sides: Math.max(3, Math.round(ui.segments / 2)), fit: false };
  if (m === 'teapot (Bézier patches)') return { shape: 'teapot', tessellation: ui.tessellation, fit: true };
  if (m.endsWith('.obj')) return { obj: m, fit: true };
  return { shape: m, fit: m === 'teapot' || m === 'bunny' };
}

export function meshFolder({ store, gui, model, ui, actions, commitScene, commitView }, meshChoices) {
  Object.assign(ui, { mesh: '', segments: 32, rings: 16, tessellation: 8, hardEdges: false, creaseAngle: 30 });
  const choices = [...meshChoices];
  const folder = gui.addFolder('Mesh');
  let meshCtl = folder.add(ui, 'mesh', choices).name('mesh');
  const segCtl = folder.add(ui, 'segments', 3, 256, 1).name('segments');
  const ringCtl = folder.add(ui, 'rings', 2, 128, 1).name('rings');
  const tessCtl = folder.add(ui, 'tessellation', 1, 32, 1).name('patch tessellation');
  const showShapeControls = () => {
    const rings = ['sphere', 'ellipsoid'].includes(ui.mesh);
    segCtl.show(rings || ui.mesh === 'torus');
    ringCtl.show(rings);
    tessCtl.show(ui.mesh === 'teapot (Bézier patches)');
  };
  // A new shape is framed by the camera; new parameters of the same shape keep the view.
  const requestMesh = (frame) => { showShapeControls(); actions.changeMesh(meshSpec(ui), { frame }); };
  meshCtl.onChange(() => requestMesh(true));
  segCtl.onFinishChange(() => requestMesh(false));
  ringCtl.onFinishChange(() => requestMesh(false));
  tessCtl.onFinishChange(() => requestMesh(false));
  folder.add({ open: () => actions.pickObjFile() }, 'open').name('open an OBJ file… (or drop one)');
  folder.add(model.scene.normals, 'weighting', WEIGHTINGS).name('vertex normal weights').onChange((v) => commitScene({ normals: { weighting: v } }, 'weighting'));
  const hardCtl = folder.add(ui, 'hardEdges').name('hard edges (crease)');
  const creaseCtl = folder.add(ui, 'creaseAngle', 1, 179, 1).name('crease angle (deg)');
  const applyCrease = () => commitScene({ normals: { creaseAngle: ui.hardEdges ? ui.creaseAngle : null } }, 'crease');
  hardCtl.onChange(applyCrease);
  creaseCtl.onFinishChange(applyCrease);
  folder.add(model.view, 'normalLines', NORMAL_LINES).name('draw normals').onChange((v) => commitView({ normalLines: v }, 'normalLines'));
  folder.add(model.view, 'wireframe', WIREFRAMES).name('wireframe').onChange((v) => commitView({ wireframe: v }, 'wireframe'));

  // A mode asked for is drawn: in a split of fixed modes (or a map between two) the choice
  // opens the single view (state.js modeChange), and the note under the menu says so first.
  const shadingCtl = gui.add(model.scene, 'shading', SHADING_MODES).name('shading').onChange((v) => store.commit(modeChange(store.state, v), { source: 'panel:shading' }));
  const shadingNote = noteAfter(shadingCtl, 'shading-note');

  return {
    sync(state) {
      const m = state.scene.mesh;
      ui.mesh = meshName(m);
      if (!choices.includes(ui.mesh)) { choices.push(ui.mesh); meshCtl = meshCtl.options(choices).name('mesh').onChange(() => requestMesh(true)); }
      if (m.segments) ui.segments = m.segments;
      if (m.rings) ui.rings = m.rings;
      if (m.tessellation) ui.tessellation = m.tessellation;
      ui.hardEdges = state.scene.normals.creaseAngle !== null;
      if (ui.hardEdges) ui.creaseAngle = state.scene.normals.creaseAngle;
      creaseCtl.enable(ui.hardEdges);
      const { layout, difference } = state.view;
      showNote(shadingNote, layoutFixesMode(layout)
        ? `The ${layout} views each draw their own mode (this is the mode of the single view); choosing one shows it alone.`
        : DIFFERENCE_PAIRS[difference] ? `The ${difference} map compares two fixed modes; choosing one switches the map off and shows it.` : '');
      showShapeControls();
    },
  };
}
