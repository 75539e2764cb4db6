#version 330 core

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
    vec3 colRes = vec3(0);
    if (dot(L, NormSCO) > 0)
        colRes = colFocus * fmatdiff * dot(L, NormSCO);
    return colRes;
}

vec3 Especular(vec3 NormSCO, vec3 L, vec4 vertSCO, vec3 colFocus)
{
    vec3 colRes = vec3(0);
    if ((dot(NormSCO, L) < 0) || (fmatshin == 0))
        return colRes;
    vec3 R = reflect(-L, NormSCO);
    vec3 V = normalize(-vertSCO.xyz);
    if (dot(R, V) < 0)
        return colRes;
    float shine = pow(max(0.0, dot(R, V)), fmatshin);
    return fmatspec * colFocus * shine;
}

void main()
{
    vec3 NSCO_norm = NSCO;  // la normal ja és unitària
    vec4 focusSCO = vec4(posFocus, 1.0);
    vec3 L = normalize(focusSCO.xyz - VSCO.xyz);
    FragColor = vec4(Ambient() + Difus(NSCO_norm, L, If) + Especular(NSCO_norm, L, VSCO, If), 1);
}
