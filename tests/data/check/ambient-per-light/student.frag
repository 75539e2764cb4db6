#version 330 core

in vec3 NSCO;
in vec4 VSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 posFocus[4];
uniform vec3 colFocus[4];
uniform int numFocus;
uniform vec3 llumAmbient;

out vec4 FragColor;

vec3 Difus(vec3 NormSCO, vec3 L, vec3 colF)
{
    vec3 colRes = vec3(0);
    if (dot(L, NormSCO) > 0)
        colRes = colF * fmatdiff * dot(L, NormSCO);
    return colRes;
}

vec3 Especular(vec3 NormSCO, vec3 L, vec4 vertSCO, vec3 colF)
{
    vec3 colRes = vec3(0);
    if ((dot(NormSCO, L) < 0) || (fmatshin == 0))
        return colRes;
    vec3 R = reflect(-L, NormSCO);
    vec3 V = normalize(-vertSCO.xyz);
    if (dot(R, V) < 0)
        return colRes;
    float shine = pow(max(0.0, dot(R, V)), fmatshin);
    return fmatspec * colF * shine;
}

void main()
{
    vec3 N = normalize(NSCO);
    vec3 color = vec3(0);
    for (int i = 0; i < numFocus; ++i) {
        vec3 L = normalize((view * vec4(posFocus[i], 1.0)).xyz - VSCO.xyz);
        color += llumAmbient * fmatamb;
        color += Difus(N, L, colFocus[i]) + Especular(N, L, VSCO, colFocus[i]);
    }
    FragColor = vec4(color, 1);
}
