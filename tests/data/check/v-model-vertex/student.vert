#version 330 core

in vec3 vertex;
in vec3 normal;

in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 Proj;
uniform mat4 View;
uniform mat4 TG;

uniform vec4 posFocus;
uniform vec3 colFocus;
vec3 llumAmbient = vec3(0.2, 0.2, 0.2);

out vec3 fcolor;

vec3 Ambient()
{
    return llumAmbient * matamb;
}

vec3 Difus(vec3 NormSCO, vec3 L, vec3 colFoc)
{
    vec3 colRes = vec3(0);
    if (dot(L, NormSCO) > 0)
        colRes = colFoc * matdiff * dot(L, NormSCO);
    return colRes;
}

vec3 Especular(vec3 NormSCO, vec3 L, vec4 vertSCO, vec3 colFoc)
{
    vec3 colRes = vec3(0);
    if ((dot(NormSCO, L) < 0) || (matshin == 0))
        return colRes;
    vec3 R = reflect(-L, NormSCO);
    vec3 V = normalize(-vertex); // la posicio del vertex
    if (dot(R, V) < 0)
        return colRes;
    float shine = pow(max(0.0, dot(R, V)), matshin);
    return matspec * colFoc * shine;
}

void main()
{
    mat3 NormalMatrix = inverse(transpose(mat3(View * TG)));
    vec3 NormSCO = normalize(NormalMatrix * normal);
    vec4 vertexSCO = View * TG * vec4(vertex, 1.0);
    vec4 focusSCO = View * posFocus;
    vec3 LSCO = normalize(focusSCO.xyz - vertexSCO.xyz);
    fcolor = Ambient() + Difus(NormSCO, LSCO, colFocus) + Especular(NormSCO, LSCO, vertexSCO, colFocus);
    gl_Position = Proj * View * TG * vec4(vertex, 1.0);
}
