// The stages disagree on fcolor's type (vec3 out, vec4 in): it compiles, it does not link.
#version 330 core

in vec4 fcolor;
out vec4 FragColor;

void main()
{
    FragColor = fcolor;
}
