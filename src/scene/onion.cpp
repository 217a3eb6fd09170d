// Onion-skin ghosts and trails (see onion.h).
#include "scene/onion.h"

#include <algorithm>

namespace mocast::app {

std::vector<int> onionSteps(int steps) {
  std::vector<int> out;
  const int n = std::min(steps, kOnionGhosts);
  for (int i = 0; i < n; ++i) out.push_back(n == 1 ? steps : 1 + (steps - 1) * i / (n - 1));
  return out;
}

namespace {

render::Figure poseFigure(const Session& session, const float* frame) {
  render::Figure f;
  const int joints = session.truth().joints;
  f.joints.resize(size_t(joints));
  for (int j = 0; j < joints; ++j)
    f.joints[size_t(j)] = glm::vec3(frame[3 * j], frame[3 * j + 1], frame[3 * j + 2]);
  f.parents = session.parents();
  f.hidden = session.hiddenJoints();
  return f;
}

}  // namespace

void addOnionFigures(const Session& session, const HorizonFrames& horizon, int currentStep,
                     bool trails, std::vector<render::Figure>& out) {
  const int steps = int(horizon.steps.size());
  if (steps == 0) return;
  // Near ghosts are clearer than far ones; the ground truth's stay fainter than the models'.
  const float nearAlpha = horizon.groundTruth ? 0.42f : 0.55f, farAlpha = 0.16f;
  for (int step : onionSteps(steps)) {
    if (step == currentStep) continue;
    render::Figure f = poseFigure(session, horizon.steps[size_t(step - 1)]);
    const float t = steps > 1 ? float(step - 1) / float(steps - 1) : 0.0f;
    f.color = horizon.color;
    f.color.a = nearAlpha + (farAlpha - nearAlpha) * t;
    f.boneRadius = horizon.groundTruth ? 7.0f : 8.0f;
    f.drawJoints = false;
    f.castShadow = false;
    out.push_back(std::move(f));
  }
  if (!trails || steps < 2) return;
  for (int j : session.landmarks().trailJoints()) {
    render::Figure trail;
    for (int k = 0; k < steps; ++k) {
      const float* p = horizon.steps[size_t(k)] + 3 * j;
      trail.joints.emplace_back(p[0], p[1], p[2]);
      trail.parents.push_back(k - 1);
    }
    trail.color = horizon.color;
    trail.color.a = 0.85f;
    trail.boneRadius = 5.0f;
    trail.drawJoints = false;
    trail.castShadow = false;
    out.push_back(std::move(trail));
  }
}

}  // namespace mocast::app
