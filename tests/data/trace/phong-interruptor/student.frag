#version 330 core

in vec3 NormSCO;
in vec3 vertSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;
uniform int modeLlum;   // 0: focus de l'escena, 1: focus de càmera

out vec4 FragColor;

void calculaL(in vec3 posF, out vec3 L, out float dist)
{
    L = posF - vertSCO;
    dist = length(L);
    L = L / dist;
}

vec3 Phong(vec3 N, vec3 L, vec3 V)
{
    float NL = dot(N, L);
    if (NL <= 0.0)
        return vec3(0.0);
    vec3 difus = colFocus * fmatdiff * NL;
    vec3 R = reflect(-L, N);
    float RV = max(0.0, dot(R, V));
    if (fmatshin == 0.0)
        return difus;
    return difus + fmatspec * colFocus * pow(RV, fmatshin);
}

void main()
{
    vec3 N = normalize(NormSCO);
    vec3 V = normalize(-vertSCO);
    vec3 posF;
    if (modeLlum == 0)
        posF = (view * vec4(posFocus, 1.0)).xyz;
    else
        posF = vec3(0.0);
    vec3 L;
    float d;
    calculaL(posF, L, d);
    vec3 color = llumAmbient * fmatamb;
    color += Phong(N, L, V);
    FragColor = vec4(color, 1.0);
}
