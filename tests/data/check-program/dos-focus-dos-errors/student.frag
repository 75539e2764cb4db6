#version 330 core

// Focus d'escena (posFocus, en SCA) i focus de càmera a l'observador (colFocusCam)

in vec3 NormSCO;
in vec3 vertSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 posFocus;   // en SCA
uniform vec3 colFocus;
uniform vec3 llumAmbient;
uniform vec3 colFocusCam;

out vec4 FragColor;

vec3 Ambient()
{
    return llumAmbient * fmatamb;
}

vec3 Difus(vec3 N, vec3 L, vec3 colF)
{
    vec3 colRes = vec3(0);
    if (dot(L, N) > 0)
        colRes = colF * fmatdiff * dot(L, N);
    return colRes;
}

vec3 Especular(vec3 N, vec3 L, vec3 V, vec3 colF)
{
    vec3 colRes = vec3(0);
    if ((dot(N, L) < 0) || (fmatshin == 0))
        return colRes;
    vec3 R = reflect(-L, N);
    if (dot(R, V) < 0)
        return colRes;
    float shine = pow(max(0.0, dot(R, V)), fmatshin);
    return fmatspec * colF * shine;
}

void main()
{
    vec3 N = normalize(NormSCO);
    vec3 V = normalize(-vertSCO);
    vec3 L = normalize(posFocus - vertSCO);
    vec3 Lcam = normalize(-vertSCO);
    vec3 color = Ambient() + Difus(N, L, colFocus) + Especular(N, L, V, colFocus);
    color += Difus(N, Lcam, colFocusCam);
    FragColor = vec4(color, 1);
}
