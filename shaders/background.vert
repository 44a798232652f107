#version 330 core
// One triangle covering the screen, no vertex buffer needed.
out float screenY;  // 0 at the bottom, 1 at the top
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
  screenY = p.y * 0.5 + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}
