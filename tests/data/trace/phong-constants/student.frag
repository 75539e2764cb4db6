#version 330 core

in vec3 NormSCO;
in vec3 vertSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;

out vec4 FragColor;

const int NUM_FOCUS = 2;
vec3 llumAmbient = vec3(0.2, 0.2, 0.2);
vec3 posFocus[NUM_FOCUS] = vec3[](vec3(1, 2, 2), vec3(-2, 0, 1)); // en SCA
const vec3 colFocus = vec3(0.8, 0.8, 0.8);

vec3 Ambient() { return llumAmbient * fmatamb; }

vec3 Difus(vec3 N, vec3 L)
{
    return colFocus * fmatdiff * max(0.0, dot(N, L));
}

vec3 Especular(vec3 N, vec3 L, vec3 V)
{
    if (dot(N, L) <= 0.0 || fmatshin == 0.0) return vec3(0.0);
    vec3 R = reflect(-L, N);
    return fmatspec * colFocus * pow(max(0.0, dot(R, V)), fmatshin);
}

void main()
{
    vec3 N = normalize(NormSCO);
    vec3 V = normalize(-vertSCO);
    vec3 suma = Ambient();
    for (int i = 0; i < NUM_FOCUS; i++) {
        vec3 L = normalize((view * vec4(posFocus[i], 1)).xyz - vertSCO);
        suma += Difus(N, L) + Especular(N, L, V);
    }
    FragColor = vec4(suma, 1.0);
}
