#version 330 core
// Draft-quality sprites (render/quality.h): one GL point per sprite instead of an instanced
// quad, a quarter of the vertices (llvmpipe's per-vertex work is the cost). Square in pixels:
// the quad's world side projected at the centre's depth.
layout(location = 0) in vec3 centre;
layout(location = 1) in vec4 spriteColor;
uniform mat4 viewProjection;
uniform float pixelsPerUnit;  // at clip w = 1: projection[1][1] * viewport height / 2
uniform float size;           // world units (side)
out vec4 color;
void main() {
  color = spriteColor;
  gl_Position = viewProjection * vec4(centre, 1.0);
  gl_PointSize = max(1.0, size * pixelsPerUnit / max(gl_Position.w, 1e-6));
}
