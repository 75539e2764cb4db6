#version 330 core

// Focus d'escena (SCA) i focus de càmera; Lambert() i Phong() separats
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

vec3 Ambient()
{
    return llumAmbient * ka;
}

vec3 Difus(vec3 N, vec3 L, vec3 colF)
{
    return colF * kd * max(0.0, dot(L, N));
}

vec3 Especular(vec3 N, vec3 L, vec3 V, vec3 colF)
{
    if (brillantor == 0.0)
        return vec3(0.0);
    vec3 R = reflect(-L, N);
    return ks * colF * pow(max(0.0, dot(R, V)), brillantor);
}

vec3 Lambert(vec3 N, vec3 L, vec3 colF)
{
    return Ambient() + Difus(N, L, colF);
}

vec3 Phong(vec3 N, vec3 L, vec3 V, vec3 colF)
{
    return Lambert(N, L, colF) + Especular(N, L, V, colF);
}

void main()
{
    vec3 N = normalize(normalSCO);
    vec3 V = normalize(-posSCO);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - posSCO);
    vec3 Lcam = normalize(-posSCO);
    vec3 suma = Lambert(N, L, colFocus) + Phong(N, L, V, colFocus);
    suma += Difus(N, Lcam, colFocusCamera) + Especular(N, Lcam, V, colFocusCamera);
    FragColor = vec4(suma, 1.0);
}
