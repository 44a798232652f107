#version 330 core
uniform vec4 color;  // sRGB, written as is
out vec4 fragColor;
void main() { fragColor = color; }
