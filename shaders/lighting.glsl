// The lecture's empirical illumination model (SPEC §2), computed in SCO:
//   I = Ia ka + sum_i If_i kd max(0, N.L_i) + sum_i If_i ks max(0, R_i.v)^n
// Written once, prepended to the stage that lights: the vertex shader for flat and
// gouraud, the fragment shader for phong. src/core/Lighting.cpp is its C++ twin.
//
// NUM_LIGHTS (0..8) is a #define of the prelude, one program per light count, so the loop
// has a constant trip count and unrolls: a software rasteriser runs it for every pixel.

uniform vec3 Ia;                              // ambient light
#if NUM_LIGHTS > 0
uniform vec4 posFocus[NUM_LIGHTS];            // in SCO; w = 0: directional, xyz towards it
uniform vec3 If[NUM_LIGHTS];                  // light colours
uniform vec3 attenuation[NUM_LIGHTS];         // c, l, q of 1 / (c + l d + q d^2); (1,0,0)
                                              // for directional lights
#endif

#ifdef COUNT_LIGHTING
// The counting variant, never the one timed (src/gl/LightingCounter.h): one increment per
// evaluation of the formula, where it runs.
layout(binding = 0, offset = 0) uniform atomic_uint lightingEvaluations;
#endif

// N: unit normal in SCO; P: the point in SCO (the eye is at the origin).
vec3 color_vertex(vec3 N, vec3 P, vec3 ka, vec3 kd, vec3 ks, float n)
{
#ifdef COUNT_LIGHTING
    atomicCounterIncrement(lightingEvaluations);
#endif
    vec3 c = Ia * ka; // ambient once, not once per light
#if NUM_LIGHTS > 0
    vec3 v = normalize(-P);
    for (int i = 0; i < NUM_LIGHTS; ++i) {
        // Point light: posFocus - P; directional (w = 0): posFocus.xyz itself.
        vec3 toLight = posFocus[i].xyz - posFocus[i].w * P;
        float d = length(toLight);
        vec3 L = toLight / d;
        float att = 1.0 / (attenuation[i].x + attenuation[i].y * d + attenuation[i].z * d * d);
        float NdotL = dot(N, L);
#ifdef BLINN
        float s = dot(N, normalize(L + v));
#else
        float s = dot(reflect(-L, N), v);
#endif
        // No highlight on a face turned away from the light, and n = 0 means none at all
        // (the exponent is kept above 0 so that pow never sees 0^0).
        float spec = NdotL > 0.0 && n > 0.0 ? pow(max(0.0, s), max(n, 1e-6)) : 0.0;
        c += att * If[i] * (kd * max(0.0, NdotL) + ks * spec);
    }
#endif
    return c;
}
