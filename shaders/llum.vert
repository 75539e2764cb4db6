// Vertex shader of every shading mode; the mode is a #define in the prelude.
// FLAT and GOURAUD light here, per vertex (the lecture's "càlcul de color en el VS");
// PHONG passes N and V in SCO and the material on for the fragment shader.
// UNIFORM_MATERIAL (an object whose material is the same at every vertex): the same names
// are uniforms, set once per object, and PHONG reads them in the fragment shader instead of
// 10 floats of varyings per vertex, which a software rasteriser sets up per triangle and
// interpolates per fragment.

in vec3 vertex;
in vec3 normal;
#ifdef UNIFORM_MATERIAL
uniform vec3 matamb;
uniform vec3 matdiff;
uniform vec3 matspec;
uniform float matshin;
#else
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;
#endif

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;
uniform mat3 NormalMatrix; // inverse(transpose(mat3(view * TG))), computed once on the CPU

#if defined(SHADING_FLAT)
flat out vec3 fcolor;
flat out vec3 fcolorBack;
#elif defined(SHADING_GOURAUD) || defined(SHADING_NONE)
out vec3 fcolor;
out vec3 fcolorBack;
#elif defined(SHADING_PHONG)
out vec3 NSCO;
out vec3 VSCO;
#ifndef UNIFORM_MATERIAL
out vec3 fmatamb;
out vec3 fmatdiff;
out vec3 fmatspec;
out float fmatshin;
#endif
#endif

void main()
{
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    gl_Position = proj * vertexSCO;
#if defined(SHADING_FLAT) || defined(SHADING_GOURAUD)
    vec3 NormSCO = normalize(NormalMatrix * normal);
    fcolor = color_vertex(NormSCO, vertexSCO.xyz, matamb, matdiff, matspec, matshin);
#ifdef TWO_SIDED
    fcolorBack = color_vertex(-NormSCO, vertexSCO.xyz, matamb, matdiff, matspec, matshin);
#else
    fcolorBack = fcolor;
#endif
#elif defined(SHADING_NONE)
    fcolor = matdiff;
    fcolorBack = matdiff;
#elif defined(SHADING_PHONG)
    NSCO = NormalMatrix * normal;
    VSCO = vertexSCO.xyz;
#ifndef UNIFORM_MATERIAL
    fmatamb = matamb;
    fmatdiff = matdiff;
    fmatspec = matspec;
    fmatshin = matshin;
#endif
#endif
}
