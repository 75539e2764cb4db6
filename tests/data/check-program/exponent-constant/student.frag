#version 330 core

// Dos focus: un d'escena (posFocus, SCA) i un de càmera (colFocusCamera, a l'observador)
in vec3 normalSCO;
in vec3 posSCO;
in vec3 ka;
in vec3 kd;
in vec3 ks;
in float brillantor;

uniform mat4 view;
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 colFocusCamera;
uniform vec3 llumAmbient;

out vec4 FragColor;

const float exponent = 10.0;

vec3 Ambient()
{
    return llumAmbient * ka;
}

vec3 Difus(vec3 N, vec3 L, vec3 colF)
{
    vec3 colRes = vec3(0.0);
    if (dot(N, L) > 0.0)
        colRes = colF * kd * dot(N, L);
    return colRes;
}

vec3 Especular(vec3 N, vec3 L, vec3 V, vec3 colF)
{
    vec3 colRes = vec3(0.0);
    if (dot(N, L) <= 0.0 || brillantor == 0.0)
        return colRes;
    vec3 R = reflect(-L, N);
    float RV = max(0.0, dot(R, V));
    colRes = ks * colF * pow(RV, exponent);
    return colRes;
}

vec3 Phong(vec3 N, vec3 L, vec3 V, vec3 colF)
{
    return Ambient() + Difus(N, L, colF) + Especular(N, L, V, colF);
}

void main()
{
    vec3 N = normalize(normalSCO);
    vec3 V = normalize(-posSCO);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - posSCO);
    vec3 Lcam = normalize(-posSCO);
    vec3 color = Ambient() + Difus(N, L, colFocus) + Phong(N, L, V, colFocus);
    color += Difus(N, Lcam, colFocusCamera) + Especular(N, Lcam, V, colFocusCamera);
    FragColor = vec4(color, 1.0);
}
