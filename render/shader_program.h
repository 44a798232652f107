// Internal: a GLSL program built from a vertex and a fragment shader file.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <unordered_map>

namespace opensim::render {

class ShaderProgram {
 public:
  // Throws RenderError naming the missing file, or the file and the GLSL compile or link log.
  ShaderProgram(const std::filesystem::path& vertexFile, const std::filesystem::path& fragmentFile);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  // Setters ignore uniforms the compiler optimised away (location -1), as GL does.
  void set(const char* name, float v);
  void set(const char* name, int v);
  void set(const char* name, const Eigen::Vector2f& v);
  void set(const char* name, const Eigen::Vector3f& v);
  void set(const char* name, const Eigen::Vector4f& v);
  void set(const char* name, const Eigen::Matrix4f& m);

 private:
  int location(const char* name);
  unsigned program_ = 0;
  std::unordered_map<std::string, int> locations_;
};

}  // namespace opensim::render
