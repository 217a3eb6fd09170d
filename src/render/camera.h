// An orbit camera around a target point: yaw/pitch/distance, pan and zoom, and follow-root
// (the target tracks a point each frame, e.g. the figure's root). Y is up, lengths in mm.
#pragma once

#include <glm/mat4x4.hpp>
#include <vector>

#include <glm/vec3.hpp>

namespace mocast::render {

struct OrbitCamera {
  glm::vec3 target{0.0f, 0.0f, 0.0f};
  float yawDegrees = 30.0f;    // around +Y, 0 looks along -Z
  float pitchDegrees = 15.0f;  // above the horizon
  float distance = 4200.0f;    // mm
  float fovDegrees = 35.0f;
  // Follow mode: every frame the scene builder fits the camera to what it shows and then moves
  // back by `fitScale` (the wheel changes it), so the figures stay framed while they play.
  bool followRoot = true;
  float fitScale = 1.0f;

  glm::vec3 eye() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
  glm::mat4 viewProjection(float aspect) const { return projection(aspect) * view(); }

  void orbit(float dxDegrees, float dyDegrees);
  void pan(float dxPixels, float dyPixels,
           float viewportHeight);  // moves the target in the view plane
  void zoom(float steps);          // > 0 moves closer
  // Frames a box (min/max corners, mm) so that it fills the view vertically.
  void frame(const glm::vec3& lo, const glm::vec3& hi);
  // Moves the target and the distance, keeping yaw and pitch, so that every point (mm, grown by
  // `radius`) projects inside a viewport of this aspect with `margin` (a fraction of its width
  // and height) left free on each side, and besides it the bands `top` and `bottom` (shares of
  // the height) that the legend and the caption cover.
  void fit(const std::vector<glm::vec3>& points, float aspect, float margin, float radius = 40.0f,
           float top = 0.0f, float bottom = 0.0f);
  // Where each point lands in normalized device coordinates (-1..1 inside the viewport).
  std::vector<glm::vec3> project(const std::vector<glm::vec3>& points, float aspect) const;
};

}  // namespace mocast::render
