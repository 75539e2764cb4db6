#version 330 core

in vec3 NormSCO;
in vec3 vertSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 posFocus;     // focus de l'escena, en SCA
uniform vec3 colFocus;
uniform vec3 llumAmbient;
uniform bool focusCamera;  // true: el focus a la càmera (SCO), false: el de l'escena

out vec4 FragColor;

vec3 Ambient()
{
    return llumAmbient * fmatamb;
}

vec3 Difus(vec3 N, vec3 L)
{
    vec3 colRes = vec3(0);
    if (dot(L, N) > 0)
        colRes = colFocus * fmatdiff * dot(L, N);
    return colRes;
}

vec3 Especular(vec3 N, vec3 L, vec3 V)
{
    vec3 colRes = vec3(0);
    if ((dot(N, L) < 0) || (fmatshin == 0))
        return colRes;
    vec3 R = reflect(-L, N);
    if (dot(R, V) < 0)
        return colRes;
    float shine = pow(max(0.0, dot(R, V)), fmatshin);
    return fmatspec * colFocus * shine;
}

void main()
{
    vec3 N = normalize(NormSCO);
    vec3 V = normalize(-vertSCO);
    vec3 color;
    if (focusCamera) {
        // focus de càmera: a l'origen de SCO
        vec3 L = normalize(-vertSCO);
        color = Difus(N, L) + Especular(N, L, V);
    } else {
        vec3 posF = (view * vec4(posFocus, 1.0)).xyz;
        vec3 L = normalize(posF - vertSCO);
        color = Ambient() + Difus(N, L) + Especular(N, L, V);
    }
    FragColor = vec4(color, 1.0);
}
