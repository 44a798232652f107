#version 330 core
#include "color.glsl"
// Blinn-Phong with one directional light and a sky/ground ambient, in linear light.
in vec3 worldPos;
in vec3 worldNormal;
in vec2 texCoord;
uniform vec4 color;  // sRGB
uniform int useTexture;
uniform sampler2D tex;  // sRGB texture: sampled as linear
uniform int lit;
uniform int doubleSided;
uniform vec3 lightDirection;  // the way light travels
uniform vec3 lightColor;
uniform float ambient;
uniform float specular;
uniform float shininess;
uniform vec3 eyePosition;
uniform float gridSpacing;  // > 0: draw grid lines every gridSpacing (ground)
uniform vec2 gridCentre;
uniform float gridRadius;  // > 0: the ground's radius, its rim fading out
out vec4 fragColor;

void main() {
  vec4 base = vec4(srgbToLinear(color.rgb), color.a);
  if (useTexture != 0) base *= texture(tex, texCoord);
  vec3 rgb = base.rgb;
  float fromCentre = length(worldPos.xz - gridCentre);
  if (gridSpacing > 0.0) {
    vec2 cell = worldPos.xz / gridSpacing;
    vec2 distanceToLine = abs(fract(cell - 0.5) - 0.5) / max(fwidth(cell), vec2(1e-6));
    float line = 1.0 - min(min(distanceToLine.x, distanceToLine.y), 1.0);
    float fade = 1.0 - smoothstep(0.3 * gridRadius, gridRadius, fromCentre);
    // Lines thinner than a pixel far away would shimmer: fade them as cells shrink.
    float cellPixels = 1.0 / max(max(fwidth(cell).x, fwidth(cell).y), 1e-6);
    rgb = mix(rgb, rgb * 1.8 + 0.01, 0.45 * line * fade * smoothstep(3.0, 12.0, cellPixels));
  }
  if (gridRadius > 0.0) {
    // The ground's far part melts into the background instead of ending in a hard horizon.
    base.a *= 1.0 - smoothstep(0.55 * gridRadius, gridRadius, fromCentre);
  }
  if (lit != 0) {
    vec3 n = worldNormal;
    if (dot(n, n) < 0.25) {
      n = cross(dFdx(worldPos), dFdy(worldPos));  // flat: faces the viewer by construction
    } else if (doubleSided != 0 && !gl_FrontFacing) {
      n = -n;
    }
    n = normalize(n);
    vec3 l = normalize(-lightDirection);
    vec3 v = normalize(eyePosition - worldPos);
    float diffuse = max(dot(n, l), 0.0);
    float spec = 0.0;
    if (diffuse > 0.0) spec = specular * pow(max(dot(n, normalize(l + v)), 0.0), shininess);
    float sky = ambient * mix(0.6, 1.0, n.y * 0.5 + 0.5);
    rgb = rgb * lightColor * (sky + (1.0 - ambient) * diffuse) + lightColor * spec;
  }
  fragColor = vec4(linearToSrgb(rgb), base.a);
}
