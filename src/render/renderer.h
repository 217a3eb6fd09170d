// The scene renderer: skeletons as instanced ray-cast capsules with analytically anti-aliased
// edges and a checker floor with soft contact shadows. The same code draws the GLFW window and
// OSMesa's offscreen buffer, so golden images test what the viewer shows.
#pragma once

#include <memory>

#include "base/result.h"
#include "render/gl.h"
#include "render/image.h"
#include "render/scene.h"
#include "render/shader.h"

namespace mocast::render {

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Needs a current GL 3.3 core context.
  Status init();
  // Draws every view of `scene` into framebuffer `target` (0 = the default) of the given size.
  // The target needs a depth buffer (both default framebuffers have one).
  void render(const Scene& scene, GLuint target, int width, int height);
  // Reads the framebuffer `target` back, top row first.
  Image readPixels(GLuint target, int width, int height) const;

 private:
  struct Mesh {
    GLuint vao = 0, vertices = 0, indices = 0;
    GLsizei indexCount = 0;
  };
  void buildMeshes();
  void drawView(const Scene& scene, const View& view);
  void drawFloor(const Scene& scene, const glm::mat4& viewProj);
  void drawShadows(const Scene& scene, const View& view, const glm::mat4& viewProj);
  void drawFigures(const View& view, const glm::mat4& viewProj);

  // ghostShader_: see-through parts (onion skin), silhouette only, no depth written.
  ShaderProgram skeletonShader_, ghostShader_, floorShader_, shadowShader_;
  Mesh box_, quad_;
  GLuint instanceBuffer_ = 0;
};

}  // namespace mocast::render
