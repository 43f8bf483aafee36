// Small OpenGL 3.3 core helpers for the window (docs/drive.md): shader programs and meshes.
#pragma once

#include <epoxy/gl.h>

#include <string>
#include <vector>

namespace iwdsim::window {

/// A vertex of the lit scene: position, normal, colour, and a wetness share that the shader
/// turns into a specular sheen.
struct Vertex {
  float x, y, z;
  float nx, ny, nz;
  float r, g, b;
  float wet;
};

class Program {
 public:
  Program() = default;
  /// Compiles and links; throws std::runtime_error with the GL info log on failure.
  Program(const char* vertex_src, const char* fragment_src);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  Program(Program&& o) noexcept : id_(o.id_) { o.id_ = 0; }
  Program& operator=(Program&& o) noexcept;
  GLuint id() const { return id_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

/// Triangles in one vertex buffer.
class Mesh {
 public:
  Mesh();
  ~Mesh();
  Mesh(const Mesh&) = delete;
  Mesh& operator=(const Mesh&) = delete;
  void upload(const std::vector<Vertex>& v);
  void draw() const;
  std::size_t size() const { return count_; }

 private:
  GLuint vao_ = 0, vbo_ = 0;
  std::size_t count_ = 0;
};

}  // namespace iwdsim::window
