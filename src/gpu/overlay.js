// Drawing the light markers (src/gpu/light-markers.js) over a frame, with the scene's own camera.
// gl is an argument; the program is compiled once per overlay; the line buffer is rewritten
// only when the markers change (the app passes a new marker set after a light edit).
import { mat4 } from 'gl-matrix';
import { lookAt } from '../camera/camera.js';
import { projectionMatrix } from '../camera/projection.js';
import { compileProgram, ATTRIBUTES } from './program.js';
import { preprocess, SHADER_FILES } from './shaders.js';
import markerVert from '../../shaders/marker.vert?raw';
import markerFrag from '../../shaders/marker.frag?raw';

export function createOverlay(gl) {
  const files = { ...SHADER_FILES, 'marker.vert': markerVert, 'marker.frag': markerFrag };
  const program = compileProgram(gl, {
    name: 'marker', vertexFile: 'marker.vert', fragmentFile: 'marker.frag',
    vertex: preprocess('marker.vert', files), fragment: preprocess('marker.frag', files),
  });
  const uVP = gl.getUniformLocation(program.program, 'u_viewProjection');
  const positions = gl.createBuffer();
  const colors = gl.createBuffer();
  const view = mat4.create(), proj = mat4.create(), vp = mat4.create();
  let count = 0;

  return {
    setMarkers(markers) {
      gl.bindBuffer(gl.ARRAY_BUFFER, positions);
      gl.bufferData(gl.ARRAY_BUFFER, markers.positions, gl.DYNAMIC_DRAW);
      gl.bindBuffer(gl.ARRAY_BUFFER, colors);
      gl.bufferData(gl.ARRAY_BUFFER, markers.colors, gl.DYNAMIC_DRAW);
      count = markers.count;
    },
    draw(scene, { x = 0, y = 0, width, height }) {
      if (count === 0) return;
      const cam = scene.camera;
      lookAt(cam.eye, cam.at, cam.up, view);
      projectionMatrix(cam.projection, width / height, proj);
      mat4.multiply(vp, proj, view);
      gl.viewport(x, y, width, height);
      gl.useProgram(program.program);
      gl.uniformMatrix4fv(uVP, false, vp);
      gl.bindBuffer(gl.ARRAY_BUFFER, positions);
      gl.enableVertexAttribArray(ATTRIBUTES.a_position);
      gl.vertexAttribPointer(ATTRIBUTES.a_position, 3, gl.FLOAT, false, 0, 0);
      gl.bindBuffer(gl.ARRAY_BUFFER, colors);
      gl.enableVertexAttribArray(ATTRIBUTES.a_color);
      gl.vertexAttribPointer(ATTRIBUTES.a_color, 3, gl.FLOAT, false, 0, 0);
      gl.disableVertexAttribArray(ATTRIBUTES.a_centroid);
      // Markers inside the model stay visible: no depth test.
      gl.disable(gl.DEPTH_TEST);
      gl.drawArrays(gl.LINES, 0, count);
      gl.enable(gl.DEPTH_TEST);
    },
    dispose() {
      gl.deleteProgram(program.program);
      gl.deleteBuffer(positions);
      gl.deleteBuffer(colors);
    },
  };
}
