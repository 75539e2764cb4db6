// llum check: the lecture's lighting in the student interface (posFocus, colorFocus,
// llumAmbient as uniforms, light position in SCA multiplied by view), with one #define per
// mistake students make. With no MUT_* defined it is SPEC §2 exactly, as GlRenderer draws it;
// each MUT_* reproduces one known mistake, so llum check can name the nearest one.
//   MUT_LIGHT_EYE          posFocus used as given (world mode) / multiplied by view again (eye)
//   MUT_NORMAL_MAT3        normals by mat3(view * TG) instead of the NormalMatrix
//   MUT_NO_RENORMALIZE     the interpolated normal is not normalised in the FS
//   MUT_NO_GATE            specular without the N.L > 0 gate
//   MUT_AMBIENT_PER_LIGHT  Ia ka added once per light
//   MUT_BLINN              N.H (Blinn-Phong) instead of R.v
//   MUT_POW_ZERO           shininess 0 gives pow(x, 0) = 1 where R.v > 0, a constant highlight
//   MUT_NO_AMBIENT         no ambient term
//   MUT_VS_NORMALIZE_ONLY  N normalised in the VS, the interpolated N not again in the FS
//   MUT_LIGHT_TG           the light multiplied by view * TG (a model transform too)
//   MUT_SPEC_WHITE         the specular term lit by white, not by the light's colour
//   MUT_L_INTERPOLATED     L normalised per vertex and interpolated into the FS
//   MUT_TWICE              ambient and diffuse counted twice (Lambert() + Phong())
//   MUT_V_MODEL            v from the model-space vertex, normalize(-vertex), not from P in SCO
//   MUT_LIGHT_TG_ONLY      the light multiplied by TG alone (as if TG took it to SCO)

// `uniform mat4 view` and `TG` are declared in the prelude: both stages use them.
uniform vec3 posFocus[MAX_FOCUS];
uniform vec3 colorFocus[MAX_FOCUS];
uniform int numFocus;
uniform vec3 llumAmbient;

vec3 focusSCO(int i)
{
#if defined(LIGHT_SPACE_EYE) != defined(MUT_LIGHT_EYE)
    return posFocus[i];
#elif defined(MUT_LIGHT_TG)
    return (view * TG * vec4(posFocus[i], 1.0)).xyz;
#elif defined(MUT_LIGHT_TG_ONLY)
    return (TG * vec4(posFocus[i], 1.0)).xyz;
#else
    return (view * vec4(posFocus[i], 1.0)).xyz;
#endif
}

#ifdef MUT_L_INTERPOLATED
// The first light's L, normalised per vertex (check.vert) and interpolated (check.frag).
vec3 interpolatedL;
#endif
#ifdef MUT_V_MODEL
// The vertex as it comes in, in model space (check.vert; interpolated into check.frag).
vec3 modelVertex;
#endif

vec3 color_vertex(vec3 N, vec3 P, vec3 ka, vec3 kd, vec3 ks, float n)
{
    vec3 c = vec3(0.0);
#if !defined(MUT_AMBIENT_PER_LIGHT) && !defined(MUT_NO_AMBIENT)
    c += llumAmbient * ka;
#endif
#ifdef MUT_V_MODEL
    vec3 v = normalize(-modelVertex);
#else
    vec3 v = normalize(-P);
#endif
    for (int i = 0; i < MAX_FOCUS; ++i) {
        if (i >= numFocus)
            break;
#ifdef MUT_AMBIENT_PER_LIGHT
        c += llumAmbient * ka;
#endif
#ifdef MUT_L_INTERPOLATED
        vec3 L = i == 0 ? interpolatedL : normalize(focusSCO(i) - P);
#else
        vec3 L = normalize(focusSCO(i) - P);
#endif
        float NdotL = dot(N, L);
#ifdef MUT_BLINN
        float s = dot(N, normalize(L + v));
#else
        float s = dot(reflect(-L, N), v);
#endif
#ifdef MUT_NO_GATE
        bool lit = true;
#else
        bool lit = NdotL > 0.0;
#endif
        float spec = 0.0;
#ifdef MUT_POW_ZERO
        if (lit)
            // As pow(max(0, s), 0) comes out of a student's shader: 1 where s > 0, and
            // pow(0, 0) = exp2(0 * -inf), NaN, stored as 0, elsewhere.
            spec = n > 0.0 ? pow(max(0.0, s), n) : (s > 0.0 ? 1.0 : 0.0);
#else
        if (lit && n > 0.0)
            spec = pow(max(0.0, s), max(n, 1e-6));
#endif
#ifdef MUT_SPEC_WHITE
        c += colorFocus[i] * kd * max(0.0, NdotL) + ks * spec;
#elif defined(MUT_TWICE)
        c += colorFocus[i] * (2.0 * kd * max(0.0, NdotL) + ks * spec);
#else
        c += colorFocus[i] * (kd * max(0.0, NdotL) + ks * spec);
#endif
    }
#ifdef MUT_TWICE
    c += llumAmbient * ka;
#endif
    return c;
}
