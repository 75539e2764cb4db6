#version 330 core
// Noms que no diuen el seu paper: el punt i la intensitat del focus, la llum de l'entorn.

in vec3 NSCO;
in vec4 VSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 punt;      // on és el focus (SCA)
uniform vec3 intensitat;
uniform vec3 entorn;

out vec4 FragColor;

vec3 Ambient()
{
    return entorn * fmatamb;
}

vec3 Difus(vec3 NormSCO, vec3 L, vec3 colFocus)
{
    vec3 colRes = vec3(0);
    if (dot(L, NormSCO) > 0)
        colRes = colFocus * fmatdiff * dot(L, NormSCO);
    return colRes;
}

vec3 Especular(vec3 NormSCO, vec3 L, vec4 vertSCO, vec3 colFocus)
{
    vec3 colRes = vec3(0);
    if ((dot(NormSCO, L) < 0) || (fmatshin == 0))
        return colRes;
    vec3 R = reflect(-L, NormSCO);
    vec3 V = normalize(-vertSCO.xyz);
    if (dot(R, V) < 0)
        return colRes;
    float shine = pow(max(0.0, dot(R, V)), fmatshin);
    return fmatspec * colFocus * shine;
}

void main()
{
    vec3 N = normalize(NSCO);
    vec4 puntSCO = view * vec4(punt, 1.0);
    vec3 L = normalize(puntSCO.xyz - VSCO.xyz);
    FragColor = vec4(Ambient() + Difus(N, L, intensitat) + Especular(N, L, VSCO, intensitat), 1);
}
