// Fragment shaders have no default float precision in GLSL ES 1.00, so one must be chosen.
// (The lecture writes "precision medium float", which does not compile: the keyword is mediump.)
// mediump only promises about 10 bits of mantissa and |x| < 2^14; specular powers and
// distances squared lose a lot there. highp is optional in fragment shaders: ask for it
// where the device says it has it (GL_FRAGMENT_PRECISION_HIGH), and fall back otherwise.
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif
