#version 330 core

// Tres focus d'escena en un vector (SCA); el bucle en fa numFocus
in vec3 normalSCO;
in vec3 posSCO;
in vec3 ka;
in vec3 kd;
in vec3 ks;
in float brillantor;

uniform mat4 view;
uniform vec3 posFocus[3];
uniform vec3 colFocus[3];
uniform int numFocus;
uniform vec3 llumAmbient;

out vec4 FragColor;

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
    if (brillantor == 0.0)
        return colRes;
    vec3 R = reflect(-L, N);
    colRes = ks * colF * pow(max(0.0, dot(R, V)), brillantor);
    return colRes;
}

void main()
{
    vec3 N = normalize(normalSCO);
    vec3 V = normalize(-posSCO);
    vec3 color;
    for (int i = 0; i < numFocus; i++) {
        vec3 focus = (view * vec4(posFocus[i], 1.0)).xyz;
        vec3 L = normalize(focus - posSCO);
        color += Ambient() + Difus(N, L, colFocus[i]) + Especular(N, L, V, colFocus[i]);
    }
    FragColor = vec4(color, 1.0);
}
