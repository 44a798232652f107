#include "render/shader_program.h"

#include <fstream>
#include <sstream>
#include <vector>

#include "render/error.h"
#include "render/gl.h"

namespace opensim::render {
namespace {

std::string readShaderFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw RenderError("shader file " + file.string() + ": cannot be opened (missing?)");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().empty()) throw RenderError("shader file " + file.string() + ": is empty");
  return text.str();
}

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  isProgram ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length)
            : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(std::max(length, 1)), '\0');
  isProgram ? glGetProgramInfoLog(object, length, nullptr, log.data())
            : glGetShaderInfoLog(object, length, nullptr, log.data());
  return std::string(log.data());
}

// GLSL has no includes: expand lines `#include "file"` (relative to the shader's folder) and
// keep the log's line numbers right with #line; the log's source number 0 is the file
// itself and 1, 2, ... the included files in order.
std::string expandIncludes(const std::filesystem::path& file, std::string& sourceNames) {
  std::istringstream in(readShaderFile(file));
  std::string out, line;
  int lineNumber = 0, sourceNumber = 0;
  sourceNames = "source 0 = " + file.filename().string();
  while (std::getline(in, line)) {
    ++lineNumber;
    const std::string directive = "#include \"";
    if (line.rfind(directive, 0) == 0 && line.find('"', directive.size()) != std::string::npos) {
      const std::string name =
          line.substr(directive.size(), line.find('"', directive.size()) - directive.size());
      ++sourceNumber;
      sourceNames += ", " + std::to_string(sourceNumber) + " = " + name;
      out += "#line 1 " + std::to_string(sourceNumber) + "\n" +
             readShaderFile(file.parent_path() / name) + "\n#line " +
             std::to_string(lineNumber + 1) + " 0\n";
    } else {
      out += line + "\n";
    }
  }
  return out;
}

GLuint compile(GLenum stage, const std::filesystem::path& file) {
  std::string sourceNames;
  const std::string source = expandIncludes(file, sourceNames);
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(shader, false);
    glDeleteShader(shader);
    throw RenderError("shader file " + file.string() + " does not compile (" + sourceNames +
                      "):\n" + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::filesystem::path& vertexFile,
                             const std::filesystem::path& fragmentFile) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertexFile);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragmentFile);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(program_, true);
    glDeleteProgram(program_);
    program_ = 0;
    throw RenderError("shader program " + vertexFile.string() + " + " + fragmentFile.string() +
                      " does not link:\n" + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

void ShaderProgram::use() const {
  glUseProgram(program_);
}

int ShaderProgram::location(const char* name) {
  auto it = locations_.find(name);
  if (it == locations_.end()) {
    it = locations_.emplace(name, glGetUniformLocation(program_, name)).first;
  }
  return it->second;
}

void ShaderProgram::set(const char* name, float v) {
  glUniform1f(location(name), v);
}
void ShaderProgram::set(const char* name, int v) {
  glUniform1i(location(name), v);
}
void ShaderProgram::set(const char* name, const Eigen::Vector2f& v) {
  glUniform2fv(location(name), 1, v.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector3f& v) {
  glUniform3fv(location(name), 1, v.data());
}
void ShaderProgram::set(const char* name, const Eigen::Vector4f& v) {
  glUniform4fv(location(name), 1, v.data());
}
void ShaderProgram::set(const char* name, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, m.data());  // Eigen is column-major too
}

}  // namespace opensim::render
