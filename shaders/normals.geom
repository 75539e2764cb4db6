// One line per vertex (VERTEX_NORMALS: from the point along its normal) or per triangle
// (FACE_NORMALS: from the centroid along the face normal, computed from the SCO corners,
// counter-clockwise front as faceNormal() in C++; `orientation` is -1 for a mirroring TG).

#if defined(FACE_NORMALS)
layout(triangles) in;
#else
layout(points) in;
#endif
layout(line_strip, max_vertices = 2) out;

in vec3 PSCO[];
in vec3 NSCO[];

uniform mat4 proj;
uniform vec3 color;
uniform float normalLength;
uniform float orientation;

flat out vec3 fcolor;

void main()
{
#if defined(FACE_NORMALS)
    vec3 p = (PSCO[0] + PSCO[1] + PSCO[2]) / 3.0;
    vec3 c = cross(PSCO[1] - PSCO[0], PSCO[2] - PSCO[0]);
    if (dot(c, c) == 0.0)
        return;
    vec3 n = orientation * normalize(c);
#else
    vec3 p = PSCO[0];
    vec3 n = NSCO[0];
#endif
    fcolor = color;
    gl_Position = proj * vec4(p, 1.0);
    EmitVertex();
    fcolor = color;
    gl_Position = proj * vec4(p + normalLength * n, 1.0);
    EmitVertex();
    EndPrimitive();
}
