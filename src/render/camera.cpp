// Orbit camera maths (see camera.h).
#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace mocast::render {

glm::vec3 OrbitCamera::eye() const {
  float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
  glm::vec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  return target + dir * distance;
}

glm::mat4 OrbitCamera::view() const {
  return glm::lookAt(eye(), target, glm::vec3(0, 1, 0));
}

glm::mat4 OrbitCamera::projection(float aspect) const {
  float nearPlane = std::max(10.0f, distance * 0.01f);
  return glm::perspective(glm::radians(fovDegrees), std::max(aspect, 1e-3f), nearPlane,
                          distance * 20.0f + 20000.0f);
}

void OrbitCamera::orbit(float dx, float dy) {
  yawDegrees = std::fmod(yawDegrees - dx, 360.0f);
  pitchDegrees = std::clamp(pitchDegrees + dy, -89.0f, 89.0f);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, float viewportHeight) {
  glm::mat4 v = view();
  glm::vec3 right(v[0][0], v[1][0], v[2][0]);
  glm::vec3 up(v[0][1], v[1][1], v[2][1]);
  float worldPerPixel =
      2.0f * distance * std::tan(glm::radians(fovDegrees) * 0.5f) / std::max(viewportHeight, 1.0f);
  target += (-dxPixels * right + dyPixels * up) * worldPerPixel;
}

void OrbitCamera::zoom(float steps) {
  distance = std::clamp(distance * std::pow(0.9f, steps), 100.0f, 100000.0f);
}

void OrbitCamera::frame(const glm::vec3& lo, const glm::vec3& hi) {
  target = (lo + hi) * 0.5f;
  float radius = glm::length(hi - lo) * 0.5f;
  distance = std::max(500.0f, radius / std::tan(glm::radians(fovDegrees) * 0.5f) * 1.15f);
}

}  // namespace mocast::render
