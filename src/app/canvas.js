// The canvas's drawing buffer follows its CSS size times devicePixelRatio, unless a fixed size
// was asked for (tests and screenshots), in which case it is exactly that many pixels.
export function fitCanvas(canvas, fixed, out = { width: 0, height: 0 }) {
  if (fixed) {
    if (canvas.width !== fixed.width || canvas.height !== fixed.height) {
      canvas.width = fixed.width;
      canvas.height = fixed.height;
    }
    canvas.style.width = `${fixed.width}px`;
    canvas.style.height = `${fixed.height}px`;
  } else {
    // Back to the stylesheet's size (the picture area) after a fixed size.
    canvas.style.width = '';
    canvas.style.height = '';
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
  }
  out.width = canvas.width;
  out.height = canvas.height;
  return out;
}
