#version 330 core
#include "color.glsl"
// The screen as a strip of horizontal bands (no vertex buffer needed): the gradient is
// mixed in linear light per band edge, so the per-pixel work is only interpolation.
uniform vec4 topColor;     // sRGB
uniform vec4 bottomColor;  // sRGB
uniform int bands;
out vec3 color;  // sRGB
void main() {
  float y = float(gl_VertexID >> 1) / float(bands);  // 0 at the bottom, 1 at the top
  vec2 p = vec2(float(gl_VertexID & 1) * 2.0 - 1.0, y * 2.0 - 1.0);
  color = linearToSrgb(mix(srgbToLinear(bottomColor.rgb), srgbToLinear(topColor.rgb), y));
  gl_Position = vec4(p, 0.0, 1.0);
}
