// The Phong reflection model (Angel & Shreiner, ch. 6): the one copy of the equation, included
// (through lights.glsl) by every shading mode. Gouraud and flat evaluate it per vertex, Phong
// per fragment. Its JavaScript twin, with the same names, is src/shading/lighting.js.
//
// Every vector here is in eye space: the camera is at the origin, so the view vector at a
// surface point p is v = normalize(-p). The lecture mixes spaces (an object-space position
// against an eye at the origin); here positions, normals and lights are all moved to eye space
// first: positions by the modelview M, normals by M^-T, lights by the view matrix on the CPU.
//
// Switches (decided when the program is generated, so unused code is not even in the source):
//   SPECULAR     0 when every ks of the scene is 0: no highlight term at all
//   BLINN_PHONG  1: the highlight uses n . h instead of r . v
//   PITFALL_*    the lecture's warnings, made visible on purpose (the app's pitfall toggles)

struct Material {
  vec3 ka;       // ambient reflection coefficients (r, g, b)
  vec3 kd;       // diffuse
  vec3 ks;       // specular
  float alpha;   // shininess: larger is a smaller, sharper highlight
};

uniform Material u_material;
#if GENERIC_LIGHTS
uniform bool u_blinnPhong;
#endif

#if ATTENUATION || GENERIC_LIGHTS
// The lecture's softened falloff: I(p, p0) = I(p0) / (a + b d + c d^2), d = |p - p0|.
// (0, 0, 1) is the lecture's 1 / d^2; (1, 0, 0) is no falloff.
// Capped at MAX_ATTENUATION: a light on the surface (d -> 0 with a = 0) would divide by zero,
// and infinity times a zero intensity is NaN. 1e4 saturates any colour and fits mediump.
#define MAX_ATTENUATION 1e4
// Written a + d (b + c d) (Horner): no d^2 that overflows mediump where c d^2 itself would not.
float attenuation(vec3 abc, float d) {
  return min(1.0 / (abc.x + d * (abc.y + abc.z * d)), MAX_ATTENUATION);
}
#endif

// R = Ra + Rd + Rs for one light, with unit vectors n (normal), i (to the light), v (to the
// eye), h (halfway between i and v, Blinn-Phong only) and the light's intensities already
// attenuated:
//   Ra = ka Ia
//   Rd = kd Id max(cos theta, 0),          cos theta = i . n
//   Rs = ks Is max(r . v, 0)^alpha,        r = 2 (i . n) n - i      (Phong)
//   Rs = ks Is max(n . h, 0)^alpha,        h = (i + v) / |i + v|    (Blinn-Phong)
//   and Rs = 0 where cos theta <= 0.
vec3 phongReflection(vec3 n, vec3 i, vec3 v, vec3 h, vec3 Ia, vec3 Id, vec3 Is, Material m) {
  float costheta = dot(i, n);
  vec3 Ra = m.ka * Ia;
  // ---- YOUR CODE (diffuse): Rd, the diffuse term ----
#if PITFALL_NO_MAX
  vec3 Rd = m.kd * Id * costheta;  // PITFALL: no max(cos theta, 0): the far side subtracts light
#else
  // max(cos theta, 0): a light behind the surface (cos theta < 0) would otherwise subtract light.
  vec3 Rd = m.kd * Id * max(costheta, 0.0);
#endif
  // ---- END OF YOUR CODE (diffuse) ----
#if SPECULAR
#if GENERIC_LIGHTS
  // ---- YOUR CODE (specular): cos phi in the generic program (the lab's benchmark, never graded) ----
  // The generic program decides at run time, on a uniform.
  float cosphi = u_blinnPhong ? dot(n, h) : dot(2.0 * costheta * n - i, v);
  // ---- END OF YOUR CODE (specular) ----
#elif BLINN_PHONG
  // ---- YOUR CODE (blinn-phong): cos phi = n . h ----
  // n . h is r . v's cheaper cousin: no reflection vector. The angle between n and h is about
  // half the angle between r and v, so alpha' near 4 alpha gives a similar highlight.
  float cosphi = dot(n, h);
  // ---- END OF YOUR CODE (blinn-phong) ----
#else
  // ---- YOUR CODE (specular): cos phi = r . v, r the reflection of i ----
  // r is i mirrored about n. It is a unit vector when n and i are: |r|^2 = 4c^2 - 4c^2 + 1.
  vec3 r = 2.0 * costheta * n - i;
  float cosphi = dot(r, v);
  // ---- END OF YOUR CODE (specular) ----
#endif
  // ---- YOUR CODE (specular): Rs, the specular term, with the cos theta > 0 guard ----
  // No highlight from a light behind the surface, even where r . v > 0 there. The lecture's
  // costhetag0 = floor(0.5 * (sign(costheta) + 1.0)) is 1 where cos theta > 0 and 0 where
  // cos theta <= 0; its caption says the opposite. The comparison says it directly.
#if PITFALL_NO_GUARD
  float costhetag0 = 1.0;  // PITFALL: highlights from lights behind the surface
#else
  float costhetag0 = costheta > 0.0 ? 1.0 : 0.0;
#endif
  // pow(0, 0) is undefined in GLSL ES (shininess 0 at a grazing angle): no pow where r.v <= 0.
  float shine = cosphi > 0.0 ? pow(cosphi, m.alpha) : 0.0;
  vec3 Rs = m.ks * Is * shine * costhetag0;
  // ---- END OF YOUR CODE (specular) ----
  return Ra + Rd + Rs;
#else
  return Ra + Rd;
#endif
}
