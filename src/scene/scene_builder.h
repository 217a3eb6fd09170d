// From the session to a render::Scene: which figures stand where and in what colours, for the
// overlay layout or one viewport per model. The viewer, `mocast render` and the exports all build
// their frames here, so every output shows the same picture.
#pragma once

#include <string>

#include "base/enum_names.h"
#include "render/overlay.h"
#include "render/scene.h"
#include "session/session.h"

namespace mocast::app {

enum class Layout { Overlay, SideBySide };
inline constexpr EnumNames<Layout, 2> kLayoutNames{{"overlay", "side-by-side"}};
static_assert(kLayoutNames.size() == std::size_t(Layout::SideBySide) + 1, "a name per Layout");

struct ViewSettings {
  Layout layout = Layout::Overlay;
  bool heat = false;  // tint each model's joints by their error
  bool showGroundTruth = true;
  bool showFloor = true;
  bool onion = false;   // the whole horizon as fading ghosts (scene/onion.h)
  bool trails = false;  // with the onion skin: head, wrist and ankle trails
  // Shared by every viewport (linked cameras). In follow mode each frame fits it to the window
  // (scene/framing.h), every viewport to the same figures.
  render::OrbitCamera camera;
};

// The scene at horizon step `step` (1..outputN) of the current window, for a target of
// width × height pixels. Steps 1-inputN..0 are the observed frames, drawn without the models.
render::Scene buildScene(Session& session, const ViewSettings& settings, int step, int width,
                         int height);

// Legend entries for the visible sequences.
render::Legend buildLegend(const Session& session, const ViewSettings& settings);

// "walking_1.txt  start 240  +160 ms (4/10)"
std::string captionText(const Session& session, int step);

}  // namespace mocast::app
