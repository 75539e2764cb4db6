// llum check's reference and mutated variants, vertex stage, in the lecture's interface.
// PER_VERTEX lights here (the lecture's VS version); otherwise N and V in SCO go on to the FS.

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 TG;

#ifdef PER_VERTEX
out vec3 fcolor;
#else
out vec3 NSCO;
out vec3 VSCO;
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
    vec3 NormSCO = normalize(NormalMatrix * normal);
    fcolor = color_vertex(NormSCO, vertexSCO.xyz, matamb, matdiff, matspec, matshin);
#else
    NSCO = NormalMatrix * normal;
    VSCO = vertexSCO.xyz;
    fmatamb = matamb;
    fmatdiff = matdiff;
    fmatspec = matspec;
    fmatshin = matshin;
#endif
    gl_Position = proj * vertexSCO;
}
