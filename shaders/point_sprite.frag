#version 330 core
#include "color.glsl"
// sprite.frag's textured path, the corner taken from the point's own coordinates.
in vec4 color;  // sRGB
uniform sampler2D tex;   // sRGB texture
uniform int texDecoded;  // 1: the sampler decoded it to linear; 0: raw sRGB bytes
out vec4 fragColor;
void main() {
  vec4 t = texture(tex, gl_PointCoord);  // y down, as the quad's 0.5 - corner.y / 2
  vec3 texColor = texDecoded != 0 ? linearToSrgb(t.rgb) : t.rgb;
  fragColor = vec4(color.rgb * texColor, color.a * t.a);
}
