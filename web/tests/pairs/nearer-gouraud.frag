#version 330 core

// Per fragment, with two mistakes that make the picture nearer the per-vertex reference
// than the per-fragment one: the highlight's exponent is squared (a pin-point highlight,
// where Gouraud's is smeared away between the vertices) and the diffuse term has no gate
// (the side away from the light goes darker than the ambient alone).

in vec3 NSCO;
in vec4 VSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 posFocus;
uniform vec3 If;
uniform vec3 Ia;

out vec4 FragColor;

vec3 Ambient()
{
    return Ia * fmatamb;
}

vec3 Difus(vec3 NormSCO, vec3 L, vec3 colFocus)
{
    return colFocus * fmatdiff * dot(L, NormSCO);
}

vec3 Especular(vec3 NormSCO, vec3 L, vec4 vertSCO, vec3 colFocus)
{
    if (dot(NormSCO, L) < 0.0)
        return vec3(0.0);
    vec3 R = reflect(-L, NormSCO);
    vec3 V = normalize(-vertSCO.xyz);
    float brillantor = pow(max(0.0, dot(R, V)), fmatshin * fmatshin);
    return fmatspec * colFocus * brillantor;
}

void main()
{
    vec3 N = normalize(NSCO);
    vec3 focusSCO = (view * vec4(posFocus, 1.0)).xyz;
    vec3 L = normalize(focusSCO - VSCO.xyz);
    FragColor = vec4(Ambient() + Difus(N, L, If) + Especular(N, L, VSCO, If), 1.0);
}
