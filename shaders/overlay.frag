// One flat colour per overlay primitive; a light marker is a disc with a dark rim.

flat in vec3 fcolor;
out vec4 FragColor;

void main()
{
#if defined(MARKERS)
    float r = length(gl_PointCoord - vec2(0.5));
    if (r > 0.5)
        discard;
    FragColor = vec4(r > 0.35 ? vec3(0.0) : fcolor, 1.0);
#else
    FragColor = vec4(fcolor, 1.0);
#endif
}
