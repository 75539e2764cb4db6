#version 330 core

// Phong per fragment, correct while the light is near: a student's "les llums llunyanes" that
// never ends once the light is more than 10 units to the right (posFocus.x > 10, in SCA). The
// trial (llum check's first probe, its light at x = 2) draws; moving the light there hangs.

#define S acc = sin(acc * 1.37 + 0.11);
#define S8 S S S S S S S S
#define S64 S8 S8 S8 S8 S8 S8 S8 S8

in vec3 NSCO;
in vec4 VSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 posFocus;
uniform vec3 If;
uniform vec3 Ia;

out vec4 FragColor;

const float LLUNY = 10.0;

vec3 Ambient()
{
    return Ia * fmatamb;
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
    vec3 NSCO_norm = normalize(NSCO);
    vec4 focusSCO = view * vec4(posFocus, 1.0);
    vec3 L = normalize(focusSCO.xyz - VSCO.xyz);
    FragColor = vec4(Ambient() + Difus(NSCO_norm, L, If) + Especular(NSCO_norm, L, VSCO, If), 1);
    // Oops: a far light "attenuated" by a loop that never ends (i stays in 0..999). Each turn
    // is made dear, as in infinite-loop: llvmpipe was seen to cut runaway loops short.
    if (posFocus.x > LLUNY) {
        float acc = fmatshin;
        int i = int(fmatshin);
        while (i >= 0) {
            S64
            i = (i * 7 + 1) % 1000;
        }
        FragColor.r += fract(acc) * 1e-3 + float(i);
    }
}
