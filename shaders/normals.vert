// Normals as short lines: the vertex goes to SCO here; normals.geom makes the line.

in vec3 vertex;
in vec3 normal;

uniform mat4 view;
uniform mat4 TG;
uniform mat3 NormalMatrix;

out vec3 PSCO;
out vec3 NSCO;

void main()
{
    PSCO = (view * TG * vec4(vertex, 1.0)).xyz;
    NSCO = normalize(NormalMatrix * normal);
}
