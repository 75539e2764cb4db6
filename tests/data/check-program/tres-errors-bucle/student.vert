#version 330 core

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;

out vec3 normalSCO;
out vec3 posSCO;
out vec3 ka;
out vec3 kd;
out vec3 ks;
out float brillantor;

void main()
{
    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));
    normalSCO = NormalMatrix * normal;
    vec4 p = view * TG * vec4(vertex, 1.0);
    posSCO = p.xyz;
    ka = matamb;
    kd = matdiff;
    ks = matspec;
    brillantor = matshin;
    gl_Position = proj * p;
}
