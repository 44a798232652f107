#version 330 core
layout(location = 0) in vec2 pixel;  // from the frame's top-left corner, y down
layout(location = 1) in vec2 uv;     // in the glyph atlas
uniform vec2 viewport;
uniform vec2 offset;  // pixels (the shadow pass)
out vec2 atlasUv;
void main() {
  vec2 p = pixel + offset;
  atlasUv = uv;
  gl_Position = vec4(p.x / viewport.x * 2.0 - 1.0, 1.0 - p.y / viewport.y * 2.0, 0.0, 1.0);
}
