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
  fitScale = std::clamp(fitScale * std::pow(0.9f, steps), 0.05f, 20.0f);
}

void OrbitCamera::frame(const glm::vec3& lo, const glm::vec3& hi) {
  target = (lo + hi) * 0.5f;
  float radius = glm::length(hi - lo) * 0.5f;
  distance = std::max(500.0f, radius / std::tan(glm::radians(fovDegrees) * 0.5f) * 1.15f);
}

// With the eye at target + back * D, a point at (x, y, z) in the camera's right/up/back axes
// around the target projects inside the margin when |x| / (D - z) <= tan(half fov) * (1 - 2m),
// and likewise for y: the least such D is exact. Centring on the points' box first and then on
// their projected extent keeps the margins even on both sides.
void OrbitCamera::fit(const std::vector<glm::vec3>& points, float aspect, float margin,
                      float radius, float top, float bottom) {
  if (points.empty()) return;
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  target = (lo + hi) * 0.5f;
  const glm::mat4 v = view();
  const glm::vec3 right(v[0][0], v[1][0], v[2][0]), up(v[0][1], v[1][1], v[2][1]),
      back(v[0][2], v[1][2], v[2][2]);
  const float free = std::clamp(1.0f - 2.0f * margin, 0.05f, 1.0f);
  const float tanHalf = std::tan(glm::radians(fovDegrees) * 0.5f);
  const float tx = tanHalf * free * std::max(aspect, 1e-3f);
  const float ty = tanHalf * std::clamp(free - top - bottom, 0.05f, 1.0f);
  auto leastDistance = [&] {
    float d = 0.0f;
    for (const glm::vec3& p : points) {
      const glm::vec3 q = p - target;
      const float x = std::fabs(glm::dot(q, right)) + radius,
                  y = std::fabs(glm::dot(q, up)) + radius, z = glm::dot(q, back);
      d = std::max(d, z + std::max(x / tx, y / ty));
    }
    return std::max(d, 300.0f);
  };
  for (int pass = 0; pass < 2; ++pass) {
    distance = leastDistance();
    float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
    for (const glm::vec3& p : points) {
      const glm::vec3 q = p - target;
      const float depth = std::max(distance - glm::dot(q, back), 1.0f);
      const float x = glm::dot(q, right) / depth, y = glm::dot(q, up) / depth;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    target += right * (0.5f * (x0 + x1) * distance) + up * (0.5f * (y0 + y1) * distance);
  }
  distance = leastDistance();
  // The free span's centre sits (bottom - top) above the viewport's in device coordinates.
  target -= up * ((bottom - top) * tanHalf * distance);
}

std::vector<glm::vec3> OrbitCamera::project(const std::vector<glm::vec3>& points,
                                            float aspect) const {
  const glm::mat4 m = viewProjection(aspect);
  std::vector<glm::vec3> out;
  out.reserve(points.size());
  for (const glm::vec3& p : points) {
    const glm::vec4 c = m * glm::vec4(p, 1.0f);
    out.push_back(glm::vec3(c) / std::max(c.w, 1e-6f));
  }
  return out;
}

}  // namespace mocast::render
