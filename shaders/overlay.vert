// Overlays drawn over the lit image: the wireframe (the object's own triangles as lines,
// WIREFRAME) and the light markers (one point per light, MARKERS, no vertex buffer).

uniform mat4 proj;
uniform vec3 color;

#if defined(WIREFRAME)
in vec3 vertex;
uniform mat4 view;
uniform mat4 TG;
#elif defined(MARKERS)
uniform vec4 markerPos[8]; // SCO
uniform vec3 markerColor[8];
uniform float markerSize;
#endif

flat out vec3 fcolor;

void main()
{
#if defined(WIREFRAME)
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
    fcolor = color;
#elif defined(MARKERS)
    gl_Position = proj * markerPos[gl_VertexID];
    gl_PointSize = markerSize;
    fcolor = markerColor[gl_VertexID];
#endif
}
