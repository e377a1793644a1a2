// The speed/accuracy lab's measurement core: reference images (exact or as each shading mode
// draws them, in float64, float32 or mediump), and how far an image is from one.
export { referenceImage, REFERENCE_MODES } from './reference.js';
export { raycast, rayCaster, surfaceAt, analyticShape, ANALYTIC_SHAPES, sphereShape, ellipsoidShape, torusShape } from './raycast.js';
export { rasterize } from './rasterize.js';
export { errorMeasures, pixelDelta, silhouetteMask, peakBrightness, heatMap } from './errors.js';
export { FLOAT64, FLOAT32, MEDIUMP, FP16, PRECISIONS, arithmetic, precisionStages, roundMediump, roundHalf } from './precision.js';
export { frameInverses } from './space.js';
export { shaderStage, shade, roundValues } from './shade.js';
export { blankImage } from './image.js';
export { gouraudPeakBound, gouraudBoundScene } from './gouraud-bound.js';
