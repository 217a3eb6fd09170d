// Framing and camera presets (see framing.h).
#include "scene/framing.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace mocast::app {

std::vector<glm::vec3> windowPoints(Session& session) {
  std::vector<glm::vec3> points;
  if (!session.hasClip()) return points;
  const motion::Positions& truth = session.truth();
  const std::vector<bool>& hidden = session.hiddenJoints();
  auto add = [&](const float* frame) {
    for (int j = 0; j < truth.joints; ++j)
      if (hidden.empty() || !hidden[size_t(j)])
        points.emplace_back(frame[3 * j], frame[3 * j + 1], frame[3 * j + 2]);
  };
  const int first = session.windowStart();
  const int last = std::min(session.frameCount(), first + session.inputN() + session.outputN());
  for (int f = first; f < last; ++f) add(truth.frame(f));
  for (size_t t = 0; t < session.tracks().size(); ++t) {
    if (!session.tracks()[t].visible) continue;
    auto forecast = session.forecast(t, session.windowStart());
    if (!forecast) continue;
    for (int k = 0; k < forecast->predicted.frames; ++k) add(forecast->predicted.frame(k));
  }
  return points;
}

void frameCamera(Session& session, render::OrbitCamera& camera, float aspect) {
  camera.fit(windowPoints(session), aspect, kFrameMargin);
}

namespace {

// Whether any point, seen through the camera, lands under the legend's rectangle.
bool underLegend(const render::OrbitCamera& camera, const std::vector<glm::vec3>& points,
                 const render::Legend& legend, float viewWidth, float height) {
  const float w = render::legendWidth(legend), h = render::legendHeight(legend);
  for (const glm::vec3& p : camera.project(points, viewWidth / height))
    if ((p.x + 1.0f) * 0.5f * viewWidth < w && (1.0f - p.y) * 0.5f * height < h) return true;
  return false;
}

}  // namespace

void fitClearOfOverlays(const std::vector<glm::vec3>& points, const render::Legend& legend,
                        bool sideBySide, int viewWidth, int height, render::OrbitCamera& camera) {
  const float w = float(std::max(viewWidth, 1)), h = float(std::max(height, 1));
  const float bottom = render::kCaptionHeight / h, top = render::legendHeight(legend) / h;
  camera.fit(points, w / h, kFrameMargin, kJointRadius, sideBySide ? top : 0.0f, bottom);
  if (!sideBySide && underLegend(camera, points, legend, w, h))
    camera.fit(points, w / h, kFrameMargin, kJointRadius, top, bottom);
}

float sceneMargin(const render::Scene& scene) {
  float least = 1.0f;
  for (const render::View& view : scene.views) {
    const float aspect = float(view.viewport.width) / float(std::max(view.viewport.height, 1));
    for (const render::Figure& f : view.figures) {
      std::vector<glm::vec3> drawn;
      for (size_t j = 0; j < f.joints.size(); ++j)
        if (f.hidden.empty() || !f.hidden[j]) drawn.push_back(f.joints[j]);
      for (const glm::vec3& p : view.camera.project(drawn, aspect))
        least = std::min(least, 0.5f * (1.0f - std::max(std::fabs(p.x), std::fabs(p.y))));
    }
  }
  return least;
}

float frontYaw(const Session& session) {
  const Landmarks& l = session.landmarks();
  if (!session.hasClip() || !l.found() || session.frameCount() == 0) return 0.0f;
  const int frame = std::clamp(session.predictionStart(), 0, session.frameCount() - 1);
  const float* left = session.truth().at(frame, l.hips[0]);
  const float* right = session.truth().at(frame, l.hips[1]);
  // Y is up: left = up × forward, so forward = left × up, on the floor plane.
  const glm::vec3 toLeft(left[0] - right[0], 0.0f, left[2] - right[2]);
  if (glm::length(toLeft) < 1.0f) return 0.0f;
  const glm::vec3 forward = glm::cross(toLeft, glm::vec3(0, 1, 0));
  return glm::degrees(std::atan2(forward.x, forward.z));
}

void applyCameraPreset(const Session& session, CameraPreset preset, render::OrbitCamera& camera) {
  const float front = frontYaw(session);
  switch (preset) {
    case CameraPreset::Front:
      camera.yawDegrees = front, camera.pitchDegrees = 5.0f;
      break;
    case CameraPreset::Side:  // from the figure's left
      camera.yawDegrees = front + 90.0f, camera.pitchDegrees = 5.0f;
      break;
    case CameraPreset::Top:  // the figure's front at the bottom of the picture
      camera.yawDegrees = front, camera.pitchDegrees = 89.0f;
      break;
    case CameraPreset::ThreeQuarter:
      camera.yawDegrees = front + 40.0f, camera.pitchDegrees = 18.0f;
      break;
  }
  camera.yawDegrees = std::fmod(camera.yawDegrees + 360.0f, 360.0f);
}

}  // namespace mocast::app
