// The Phong reflection model (Angel & Shreiner, ch. 6), the lab's exercise version: the one
// copy of the equation, included (through lights.glsl) by every shading mode. Gouraud and flat
// evaluate it per vertex, Phong per fragment.
//
// Every vector here is in eye space: the camera is at the origin, so the view vector at a
// surface point p is v = normalize(-p). Positions, normals and lights were all moved to eye
// space before they arrive here.
//
// Switches (decided when the program is generated, so unused code is not even in the source):
//   SPECULAR     0 when every ks of the scene is 0: no highlight term at all
//   BLINN_PHONG  1: the highlight uses n . h instead of r . v

struct Material {
  vec3 ka;       // ambient reflection coefficients (r, g, b)
  vec3 kd;       // diffuse
  vec3 ks;       // specular
  float alpha;   // shininess: larger is a smaller, sharper highlight
};

uniform Material u_material;
#if GENERIC_LIGHTS
uniform bool u_blinnPhong;
#define USE_BLINN_PHONG u_blinnPhong
#else
#define USE_BLINN_PHONG (BLINN_PHONG == 1)
#endif

#if ATTENUATION || GENERIC_LIGHTS
// The lecture's softened falloff: I(p, p0) = I(p0) / (a + b d + c d^2), d = |p - p0|, capped so
// that a light on the surface (d -> 0 with a = 0) saturates instead of dividing by zero.
#define MAX_ATTENUATION 1e4
float attenuation(vec3 abc, float d) {
  return min(1.0 / (abc.x + d * (abc.y + abc.z * d)), MAX_ATTENUATION);
}
#endif

#if SPECULAR
// Blinn-Phong's cos phi, from the halfway vector h = (i + v) / |i + v| between the directions to
// the light and to the eye (lights.glsl forms it, or interpolates it from the vertices in Phong
// shading). n, i, v and h are unit vectors.
float blinnPhongCosPhi(vec3 n, vec3 i, vec3 v, vec3 h) {
  // ---- YOUR CODE (blinn-phong): cos phi = n . h ----
  return dot(n, h);
  // ---- END OF YOUR CODE (blinn-phong) ----
}
#endif

// R = Ra + Rd + Rs for one light, with unit vectors n (normal), i (to the light), v (to the
// eye), h (halfway between i and v, Blinn-Phong only) and the light's intensities already
// attenuated:
//   Ra = ka Ia
//   Rd = kd Id max(cos theta, 0),          cos theta = i . n
//   Rs = ks Is max(cos phi, 0)^alpha,      cos phi = r . v, r = 2 (i . n) n - i   (Phong)
//                                          cos phi = blinnPhongCosPhi(...)       (Blinn-Phong)
//   and Rs = 0 where cos theta <= 0 (the light is behind the surface).
vec3 phongReflection(vec3 n, vec3 i, vec3 v, vec3 h, vec3 Ia, vec3 Id, vec3 Is, Material m) {
  float costheta = dot(i, n);
  vec3 Ra = m.ka * Ia;
  // ---- YOUR CODE (diffuse): Rd, the diffuse term ----
  // max(cos theta, 0): a light behind the surface (cos theta < 0) would otherwise subtract light.
  vec3 Rd = m.kd * Id * max(costheta, 0.0);
  // ---- END OF YOUR CODE (diffuse) ----
#if SPECULAR
  // ---- YOUR CODE (specular): Rs, the specular term, with the cos theta > 0 guard ----
  // TODO: r, cos phi (USE_BLINN_PHONG ? blinnPhongCosPhi(n, i, v, h) : r . v), the guard and the power
  vec3 Rs = vec3(0.0);
  // ---- END OF YOUR CODE (specular) ----
  return Ra + Rd + Rs;
#else
  return Ra + Rd;
#endif
}
