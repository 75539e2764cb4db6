// Deferred per-fragment lighting, its second pass: one triangle that covers the viewport
// (the scissor box keeps it to the pixels the objects can cover). No attributes.

void main()
{
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(2.0 * corner - 1.0, 0.0, 1.0);
}
