#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;  // (0,0,0) when the mesh has none: flat shading
layout(location = 2) in vec2 uv;
uniform mat4 viewProjection;
out vec3 worldPos;
out vec3 worldNormal;
out vec2 texCoord;
void main() {
  worldPos = position;
  worldNormal = normal;
  texCoord = vec2(uv.x, 1.0 - uv.y);  // textures are stored top row first
  gl_Position = viewProjection * vec4(position, 1.0);
}
