#version 330 core
// Screen-space wide lines and arrow heads, one instance per segment (a -> b).
// shape 0: a quad of widthPixels around the segment (4 vertices, strip);
// shape 1: a filled triangle at b pointing along the segment (3 vertices).
layout(location = 0) in vec3 a;
layout(location = 1) in vec3 b;
uniform mat4 view;
uniform mat4 projection;
uniform vec2 viewport;
uniform float widthPixels;
uniform float nearPlane;
uniform int shape;
uniform float capLength;  // times widthPixels/2 added beyond each end (square caps)

vec3 pullInFrontOfNear(vec3 p, vec3 q) {  // view space; moves p towards q onto z = -near
  float zLimit = -nearPlane * 1.001;
  if (p.z <= zLimit) return p;
  float t = (zLimit - p.z) / (q.z - p.z);
  return p + t * (q - p);
}

void main() {
  vec3 va = (view * vec4(a, 1.0)).xyz, vb = (view * vec4(b, 1.0)).xyz;
  float zLimit = -nearPlane * 1.001;
  if (va.z > zLimit && vb.z > zLimit) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // wholly behind the camera: outside the clip box
    return;
  }
  vec3 pa = pullInFrontOfNear(va, vb), pb = pullInFrontOfNear(vb, va);
  vec4 ca = projection * vec4(pa, 1.0), cb = projection * vec4(pb, 1.0);
  vec2 sa = ca.xy / ca.w * 0.5 * viewport, sb = cb.xy / cb.w * 0.5 * viewport;  // pixels
  vec2 d = sb - sa;
  float len = length(d);
  vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 side = vec2(-dir.y, dir.x);
  vec4 clip;
  vec2 offset;
  if (shape == 0) {
    int end = gl_VertexID >> 1;
    float s = float(gl_VertexID & 1) * 2.0 - 1.0;
    clip = end == 0 ? ca : cb;
    offset = side * s * 0.5 * widthPixels +
             dir * (float(end) * 2.0 - 1.0) * 0.5 * widthPixels * capLength;
  } else {
    float headLength = min(4.0 * widthPixels + 4.0, 0.5 * len);
    float headHalfWidth = 0.6 * headLength;
    clip = cb;
    if (gl_VertexID == 0) offset = vec2(0.0);
    else offset = -dir * headLength + side * (gl_VertexID == 1 ? 1.0 : -1.0) * headHalfWidth;
  }
  clip.xy += offset / (0.5 * viewport) * clip.w;
  gl_Position = clip;
}
