// The scene renderer: skeletons as instanced ray-cast capsules with analytically anti-aliased
// edges and a checker floor with soft contact shadows. The same code draws the GLFW window and
// OSMesa's offscreen buffer, so golden images test what the viewer shows.
#pragma once

#include <memory>

#include "motion/result.h"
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

  // Needs a current GL 3.3 core context. The edges are anti-aliased in the shaders, so
  // multisampling is off by default: on llvmpipe 4x MSAA costs more than the rest of the frame.
  Status init(int samples = 1);
  // Draws every view of `scene` into framebuffer `target` (0 = the default) of the given size.
  // Without multisampling the target needs a depth buffer (both default framebuffers have one).
  void render(const Scene& scene, GLuint target, int width, int height);
  // Reads the framebuffer `target` back, top row first.
  Image readPixels(GLuint target, int width, int height) const;

 private:
  struct Mesh {
    GLuint vao = 0, vertices = 0, indices = 0;
    GLsizei indexCount = 0;
  };
  void buildMeshes();
  void ensureTargets(int width, int height);
  void drawView(const Scene& scene, const View& view);

  ShaderProgram skeletonShader_, floorShader_, shadowShader_;
  Mesh box_, quad_;
  GLuint instanceBuffer_ = 0;
  GLuint msFramebuffer_ = 0, msColor_ = 0, msDepth_ = 0;
  int samples_ = 1, targetWidth_ = 0, targetHeight_ = 0;
};

}  // namespace mocast::render
