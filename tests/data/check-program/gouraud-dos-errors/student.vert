#version 330 core

// Gouraud: la il·luminació al vertex shader; focus d'escena (SCA) i focus de càmera
in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;

uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 colorVertex;

vec3 Ambient()
{
    return llumAmbient * matamb;
}

vec3 Difus(vec3 N, vec3 L, vec3 colF)
{
    vec3 colRes = vec3(0.0);
    if (dot(N, L) > 0.0)
        colRes = colF * matdiff * dot(N, L);
    return colRes;
}

vec3 Especular(vec3 N, vec3 L, vec3 V, vec3 colF)
{
    vec3 colRes = vec3(0.0);
    if (dot(N, L) <= 0.0 || matshin == 0.0)
        return colRes;
    vec3 R = reflect(-L, N);
    if (dot(R, V) < 0.0)
        return colRes;
    float brillantor = 10.0;
    return matspec * colF * pow(max(0.0, dot(R, V)), brillantor);
}

void main()
{
    vec4 vSCO = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 V = normalize(-vSCO.xyz);
    vec3 L = normalize(posFocus - vSCO.xyz);
    colorVertex = Ambient() + Difus(N, L, colFocus) + Especular(N, L, V, colFocus);
    gl_Position = proj * vSCO;
}
