// llum check's reference and mutated variants, fragment stage (lights here unless PER_VERTEX).

#ifdef PER_VERTEX
in vec3 fcolor;
#else
in vec3 NSCO;
in vec3 VSCO;
#ifdef MUT_V_MODEL
in vec3 fvertex;
#endif
#ifdef MUT_L_INTERPOLATED
in vec3 LSCO;
#endif
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;
#endif

out vec4 FragColor;

void main()
{
#ifdef PER_VERTEX
    FragColor = vec4(fcolor, 1.0);
#else
#ifdef MUT_L_INTERPOLATED
    interpolatedL = LSCO;
#endif
#ifdef MUT_V_MODEL
    modelVertex = fvertex;
#endif
#if defined(MUT_NO_RENORMALIZE) || defined(MUT_VS_NORMALIZE_ONLY)
    vec3 N = NSCO;
#else
    vec3 N = normalize(NSCO);
#endif
    FragColor = vec4(color_vertex(N, VSCO, fmatamb, fmatdiff, fmatspec, fmatshin), 1.0);
#endif
}
