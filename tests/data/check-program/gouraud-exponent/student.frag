#version 330 core

in vec3 colorVertex;
out vec4 FragColor;

void main()
{
    FragColor = vec4(colorVertex, 1.0);
}
