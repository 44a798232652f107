#version 330 core
// Camera-facing quads, one instance per sprite: four corners from gl_VertexID (strip).
layout(location = 0) in vec3 centre;
layout(location = 1) in vec4 spriteColor;
uniform mat4 viewProjection;
uniform vec3 cameraRight;
uniform vec3 cameraUp;
uniform float size;      // world units (side), or pixels when sizeInPixels != 0
uniform int sizeInPixels;
uniform vec2 viewport;
out vec2 corner;  // -1..1 across the quad
out vec4 color;
void main() {
  corner = vec2(float(gl_VertexID & 1) * 2.0 - 1.0, float(gl_VertexID >> 1) * 2.0 - 1.0);
  color = spriteColor;
  if (sizeInPixels != 0) {
    vec4 clip = viewProjection * vec4(centre, 1.0);
    clip.xy += corner * size / viewport * clip.w;
    gl_Position = clip;
  } else {
    vec3 p = centre + 0.5 * size * (corner.x * cameraRight + corner.y * cameraUp);
    gl_Position = viewProjection * vec4(p, 1.0);
  }
}
