#include "bench/render/bare_sprites.h"

#include <GL/glew.h>

#include <stdexcept>

namespace opensim::render::bench {
namespace {

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 centre;
uniform mat4 vp; uniform vec3 right; uniform vec3 up; uniform float size;
out vec2 uv;
void main() {
  vec2 c = vec2(float(gl_VertexID & 1) * 2.0 - 1.0, float(gl_VertexID >> 1) * 2.0 - 1.0);
  uv = c * 0.5 + 0.5;
  gl_Position = vp * vec4(centre + 0.5 * size * (c.x * right + c.y * up), 1.0);
})";
const char* kFragment = R"(#version 330 core
in vec2 uv; uniform sampler2D tex; uniform vec4 colour; out vec4 o;
void main() { o = colour * texture(tex, uv); })";

const char* kPointVertex = R"(#version 330 core
layout(location = 0) in vec3 centre;
uniform mat4 vp; uniform float pixelsPerUnit; uniform float size;
void main() {
  gl_Position = vp * vec4(centre, 1.0);
  gl_PointSize = max(1.0, size * pixelsPerUnit / max(gl_Position.w, 1e-6));
})";
const char* kPointFragment = R"(#version 330 core
uniform sampler2D tex; uniform vec4 colour; out vec4 o;
void main() { o = colour * texture(tex, gl_PointCoord); })";

GLuint compile(GLenum stage, const char* source) {
  const GLuint s = glCreateShader(stage);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) throw std::runtime_error("bare sprite shader does not compile");
  return s;
}

GLuint link(const char* vertex, const char* fragment) {
  const GLuint program = glCreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  return program;
}

// One vec3 attribute at location 0, per instance or per vertex.
void makeCentreBuffer(GLuint& vao, GLuint& buffer, bool instanced) {
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &buffer);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  if (instanced) glVertexAttribDivisor(0, 1);
  glBindVertexArray(0);
}

// The frame cleared, additive blending on, depth tested but not written.
void beginAdditive(unsigned framebuffer, int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClearColor(0.1f, 0.1f, 0.15f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE);
}

}  // namespace

BareSprites::BareSprites() {
  program_ = link(kVertex, kFragment);
  makeCentreBuffer(vao_, buffer_, true);
}

BareSprites::~BareSprites() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
}

void BareSprites::draw(const std::vector<Eigen::Vector3f>& centres,
                       const Eigen::Matrix4f& viewProjection, const Eigen::Matrix4f& view,
                       float size, const Eigen::Vector4f& colour, unsigned texture,
                       unsigned framebuffer, int width, int height) {
  beginAdditive(framebuffer, width, height);
  glUseProgram(program_);
  glUniformMatrix4fv(glGetUniformLocation(program_, "vp"), 1, GL_FALSE, viewProjection.data());
  const Eigen::Vector3f right = view.block<1, 3>(0, 0).transpose();
  const Eigen::Vector3f up = view.block<1, 3>(1, 0).transpose();
  glUniform3fv(glGetUniformLocation(program_, "right"), 1, right.data());
  glUniform3fv(glGetUniformLocation(program_, "up"), 1, up.data());
  glUniform1f(glGetUniformLocation(program_, "size"), size);
  glUniform4fv(glGetUniformLocation(program_, "colour"), 1, colour.data());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(centres.size() * sizeof(Eigen::Vector3f)),
               centres.data(), GL_STREAM_DRAW);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(centres.size()));
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

BarePoints::BarePoints() {
  program_ = link(kPointVertex, kPointFragment);
  makeCentreBuffer(vao_, buffer_, false);
}

BarePoints::~BarePoints() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
}

void BarePoints::draw(const std::vector<Eigen::Vector3f>& centres,
                      const Eigen::Matrix4f& viewProjection, float pixelsPerUnit, float size,
                      const Eigen::Vector4f& colour, unsigned texture, unsigned framebuffer,
                      int width, int height) {
  beginAdditive(framebuffer, width, height);
  glUseProgram(program_);
  glUniformMatrix4fv(glGetUniformLocation(program_, "vp"), 1, GL_FALSE, viewProjection.data());
  glUniform1f(glGetUniformLocation(program_, "pixelsPerUnit"), pixelsPerUnit);
  glUniform1f(glGetUniformLocation(program_, "size"), size);
  glUniform4fv(glGetUniformLocation(program_, "colour"), 1, colour.data());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(centres.size() * sizeof(Eigen::Vector3f)),
               centres.data(), GL_STREAM_DRAW);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(centres.size()));
  glDisable(GL_PROGRAM_POINT_SIZE);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void glFinishNow() {
  glFinish();
}

}  // namespace opensim::render::bench
