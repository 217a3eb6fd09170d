// The onion skin: a sequence's whole horizon at once, as fading ghosts of its poses, and optional
// trails that the head, wrists and ankles draw through it. Ghosts are thin, jointless and lighter
// the further into the future they are, so the current pose stays the one that reads as solid
// (docs/viewer.md §1.11).
#pragma once

#include <vector>

#include <glm/vec4.hpp>

#include "render/scene.h"
#include "session/session.h"

namespace mocast::app {

// At most this many ghosts per sequence, evenly spread over the horizon.
inline constexpr int kOnionGhosts = 10;

// One sequence over the horizon: the frame (joints × 3, mm) of each step 1..outputN.
struct HorizonFrames {
  std::vector<const float*> steps;
  glm::vec4 color{1.0f};
  bool groundTruth = false;
};

// The horizon steps that get a ghost (1-based): up to kOnionGhosts of 1..steps, the last always.
std::vector<int> onionSteps(int steps);

// Ghosts of every onion step but `currentStep`, and (with `trails`) one trail per landmark joint.
void addOnionFigures(const Session& session, const HorizonFrames& horizon, int currentStep,
                     bool trails, std::vector<render::Figure>& out);

}  // namespace mocast::app
