// Deferred per-fragment lighting, its second pass (src/gl/DeferredLighting.h): each pixel
// that the first pass covered is lit once, by the same color_vertex (lighting.glsl) with the
// same N and P that llum.frag's PHONG would have used there. The first pass's values are read
// in place (GL_EXT_shader_framebuffer_fetch: an `inout` output starts as the pixel's value);
// a pixel no object covered keeps the background.

uniform vec3 slotAmbient[MATERIAL_SLOTS];
uniform vec3 slotDiffuse[MATERIAL_SLOTS];
uniform vec3 slotSpecular[MATERIAL_SLOTS];
uniform float slotShininess[MATERIAL_SLOTS];

layout(location = 0) inout vec4 FragColor;
layout(location = 1) inout vec4 gNormal;
layout(location = 2) inout vec4 gPosition;

void main()
{
    int slot = int(gNormal.w) - 1;
    if (slot < 0)
        return;
    FragColor = vec4(color_vertex(gNormal.xyz, gPosition.xyz, slotAmbient[slot],
                                  slotDiffuse[slot], slotSpecular[slot], slotShininess[slot]),
                     1.0);
}
