#version 330 core

in vec3 NSCO;
in vec4 VSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 llum1; // en SCA
uniform vec3 llum2;
uniform vec3 colLlum1;
uniform vec3 colLlum2;

vec3 llumAmbient = vec3(0.2, 0.2, 0.2);

out vec4 FragColor;

vec3 Ambient()
{
    return llumAmbient * fmatamb;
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
    vec3 NormSCO = normalize(NSCO);
    vec3 L0 = normalize((view * vec4(llum1, 1.0)).xyz - VSCO.xyz);
    vec3 L1 = normalize((view * vec4(llum2, 1.0)).xyz - VSCO.xyz);
    vec3 color = Ambient();
    color += Difus(NormSCO, L0, colLlum1) + Especular(NormSCO, L0, VSCO, colLlum1);
    color += Difus(NormSCO, L1, colLlum2) + Especular(NormSCO, L1, VSCO, colLlum2);
    FragColor = vec4(color, 1);
}
