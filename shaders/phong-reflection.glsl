// The Phong reflection model (Angel & Shreiner, ch. 6): the one copy of the equation, included
// by every shading mode. Gouraud and flat evaluate it per vertex, Phong per fragment.
// Its JavaScript twin, with the same names, is src/lighting.js.
//
// Every vector here is in eye space: the camera is at the origin, so the view vector at a
// surface point p is v = normalize(-p). The lecture mixes spaces (an object-space position
// against an eye at the origin); here positions, normals and lights are all moved to eye space
// first: positions by the modelview M, normals by M^-T, lights by the view matrix on the CPU.
//
// Needs NUM_POINT_LIGHTS defined (the program generator does it).

struct Material {
  vec3 ka;       // ambient reflection coefficients (r, g, b), 0..1
  vec3 kd;       // diffuse
  vec3 ks;       // specular
  float alpha;   // shininess: larger is a smaller, sharper highlight
};

struct PointLight {
  vec3 position;     // p0, in eye space
  vec3 Ia;           // ambient intensity
  vec3 Id;           // diffuse intensity
  vec3 Is;           // specular intensity
  vec3 attenuation;  // (a, b, c) in 1 / (a + b d + c d^2); the lecture's 1 / d^2 is (0, 0, 1)
};

uniform Material u_material;
#if NUM_POINT_LIGHTS > 0
uniform PointLight u_pointLights[NUM_POINT_LIGHTS];
#endif

// The lecture's softened falloff: I(p, p0) = I(p0) / (a + b d + c d^2), d = |p - p0|.
float attenuation(vec3 abc, float d) {
  return 1.0 / (abc.x + abc.y * d + abc.z * d * d);
}

// R = Ra + Rd + Rs for one light, with unit vectors n (normal), i (to the light), v (to the eye)
// and the light's intensities already attenuated:
//   Ra = ka Ia
//   Rd = kd Id max(cos theta, 0),          cos theta = i . n
//   Rs = ks Is max(r . v, 0)^alpha,        r = 2 (i . n) n - i,   only where cos theta > 0
vec3 phongReflection(vec3 n, vec3 i, vec3 v, vec3 Ia, vec3 Id, vec3 Is, Material m) {
  float costheta = dot(i, n);
  vec3 Ra = m.ka * Ia;
  // max(cos theta, 0): a light behind the surface (cos theta < 0) would otherwise subtract light.
  vec3 Rd = m.kd * Id * max(costheta, 0.0);
  // r is i mirrored about n. It is a unit vector when n and i are: |r|^2 = 4c^2 - 4c^2 + 1.
  vec3 r = 2.0 * costheta * n - i;
  float cosphi = dot(r, v);
  // No highlight from a light behind the surface, even where r . v > 0 there. The lecture's
  // costhetag0 = floor(0.5 * (sign(costheta) + 1.0)) is 1 where cos theta > 0 and 0 where
  // cos theta <= 0; its caption says the opposite. The comparison says it directly.
  float costhetag0 = costheta > 0.0 ? 1.0 : 0.0;
  vec3 Rs = m.ks * Is * pow(max(cosphi, 0.0), m.alpha) * costhetag0;
  return Ra + Rd + Rs;
}

// One point light seen from the eye-space surface point p with unit normal n and view vector v.
// Everything the light carries (Ia too, as in the lecture) is attenuated by its distance d.
vec3 pointLightReflection(PointLight L, Material m, vec3 p, vec3 n, vec3 v) {
  vec3 toLight = L.position - p;
  float d = length(toLight);
  vec3 i = toLight / d;
  float att = attenuation(L.attenuation, d);
  return phongReflection(n, i, v, att * L.Ia, att * L.Id, att * L.Is, m);
}

// The sum over every light. Clamping to [0, 1] happens once, on the sum, by the caller.
vec3 lighting(vec3 p, vec3 n, vec3 v) {
  vec3 R = vec3(0.0);
#if NUM_POINT_LIGHTS > 0
  for (int k = 0; k < NUM_POINT_LIGHTS; k++) {
    R += pointLightReflection(u_pointLights[k], u_material, p, n, v);
  }
#endif
  return R;
}
