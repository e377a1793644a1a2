// The transforms every vertex shader shares.
uniform mat4 u_modelView;    // M = view * model: object space to eye space
uniform mat4 u_projection;   // eye space to clip space
// Normals are not transformed by M but by its inverse transpose, M^-T (its upper 3x3, since a
// normal is a direction). Why: n is perpendicular to every tangent t, and a tangent maps to M t;
// (M^-T n) . (M t) = n^T M^-1 M t = n . t = 0, so M^-T n is perpendicular to the new surface.
// Under M itself a non-uniform scale tilts normals off the surface. M^-T is computed on the
// CPU (src/camera/camera.js: normalMatrix) once per frame, not per vertex.
uniform mat3 u_normalMatrix;
