#version 330 core

// Dos focus d'escena en un vector (SCA), recorreguts amb un bucle
in vec3 NormSCO;
in vec3 vertSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 posFocus[2];
uniform vec3 colFocus[2];
uniform vec3 llumAmbient;

out vec4 FragColor;

vec3 Ambient()
{
    return llumAmbient * fmatamb;
}

vec3 Difus(vec3 N, vec3 L, vec3 colF)
{
    vec3 colRes = vec3(0.0);
    if (dot(N, L) > 0.0)
        colRes = colF * fmatdiff * dot(N, L);
    return colRes;
}

vec3 Especular(vec3 N, vec3 L, vec3 V, vec3 colF)
{
    vec3 colRes = vec3(0.0);
    if (dot(N, L) <= 0.0 || fmatshin == 0.0)
        return colRes;
    vec3 R = reflect(-L, N);
    colRes = fmatspec * colF * pow(max(0.0, dot(R, V)), fmatshin);
    return colRes;
}

void main()
{
    vec3 N = normalize(NormSCO);
    vec3 V = normalize(-vertSCO);
    vec3 color = Ambient();
    for (int i = 0; i < 2; i++) {
        vec3 focus = (view * vec4(posFocus[i], 0.0)).xyz;
        vec3 L = normalize(focus - vertSCO);
        color += Difus(N, L, colFocus[i]) + Especular(N, L, V, colFocus[i]);
    }
    FragColor = vec4(color, 1.0);
}
