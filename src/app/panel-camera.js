// The panel's Camera folder: the eye, the point looked at, the field of view (for a
// perspective camera) and the reset.
export function cameraFolder({ gui, model, actions, commitScene }) {
  const cam = gui.addFolder('Camera');
  const C = model.scene.camera;
  ['x', 'y', 'z'].forEach((axis, i) => cam.add(C.eye, String(i), -20, 20, 0.01).name(`eye.${axis}`).onChange(() => commitScene({ camera: { eye: [...C.eye] } }, 'eye')));
  ['x', 'y', 'z'].forEach((axis, i) => cam.add(C.at, String(i), -5, 5, 0.01).name(`at.${axis}`).onChange(() => commitScene({ camera: { at: [...C.at] } }, 'at')));
  const fovCtl = cam.add(C.projection, 'fovy', 5, 150, 1).name('fovy (degrees)').onChange((v) => commitScene({ camera: { projection: { fovy: v } } }, 'fovy'));
  cam.add({ reset: () => actions.resetCamera() }, 'reset').name('reset camera');
  cam.close();
  return {
    sync(state) { fovCtl.show(state.scene.camera.projection.type === 'perspective'); },
  };
}
