#version 330 core
in vec3 color;
out vec4 fragColor;
void main() {
  // A fixed +-0.5/255 dither pattern (same every frame) breaks the gradient's 8-bit banding.
  float noise = fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
  fragColor = vec4(color + (noise - 0.5) / 255.0, 1.0);
}
