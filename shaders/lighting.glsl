// The lecture's empirical illumination model (SPEC §2), computed in SCO:
//   I = Ia ka + sum_i If_i kd max(0, N.L_i) + sum_i If_i ks max(0, R_i.v)^n
// Written once, prepended to the stage that lights: the vertex shader for flat and
// gouraud, the fragment shader for phong. src/core/Lighting.cpp is its C++ twin.

const int MAX_LIGHTS = 8;

uniform vec3 Ia;                          // ambient light
uniform vec4 posFocus[MAX_LIGHTS];        // in SCO; w = 0: directional, xyz towards the light
uniform vec3 If[MAX_LIGHTS];              // light colours
uniform vec3 attenuation[MAX_LIGHTS];     // c, l, q of 1 / (c + l d + q d^2)
uniform int numLights;

// N: unit normal in SCO; P: the point in SCO (the eye is at the origin).
vec3 color_vertex(vec3 N, vec3 P, vec3 ka, vec3 kd, vec3 ks, float n)
{
    vec3 v = normalize(-P);
    vec3 c = Ia * ka; // ambient once, not once per light
    for (int i = 0; i < numLights; ++i) {
        vec3 toLight = posFocus[i].w == 0.0 ? posFocus[i].xyz : posFocus[i].xyz - P;
        vec3 L = normalize(toLight);
        float att = 1.0;
        if (posFocus[i].w != 0.0) {
            float d = length(toLight);
            att = 1.0 / (attenuation[i].x + attenuation[i].y * d + attenuation[i].z * d * d);
        }
        float NdotL = dot(N, L);
        c += att * If[i] * kd * max(0.0, NdotL);
        // No highlight on a face turned away from the light, and n = 0 means none at all.
        if (NdotL > 0.0 && n > 0.0) {
#ifdef BLINN
            float s = dot(N, normalize(L + v));
#else
            float s = dot(reflect(-L, N), v);
#endif
            c += att * If[i] * ks * pow(max(0.0, s), n);
        }
    }
    return c;
}
