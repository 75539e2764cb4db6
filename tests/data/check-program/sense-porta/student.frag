#version 330 core

// Phong per fragment, un focus d'escena (posFocus en SCA)
in vec3 normalSCO;
in vec3 posSCO;
in vec3 ka;
in vec3 kd;
in vec3 ks;
in float brillantor;

uniform mat4 view;
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec4 FragColor;

vec3 Ambient()
{
    return llumAmbient * ka;
}

vec3 Difus(vec3 N, vec3 L, vec3 colF)
{
    float d = max(0.0, dot(N, L));
    return colF * kd * d;
}

vec3 Especular(vec3 N, vec3 L, vec3 V, vec3 colF)
{
    // falta mirar si el focus il·lumina la cara (N·L > 0)
    vec3 R = reflect(-L, N);
    float s = pow(max(0.0, dot(R, V)), brillantor);
    return ks * colF * s;
}

void main()
{
    vec3 N = normalize(normalSCO);
    vec3 V = normalize(-posSCO);
    vec3 focusSCO = (view * vec4(posFocus, 1.0)).xyz;
    vec3 L = normalize(focusSCO - posSCO);
    vec3 color = Ambient() + Difus(N, L, colFocus) + Especular(N, L, V, colFocus);
    FragColor = vec4(color, 1.0);
}
