// The generic alternative to the generated light code: room for MAX_LIGHTS lights of any type,
// decided per light at run time from uniforms. It computes what the scene may need, not what it
// needs (attenuation always, both specular models behind a branch, a loop that runs to the
// light count). It exists to be measured against the specialized program. MAX_LIGHTS comes
// from the generator (src/shading/program-features.js), the one place the lab's light limit is set.

#define LIGHT_AMBIENT 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2
#define LIGHT_DIRECTIONAL 3

struct Light {
  int type;
  vec3 position;
  vec3 direction;
  float exponent;
  float cosCutoff;
  vec3 Ia;
  vec3 Id;
  vec3 Is;
  vec3 attenuation;
};
uniform Light u_lights[MAX_LIGHTS];
uniform int u_lightCount;

vec3 lighting(vec3 p, vec3 n, vec3 v) {
  vec3 R = vec3(0.0);
  for (int k = 0; k < MAX_LIGHTS; k++) {
    if (k >= u_lightCount) break;
    Light L = u_lights[k];
    if (L.type == LIGHT_AMBIENT) {
      R += u_material.ka * L.Ia;
      continue;
    }
    vec3 i;
    float f = 1.0;
    if (L.type == LIGHT_DIRECTIONAL) {
      i = -L.direction;
    } else {
      vec3 toLight = L.position - p;
      float m = max(max(abs(toLight.x), abs(toLight.y)), abs(toLight.z));
      vec3 u = m > 0.0 ? toLight / m : vec3(0.0);
      float lu = length(u);
      float d = m * lu;
      i = lu > 0.0 ? u / lu : n;
      f = attenuation(L.attenuation, d);
      if (L.type == LIGHT_SPOT) {
        float cosS = dot(L.direction, -i);
        f *= cosS >= L.cosCutoff && cosS > 0.0 ? pow(cosS, L.exponent) : 0.0;
      }
    }
    vec3 Ia = L.type == LIGHT_DIRECTIONAL ? vec3(0.0) : L.Ia;
    R += phongReflection(n, i, v, normalize(i + v), f * Ia, f * L.Id, f * L.Is, u_material);
  }
  return R;
}
