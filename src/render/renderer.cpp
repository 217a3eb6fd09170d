// Scene rendering (see renderer.h).
//
// [SECTION] meshes
// [SECTION] drawing
#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "render/gl_check.h"

namespace mocast::render {

namespace {

struct Vertex {
  glm::vec3 position, normal;
};

// Per-instance data shared by spheres, cylinders and shadow discs.
struct Instance {
  glm::vec3 start, end;
  float radius;
  glm::vec4 color;
  glm::vec4 rim{0.0f};
};

GLuint uploadMesh(const std::vector<Vertex>& v, const std::vector<unsigned>& idx, GLuint& vbo,
                  GLuint& ibo) {
  GLuint vao;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(Vertex)), v.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, normal)));
  glGenBuffers(1, &ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * sizeof(unsigned)), idx.data(),
               GL_STATIC_DRAW);
  return vao;
}

// Instance attributes 2..5 from `buffer`, advancing once per instance.
void bindInstances(GLuint buffer) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  const GLsizei stride = sizeof(Instance);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(Instance, start)));
  glVertexAttribDivisor(2, 1);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(Instance, end)));
  glVertexAttribDivisor(3, 1);
  glEnableVertexAttribArray(4);
  glVertexAttribPointer(4, 1, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(Instance, radius)));
  glVertexAttribDivisor(4, 1);
  glEnableVertexAttribArray(5);
  glVertexAttribPointer(5, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(Instance, color)));
  glVertexAttribDivisor(5, 1);
  glEnableVertexAttribArray(6);
  glVertexAttribPointer(6, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(Instance, rim)));
  glVertexAttribDivisor(6, 1);
}

// Skeleton parts sorted far to near through `shader`, into the bound box mesh (`indexCount`).
void drawParts(const ShaderProgram& shader, const std::vector<Instance>& parts, GLuint buffer,
               GLsizei indexCount, const glm::mat4& viewProj, const glm::vec3& eye,
               float pixelAngle) {
  if (parts.empty()) return;
  std::vector<std::pair<float, size_t>> order;
  order.reserve(parts.size());
  for (size_t i = 0; i < parts.size(); ++i)
    order.push_back({-glm::length((parts[i].start + parts[i].end) * 0.5f - eye), i});
  std::sort(order.begin(), order.end());
  std::vector<Instance> sorted;
  sorted.reserve(parts.size());
  for (const auto& [negDistance, i] : order) sorted.push_back(parts[i]);
  shader.use();
  shader.set("uViewProj", viewProj);
  shader.set("uEye", eye);
  shader.set("uPixelAngle", pixelAngle);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(sorted.size() * sizeof(Instance)), sorted.data(),
               GL_STREAM_DRAW);
  glDrawElementsInstanced(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr,
                          GLsizei(sorted.size()));
}

}  // namespace

// [SECTION] meshes -------------------------------------------------------------------------------

Renderer::Renderer() = default;

Renderer::~Renderer() {
  for (Mesh* m : {&box_, &quad_}) {
    if (m->vao) glDeleteVertexArrays(1, &m->vao);
    if (m->vertices) glDeleteBuffers(1, &m->vertices);
    if (m->indices) glDeleteBuffers(1, &m->indices);
  }
  if (instanceBuffer_) glDeleteBuffers(1, &instanceBuffer_);
}

void Renderer::buildMeshes() {
  // The skeleton parts' proxy: a cube with corners at -1..1, its faces counter-clockwise seen from
  // outside (the skeleton pass draws the back faces, so each pixel is shaded once per part).
  std::vector<Vertex> v;
  for (int i = 0; i < 8; ++i) {
    glm::vec3 p(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
    v.push_back({p, p});
  }
  std::vector<unsigned> idx;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int bit = 1 << axis, u = 1 << ((axis + 1) % 3), w = 1 << ((axis + 2) % 3);
      const unsigned base = unsigned(side ? bit : 0);
      unsigned quad[4] = {base, base | unsigned(u), base | unsigned(u | w), base | unsigned(w)};
      glm::vec3 outward(0.0f);
      outward[axis] = side ? 1.0f : -1.0f;
      const glm::vec3 n = glm::cross(v[quad[1]].position - v[quad[0]].position,
                                     v[quad[2]].position - v[quad[0]].position);
      if (glm::dot(n, outward) < 0.0f) std::swap(quad[1], quad[3]);
      idx.insert(idx.end(), {quad[0], quad[1], quad[2], quad[0], quad[2], quad[3]});
    }
  box_.vao = uploadMesh(v, idx, box_.vertices, box_.indices);
  bindInstances(instanceBuffer_);
  box_.indexCount = GLsizei(idx.size());

  // The floor and shadow quad: corners in -1..1 (attribute 0 as vec2).
  glGenVertexArrays(1, &quad_.vao);
  glBindVertexArray(quad_.vao);
  const float corners[] = {-1, -1, 1, -1, 1, 1, -1, 1};
  const unsigned quadIdx[] = {0, 1, 2, 0, 2, 3};
  glGenBuffers(1, &quad_.vertices);
  glBindBuffer(GL_ARRAY_BUFFER, quad_.vertices);
  glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glGenBuffers(1, &quad_.indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, quad_.indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof quadIdx, quadIdx, GL_STATIC_DRAW);
  bindInstances(instanceBuffer_);
  quad_.indexCount = 6;
  glBindVertexArray(0);
}

Status Renderer::init() {
  MOCAST_TRY(skeletonShader_.build("skeleton"));
  MOCAST_TRY(ghostShader_.build("ghost"));
  MOCAST_TRY(floorShader_.build("floor"));
  MOCAST_TRY(shadowShader_.build("shadow"));
  glGenBuffers(1, &instanceBuffer_);
  buildMeshes();
  if (!MOCAST_GL_CHECK())
    return makeError("OpenGL", 0, 0, "renderer set-up failed", "see the GL errors above");
  return okStatus();
}

// [SECTION] drawing ------------------------------------------------------------------------------

void Renderer::render(const Scene& scene, GLuint target, int width, int height) {
  // The edges are anti-aliased in the shaders, so the scene goes straight into the target: on
  // llvmpipe 4x MSAA cost more than the rest of the frame, and a resolve blit is a textured draw.
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
  // Stencil too, though nothing uses it: both contexts' depth buffers are Z24S8, and clearing
  // depth alone makes llvmpipe keep the stencil bits with a read-modify-write of every word
  // (a fifth of its rasterizer time in the viewer), where clearing both is a plain fill. The
  // views do not overlap, so this one clear serves all of them.
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  for (const View& view : scene.views) drawView(scene, view);
  glDisable(GL_SCISSOR_TEST);
  MOCAST_GL_CHECK();
}

namespace {

// A joint this high above the floor casts no shadow (the shader's strength reaches 0), and its
// wide, transparent disc would still be blended over every floor pixel under the figure.
constexpr float kShadowFadeHeight = 900.0f;

std::vector<Instance> shadowsOf(const Scene& scene, const View& view) {
  std::vector<Instance> shadows;
  for (const Figure& f : view.figures) {
    if (!f.castShadow) continue;
    for (size_t j = 0; j < f.joints.size(); ++j)
      if ((f.hidden.empty() || !f.hidden[j]) && f.joints[j].y - scene.floorY < kShadowFadeHeight)
        shadows.push_back({f.joints[j], f.joints[j], 0.0f, glm::vec4(0), glm::vec4(0)});
  }
  return shadows;
}

// Joints and bones of every figure: solid ones into `parts`, see-through ones (onion-skin ghosts
// and trails) into `ghosts`.
void collectParts(const View& view, std::vector<Instance>& parts, std::vector<Instance>& ghosts) {
  for (const Figure& f : view.figures) {
    std::vector<Instance>& out = f.color.a < 1.0f ? ghosts : parts;
    auto colorOf = [&](size_t j) {
      return f.jointColors.size() == f.joints.size() ? f.jointColors[j] : f.color;
    };
    for (size_t j = 0; j < f.joints.size(); ++j) {
      if (!f.hidden.empty() && f.hidden[j]) continue;
      if (f.drawJoints)
        out.push_back({f.joints[j], f.joints[j], f.jointRadius, colorOf(j), f.rimColor});
      int p = j < f.parents.size() ? f.parents[j] : -1;
      if (p < 0 || (!f.hidden.empty() && f.hidden[size_t(p)])) continue;
      if (glm::length(f.joints[j] - f.joints[size_t(p)]) < 1.0f) continue;  // zero-length bone
      glm::vec4 c = (colorOf(j) + colorOf(size_t(p))) * 0.5f;
      out.push_back({f.joints[size_t(p)], f.joints[j], f.boneRadius, c, f.rimColor});
    }
  }
}

}  // namespace

void Renderer::drawView(const Scene& scene, const View& view) {
  const Viewport& vp = view.viewport;
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, vp.y, vp.width, vp.height);
  const glm::mat4 viewProj =
      view.camera.viewProjection(float(vp.width) / float(std::max(vp.height, 1)));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  if (scene.showFloor) {
    drawFloor(scene, viewProj);
    drawShadows(scene, view, viewProj);
  }
  drawFigures(view, viewProj);
}

void Renderer::drawFloor(const Scene& scene, const glm::mat4& viewProj) {
  floorShader_.use();
  floorShader_.set("uViewProj", viewProj);
  floorShader_.set("uFloorY", scene.floorY);
  floorShader_.set("uCenter", scene.floorCenter);
  floorShader_.set("uExtent", 6000.0f);
  floorShader_.set("uCell", scene.floorCell);
  floorShader_.set("uColorA", scene.floorColorA);
  floorShader_.set("uColorB", scene.floorColorB);
  floorShader_.set("uBackground", scene.background);
  glBindVertexArray(quad_.vao);
  glVertexAttribDivisor(2, 0);
  glDisableVertexAttribArray(2);
  glDrawElements(GL_TRIANGLES, quad_.indexCount, GL_UNSIGNED_INT, nullptr);
}

void Renderer::drawShadows(const Scene& scene, const View& view, const glm::mat4& viewProj) {
  std::vector<Instance> shadows = shadowsOf(scene, view);
  if (shadows.empty()) return;
  glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(shadows.size() * sizeof(Instance)), shadows.data(),
               GL_STREAM_DRAW);
  shadowShader_.use();
  shadowShader_.set("uViewProj", viewProj);
  shadowShader_.set("uFloorY", scene.floorY);
  shadowShader_.set("uRadius", 70.0f);
  shadowShader_.set("uOpacity", 0.22f);
  shadowShader_.set("uFadeHeight", kShadowFadeHeight);
  glBindVertexArray(quad_.vao);
  glEnableVertexAttribArray(2);
  glVertexAttribDivisor(2, 1);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glDrawElementsInstanced(GL_TRIANGLES, quad_.indexCount, GL_UNSIGNED_INT, nullptr,
                          GLsizei(shadows.size()));
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

// Joints and bones drawn far to near: a part's anti-aliased edge blends over what lies behind it,
// which must be drawn by then. See-through figures come after the solid ones, by a cheaper shader.
void Renderer::drawFigures(const View& view, const glm::mat4& viewProj) {
  std::vector<Instance> parts, ghosts;
  collectParts(view, parts, ghosts);
  const Viewport& vp = view.viewport;
  const glm::vec3 eye = view.camera.eye();
  const float pixelAngle =
      2.0f * std::tan(glm::radians(view.camera.fovDegrees) * 0.5f) / float(std::max(vp.height, 1));
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(box_.vao);
  drawParts(skeletonShader_, parts, instanceBuffer_, box_.indexCount, viewProj, eye, pixelAngle);
  glCullFace(GL_BACK);
  glDisable(GL_CULL_FACE);
  // Ghosts are camera-facing quads (shaders/ghost.vert.glsl). They hide nothing, so no depth is
  // written and the depth test can run before their shader.
  glBindVertexArray(quad_.vao);
  glEnableVertexAttribArray(2);  // the floor pass turns the instances' first attribute off
  glVertexAttribDivisor(2, 1);
  glDepthMask(GL_FALSE);
  drawParts(ghostShader_, ghosts, instanceBuffer_, quad_.indexCount, viewProj, eye, pixelAngle);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
}

Image Renderer::readPixels(GLuint target, int width, int height) const {
  Image img;
  img.width = width;
  img.height = height;
  img.rgba.resize(size_t(width) * height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  img.flipVertically();
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

}  // namespace mocast::render
