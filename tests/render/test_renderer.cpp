// The renderer's ray-cast capsules and their analytic anti-aliasing, on a scene small enough to
// predict by hand: one black bone on a white background. Its drawn width must match the width the
// camera projects, and its edges must have partly covered pixels (a hard step has none).
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "render/gl_check.h"
#include "render/offscreen_context.h"
#include "render/renderer.h"

namespace mocast::render {
namespace {

constexpr int kWidth = 320, kHeight = 240;
constexpr float kRadius = 60.0f;  // mm

struct BoneImage {
  Image image;
  OrbitCamera camera;
  glm::vec3 start{-600.0f, 1000.0f, 0.0f},
      end{600.0f, 1040.0f, 0.0f};  // tilted: edges cross pixels
};

BoneImage drawBone() {
  BoneImage out;
  out.camera.target = glm::vec3(0.0f, 1000.0f, 0.0f);
  out.camera.yawDegrees = 0.0f;
  out.camera.pitchDegrees = 0.0f;
  out.camera.distance = 3000.0f;
  Figure bone;
  bone.joints = {out.start, out.end};
  bone.parents = {-1, 0};
  bone.color = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  bone.boneRadius = bone.jointRadius = kRadius;  // the end spheres are the capsule's own caps
  Scene scene;
  scene.background = glm::vec3(1.0f);
  scene.showFloor = false;
  scene.views.push_back({Viewport{0, 0, kWidth, kHeight}, out.camera, {bone}});

  auto context = OffscreenContext::create(kWidth, kHeight);
  EXPECT_TRUE(context.ok());
  Renderer renderer;
  EXPECT_TRUE(renderer.init().ok());
  renderer.render(scene, 0, kWidth, kHeight);
  out.image = renderer.readPixels(0, kWidth, kHeight);
  EXPECT_EQ(glErrorCount(), 0);
  return out;
}

// 0 = white background, 1 = black; the image's top row first.
float darkness(const Image& img, int x, int yFromTop) {
  return 1.0f - float(img.rgba[(size_t(yFromTop) * size_t(img.width) + size_t(x)) * 4]) / 255.0f;
}

glm::vec2 toPixels(const OrbitCamera& camera, glm::vec3 world) {
  glm::vec4 clip = camera.viewProjection(float(kWidth) / kHeight) * glm::vec4(world, 1.0f);
  glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {(ndc.x * 0.5f + 0.5f) * kWidth, (0.5f - ndc.y * 0.5f) * kHeight};  // y from the top
}

TEST(Renderer, ABoneIsAsWideAsTheCameraProjectsIt) {
  BoneImage b = drawBone();
  const float expectedWidth = toPixels(b.camera, b.start + glm::vec3(0, -kRadius, 0)).y -
                              toPixels(b.camera, b.start + glm::vec3(0, kRadius, 0)).y;
  ASSERT_GT(expectedWidth, 10.0f);
  int columns = 0;
  for (int x = kWidth / 2 - 50; x < kWidth / 2 + 50; ++x, ++columns) {
    int covered = 0;
    for (int y = 0; y < kHeight; ++y) covered += darkness(b.image, x, y) > 0.5f;
    // Shading lightens the figure a little, so a pixel counts from 50-70% coverage: up to a
    // pixel narrower than the geometry, never wider.
    EXPECT_LE(covered, expectedWidth + 1.0f) << "column " << x;
    EXPECT_GE(covered, expectedWidth - 1.5f) << "column " << x;
  }
  EXPECT_EQ(columns, 100);
}

TEST(Renderer, BoneEdgesAreAntiAliased) {
  BoneImage b = drawBone();
  const glm::vec2 from = toPixels(b.camera, b.start), to = toPixels(b.camera, b.end);
  int partlyCovered = 0, columns = 0;
  for (int x = kWidth / 2 - 50; x < kWidth / 2 + 50; ++x, ++columns) {
    const float axisY = glm::mix(from.y, to.y, (float(x) + 0.5f - from.x) / (to.x - from.x));
    for (int y = 0; y < kHeight; ++y) {
      float d = darkness(b.image, x, y);
      // The lit black figure is at least 0.7 dark; the background 0. Between: an edge pixel.
      if (d > 0.08f && d < 0.65f) ++partlyCovered;
      if (std::abs(float(y) - axisY) > 40.0f)
        EXPECT_LT(d, 0.02f) << "stray ink at " << x << "," << y;
    }
  }
  // A tilted edge crosses pixels at every sub-pixel offset: about one partial pixel per edge and
  // column, two edges. Without anti-aliasing there would be none.
  EXPECT_GE(partlyCovered, columns) << partlyCovered << " partly covered pixels in " << columns;
}

}  // namespace
}  // namespace mocast::render
