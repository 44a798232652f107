#version 330 core
// The splat buffer's bytes, pixel for pixel (added with glBlendFunc(GL_ONE, GL_ONE)).
uniform sampler2D splat;
out vec4 fragColor;
void main() {
  fragColor = texelFetch(splat, ivec2(gl_FragCoord.xy), 0);
}
