#version 330 core
uniform sampler2D atlas;  // glyph coverage in the red channel
uniform vec4 color;       // sRGB, written as is
in vec2 atlasUv;
out vec4 fragColor;
void main() { fragColor = vec4(color.rgb, color.a * texture(atlas, atlasUv).r); }
