#version 330 core
layout(location = 0) in vec3 unitPosition;  // a vertex of the unit sphere (= its normal)
layout(location = 3) in vec3 centre;        // per instance
uniform mat4 viewProjection;
uniform float radius;
out vec3 worldPos;
out vec3 worldNormal;
out vec2 texCoord;
void main() {
  worldPos = centre + radius * unitPosition;
  worldNormal = unitPosition;
  texCoord = vec2(0.0);
  gl_Position = viewProjection * vec4(worldPos, 1.0);
}
