// llum check's reference and mutated variants, vertex stage, in the lecture's interface.
// PER_VERTEX lights here (the lecture's VS version); otherwise N and V in SCO go on to the FS.

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;

#ifdef PER_VERTEX
out vec3 fcolor;
#else
#ifdef MUT_V_MODEL
out vec3 fvertex;
#endif
out vec3 NSCO;
out vec3 VSCO;
#ifdef MUT_L_INTERPOLATED
uniform vec3 posFocus[MAX_FOCUS];
out vec3 LSCO;
#endif
out vec3 fmatamb;
out vec3 fmatdiff;
out vec3 fmatspec;
out float fmatshin;
#endif

void main()
{
#ifdef MUT_NORMAL_MAT3
    mat3 NormalMatrix = mat3(view * TG);
#else
    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));
#endif
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
#ifdef PER_VERTEX
#ifdef MUT_V_MODEL
    modelVertex = vertex;
#endif
    vec3 NormSCO = normalize(NormalMatrix * normal);
    fcolor = color_vertex(NormSCO, vertexSCO.xyz, matamb, matdiff, matspec, matshin);
#else
#ifdef MUT_VS_NORMALIZE_ONLY
    NSCO = normalize(NormalMatrix * normal);
#else
    NSCO = NormalMatrix * normal;
#endif
    VSCO = vertexSCO.xyz;
#ifdef MUT_V_MODEL
    fvertex = vertex;
#endif
#ifdef MUT_L_INTERPOLATED
#ifdef LIGHT_SPACE_EYE
    LSCO = normalize(posFocus[0] - vertexSCO.xyz);
#else
    LSCO = normalize((view * vec4(posFocus[0], 1.0)).xyz - vertexSCO.xyz);
#endif
#endif
    fmatamb = matamb;
    fmatdiff = matdiff;
    fmatspec = matspec;
    fmatshin = matshin;
#endif
    gl_Position = proj * vertexSCO;
}
