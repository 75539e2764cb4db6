// Fragment shader of every shading mode. PHONG lights here, per fragment, from the
// interpolated N (normalised again: interpolation shortens it) and V in SCO, with the
// material interpolated from the vertices or, under UNIFORM_MATERIAL, the object's uniforms.

#ifdef EARLY_TESTS
// The counting variant: the depth test before the shader, as the timed program has it (its
// shader has no side effects), so fragments hidden when drawn are not counted as lit.
layout(early_fragment_tests) in;
#endif

#if defined(SHADING_FLAT)
flat in vec3 fcolor;
flat in vec3 fcolorBack;
#elif defined(SHADING_GOURAUD) || defined(SHADING_NONE)
in vec3 fcolor;
in vec3 fcolorBack;
#elif defined(SHADING_PHONG)
in vec3 NSCO;
in vec3 VSCO;
#ifdef UNIFORM_MATERIAL
uniform vec3 matamb;
uniform vec3 matdiff;
uniform vec3 matspec;
uniform float matshin;
// main() below reads the f* names either way.
#define fmatamb matamb
#define fmatdiff matdiff
#define fmatspec matspec
#define fmatshin matshin
#else
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;
#endif
#endif

#ifdef GBUFFER
// Deferred per-fragment lighting, its first pass (src/gl/DeferredLighting.h): the unit
// normal and the point in SCO of the nearest fragment, and the object's material slot (0:
// no object), for deferred.frag to light each covered pixel once.
uniform float materialSlot;
layout(location = 1) out vec4 gNormal;
layout(location = 2) out vec4 gPosition;
#else
out vec4 FragColor;
#endif

void main()
{
#if defined(SHADING_PHONG)
    vec3 N = normalize(NSCO);
#ifdef TWO_SIDED
    if (!gl_FrontFacing)
        N = -N;
#endif
#ifdef GBUFFER
    gNormal = vec4(N, materialSlot);
    gPosition = vec4(VSCO, 1.0);
#else
    FragColor = vec4(color_vertex(N, VSCO, fmatamb, fmatdiff, fmatspec, fmatshin), 1.0);
#endif
#elif defined(SHADING_TRIVIAL)
    FragColor = vec4(1.0);
#else
    // The unclamped interpolated colour; the framebuffer clamps it when it is written.
    FragColor = vec4(gl_FrontFacing ? fcolor : fcolorBack, 1.0);
#endif
}
