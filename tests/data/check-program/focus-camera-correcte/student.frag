#version 330 core

// Dos focus: el de l'escena (posFocus, en SCA) i el de la càmera (posFocusCam, en SCO: es fa servir tal com ve)
in vec3 NormSCO;
in vec3 vertSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 posFocusCam;
uniform vec3 colFocusCam;
uniform vec3 llumAmbient;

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
    vec4 focusSCO = view * vec4(posFocus, 1.0);
    vec3 L = normalize(focusSCO.xyz - vertSCO);
    vec3 Lcam = normalize(posFocusCam - vertSCO);
    vec3 color = Ambient() + Difus(N, L, colFocus) + Especular(N, L, V, colFocus);
    color += Difus(N, Lcam, colFocusCam) + Especular(N, Lcam, V, colFocusCam);
    FragColor = vec4(color, 1);
}
