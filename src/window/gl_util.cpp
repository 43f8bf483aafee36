// OpenGL helpers (docs/drive.md).
#include "window/gl_util.hpp"

#include <cstddef>
#include <stdexcept>

namespace iwdsim::window {

namespace {

GLuint compile(GLenum kind, const char* src) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error(std::string("shader does not compile: ") + log);
  }
  return s;
}

}  // namespace

Program::Program(const char* vertex_src, const char* fragment_src) {
  const GLuint v = compile(GL_VERTEX_SHADER, vertex_src);
  const GLuint f = compile(GL_FRAGMENT_SHADER, fragment_src);
  id_ = glCreateProgram();
  glAttachShader(id_, v);
  glAttachShader(id_, f);
  glLinkProgram(id_);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader program does not link: ") + log);
  }
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

Program& Program::operator=(Program&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = o.id_;
    o.id_ = 0;
  }
  return *this;
}

Mesh::Mesh() {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  const auto attrib = [](GLuint i, GLint n, std::size_t offset) {
    glEnableVertexAttribArray(i);
    glVertexAttribPointer(i, n, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offset));
  };
  attrib(0, 3, offsetof(Vertex, x));
  attrib(1, 3, offsetof(Vertex, nx));
  attrib(2, 3, offsetof(Vertex, r));
  attrib(3, 1, offsetof(Vertex, wet));
  glBindVertexArray(0);
}

Mesh::~Mesh() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void Mesh::upload(const std::vector<Vertex>& v) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(),
               GL_DYNAMIC_DRAW);
  count_ = v.size();
}

void Mesh::draw() const {
  if (count_ == 0) return;
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(count_));
  glBindVertexArray(0);
}

}  // namespace iwdsim::window
