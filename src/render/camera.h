// An orbit camera around a target point: yaw/pitch/distance, pan and zoom, and follow-root
// (the target tracks a point each frame, e.g. the figure's root). Y is up, lengths in mm.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace mocast::render {

struct OrbitCamera {
  glm::vec3 target{0.0f, 0.0f, 0.0f};
  float yawDegrees = 30.0f;    // around +Y, 0 looks along -Z
  float pitchDegrees = 15.0f;  // above the horizon
  float distance = 4200.0f;    // mm
  float fovDegrees = 35.0f;
  bool followRoot = true;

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
};

}  // namespace mocast::render
