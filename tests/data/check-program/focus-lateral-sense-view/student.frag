#version 330 core
// Tres focus amb noms propis: el lateral (posFocusLateral, en SCA) es fa servir sense view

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
uniform vec3 posFocusLateral;    // un altre focus d'escena, en SCA
uniform vec3 colFocusLateral;
uniform vec3 colFocusCamera;     // el focus de càmera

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
    vec3 Lesc = normalize((view * vec4(posFocus, 1.0)).xyz - vertSCO);
    vec3 Llat = normalize(posFocusLateral - vertSCO);
    vec3 Lcam = normalize(-vertSCO);
    vec3 color = Ambient();
    color += Difus(N, Lesc, colFocus) + Especular(N, Lesc, V, colFocus);
    color += Difus(N, Llat, colFocusLateral) + Especular(N, Llat, V, colFocusLateral);
    color += Difus(N, Lcam, colFocusCamera) + Especular(N, Lcam, V, colFocusCamera);
    FragColor = vec4(color, 1.0);
}
