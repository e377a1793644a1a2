// The lights of the scene, and lighting(p, n, v): the sum of every light's Phong reflection at
// the eye-space point p with unit normal n and unit view vector v. Clamping to [0, 1] happens
// once, on the sum, in the caller.
//
// Light positions and directions arrive in eye space (the view matrix is applied on the CPU).
// The program is generated for the scene: NUM_POINT_LIGHTS, NUM_SPOT_LIGHTS,
// NUM_DIRECTIONAL_LIGHTS and HAS_AMBIENT_LIGHT say which light code exists at all; ATTENUATION is
// 0 when every light has (a, b, c) = (1, 0, 0). GENERIC_LIGHTS swaps all of this for one
// program that handles any lights by branching on uniforms (kept to measure what the
// specialization buys: npm run bench -- lighting).
#include "phong-reflection.glsl"

// material.twoSided: a surface lit on both sides. Seen from behind (its normal facing away from
// the eye, n . v < 0) the normal is turned toward the viewer, so an open mesh's far side is lit
// as its near side would be (the Cornell box from outside, the back of a sheet). Without it
// the lecture's one-sided model leaves such faces in their ambient term.
#if TWO_SIDED
#define FACE_VIEWER(n, v) (dot(n, v) < 0.0 ? -(n) : (n))
#else
#define FACE_VIEWER(n, v) (n)
#endif

#if GENERIC_LIGHTS
#include "lights-generic.glsl"
#else

// The halfway vector h of light k. In Phong shading with Blinn-Phong, h was computed per vertex
// and interpolated (the lecture's suggestion: only n . h is left for the fragment shader), so
// it must be renormalized; everywhere else it is formed here from i and v.
#if HALFWAY_VARYINGS
#define HALFWAY(k, i, v) normalize(v_halfway[k])
#else
#define HALFWAY(k, i, v) normalize((i) + (v))
#endif

// The unit vector towards light k, from u = toLight / m (see DISTANCE below) and lu = |u|.
// Normally formed here from the exact interpolated position; under the no-renormalization
// pitfall it is the lecture's interpolated unit vector, used as is. A light exactly at the
// surface point has no direction: take it as straight overhead (i = n).
#if LIGHT_DIR_VARYINGS
#define TO_LIGHT(k, u, lu) (v_lightDir[k])
#else
#define TO_LIGHT(k, u, lu) ((lu) > 0.0 ? (u) / (lu) : n)
#endif

// The distance to a light, in a scaled space: squaring the components of a mediump vector of
// length 200 already passes its 2^14 range, so divide by the largest component m first
// (|u| <= sqrt(3)) and scale back: d = m |u|. One max and one divide per light.
#if NUM_POINT_LIGHTS > 0 || NUM_SPOT_LIGHTS > 0
float lightDistance(vec3 toLight, out vec3 u, out float lu) {
  float m = max(max(abs(toLight.x), abs(toLight.y)), abs(toLight.z));
  u = m > 0.0 ? toLight / m : vec3(0.0);
  lu = length(u);
  return m * lu;
}
#endif

#if HAS_AMBIENT_LIGHT
uniform vec3 u_ambient;  // the sum of the ambient lights' Ia (ambient light is not attenuated)
#endif

#if NUM_POINT_LIGHTS > 0
struct PointLight {
  vec3 position;     // p0, eye space
  vec3 Ia;
  vec3 Id;
  vec3 Is;
#if ATTENUATION
  vec3 attenuation;  // (a, b, c)
#endif
};
uniform PointLight u_pointLights[NUM_POINT_LIGHTS];
#endif

#if NUM_SPOT_LIGHTS > 0
struct SpotLight {
  vec3 position;     // p0, eye space
  vec3 direction;    // u, the axis of the spot, unit, eye space
  float exponent;    // e in cos^e
  float cosCutoff;   // cos of the cutoff angle (-1: no cutoff)
  vec3 Ia;
  vec3 Id;
  vec3 Is;
#if ATTENUATION
  vec3 attenuation;
#endif
};
uniform SpotLight u_spotLights[NUM_SPOT_LIGHTS];
#endif

#if NUM_DIRECTIONAL_LIGHTS > 0
struct DirectionalLight {
  vec3 direction;    // the way the light travels, unit, eye space (i = -direction)
  vec3 Id;
  vec3 Is;
};
uniform DirectionalLight u_directionalLights[NUM_DIRECTIONAL_LIGHTS];
#endif

vec3 lighting(vec3 p, vec3 n, vec3 v) {
  vec3 R = vec3(0.0);
#if HAS_AMBIENT_LIGHT
  // ---- YOUR CODE (attenuation): the ambient light ----
  R += u_material.ka * u_ambient;
  // ---- END OF YOUR CODE (attenuation) ----
#endif
#if NUM_POINT_LIGHTS > 0
  // @unroll
  for (int k = 0; k < NUM_POINT_LIGHTS; k++) {
    vec3 u;
    float lu;
    float d = lightDistance(u_pointLights[k].position - p, u, lu);
    vec3 i = TO_LIGHT(k, u, lu);
    // ---- YOUR CODE (attenuation): point light k, attenuated by 1 / (a + b d + c d^2) ----
#if ATTENUATION
    // Everything the light carries (Ia too, as in the lecture) falls off with distance.
    float f = attenuation(u_pointLights[k].attenuation, d);
#else
    float f = 1.0;
#endif
    R += phongReflection(n, i, v, HALFWAY(k, i, v), f * u_pointLights[k].Ia, f * u_pointLights[k].Id, f * u_pointLights[k].Is, u_material);
    // ---- END OF YOUR CODE (attenuation) ----
  }
#endif
#if NUM_SPOT_LIGHTS > 0
  // @unroll
  for (int k = 0; k < NUM_SPOT_LIGHTS; k++) {
    vec3 u;
    float lu;
    float d = lightDistance(u_spotLights[k].position - p, u, lu);
    vec3 i = TO_LIGHT(NUM_POINT_LIGHTS + k, u, lu);
    // ---- YOUR CODE (spot): f, the spotlight's factor cos^e(theta_s), 0 outside the cutoff ----
    // The lecture's spotlight: cos theta_s = u . (p - p0) / |p - p0| = u . (-i), raised to e,
    // and nothing outside the cutoff cone.
    float cosS = dot(u_spotLights[k].direction, -i);
    float f = cosS >= u_spotLights[k].cosCutoff && cosS > 0.0 ? pow(cosS, u_spotLights[k].exponent) : 0.0;
    // ---- END OF YOUR CODE (spot) ----
#if ATTENUATION
    f *= attenuation(u_spotLights[k].attenuation, d);
#endif
    R += phongReflection(n, i, v, HALFWAY(NUM_POINT_LIGHTS + k, i, v), f * u_spotLights[k].Ia, f * u_spotLights[k].Id, f * u_spotLights[k].Is, u_material);
  }
#endif
#if NUM_DIRECTIONAL_LIGHTS > 0
  // @unroll
  for (int k = 0; k < NUM_DIRECTIONAL_LIGHTS; k++) {
    // ---- YOUR CODE (directional): directional light k ----
    // A light at infinity: the same i everywhere, and no distance to attenuate by.
#if LIGHT_DIR_VARYINGS
    vec3 i = v_lightDir[NUM_POINT_LIGHTS + NUM_SPOT_LIGHTS + k];
#else
    vec3 i = -u_directionalLights[k].direction;
#endif
    R += phongReflection(n, i, v, HALFWAY(NUM_POINT_LIGHTS + NUM_SPOT_LIGHTS + k, i, v), vec3(0.0), u_directionalLights[k].Id, u_directionalLights[k].Is, u_material);
    // ---- END OF YOUR CODE (directional) ----
  }
#endif
  return R;
}
#endif
