#version 330 core
#include "color.glsl"
in vec2 corner;
in vec4 color;  // sRGB
uniform sampler2D tex;  // sRGB texture
uniform int texDecoded;  // 1: the sampler decoded it to linear; 0: raw sRGB bytes
uniform int disk;         // 1: a round point with an anti-aliased rim instead of the texture
uniform float size;       // pixels, for the rim width of disks
uniform float discardBelow;  // without MSAA, disks cut at alpha 0.5 (no alpha-to-coverage)
out vec4 fragColor;
void main() {
  if (disk != 0) {
    float r = length(corner);
    float alpha = clamp((1.0 - r) * 0.5 * size + 0.5, 0.0, 1.0);
    if (alpha < discardBelow) discard;
    fragColor = vec4(color.rgb, color.a * alpha);
  } else {
    vec4 t = texture(tex, vec2(corner.x * 0.5 + 0.5, 0.5 - corner.y * 0.5));
    vec3 texColor = texDecoded != 0 ? linearToSrgb(t.rgb) : t.rgb;
    fragColor = vec4(color.rgb * texColor, color.a * t.a);
  }
}
