#version 330 core

in vec3 NSCO;
in vec4 VSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 posObs;  // la posicio de la camera, en SCA

// Valors per defecte
vec3 posFocus = vec3(1.0, 1.0, 1.0);  // en SCA
vec3 colFocus = vec3(0.8, 0.8, 0.8);
vec3 llumAmbient = vec3(0.2, 0.2, 0.2);

out vec4 FragColor;

vec3 Ambient() {
    return llumAmbient * fmatamb;
}

vec3 Difus (vec3 NormSCO, vec3 L, vec3 colFocus)
{
    // Tant sols retorna el terme difús
    vec3 colRes = vec3(0);
    if (dot (L, NormSCO) > 0)
      colRes = colFocus * fmatdiff * dot (L, NormSCO);
    return (colRes);
}

vec3 Especular (vec3 NormSCO, vec3 L, vec4 vertSCO, vec3 colFocus)
{
    vec3 colRes = vec3(0);
    if ((dot(NormSCO,L) < 0) || (fmatshin == 0))
      return colRes;
    vec3 R = reflect(-L, NormSCO); // equival a: 2.0*dot(NormSCO,L)*NormSCO - L;
    vec3 V = normalize((view * vec4(posObs, 1.0)).xyz - vertSCO.xyz);
    if (dot(R, V) < 0)
      return colRes;
    float shine = pow(max(0.0, dot(R, V)), fmatshin);
    return (fmatspec * colFocus * shine);
}

void main()
{
    vec3 N = normalize(NSCO);
    vec4 posFocusSCO = view * vec4(posFocus, 1.0);
    vec3 L = normalize(posFocusSCO.xyz - VSCO.xyz);
    FragColor = vec4(Ambient() + Difus(N, L, colFocus) + Especular(N, L, VSCO, colFocus), 1);
}
