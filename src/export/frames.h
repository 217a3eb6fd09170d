// What every export writes: the frames of one window (observed + predicted) or of the whole clip,
// and per sequence (the ground truth, then each model) its positions in mm, colour and errors.
// GIF, PNG, glTF and BVH export all read this one description, so they show the same motion.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "base/enum_names.h"
#include "motion/positions.h"
#include "session/session.h"

namespace mocast::app {

enum class ExportRange { Window, Clip };  // the current window, or every frame of the clip
inline constexpr EnumNames<ExportRange, 2> kExportRangeNames{{"window", "clip"}};
static_assert(kExportRangeNames.size() == std::size_t(ExportRange::Clip) + 1,
              "a name per ExportRange");

struct ExportSequence {
  std::string name;    // "ground truth" or the model's name, as the legend shows it
  std::string source;  // the clip, a checkpoint folder, or "zero-velocity"
  glm::vec4 color{1.0f};
  motion::Positions positions;  // exported frames × joints, mm, +Y up
  // Per exported frame: MPJPE against the ground truth (mm), NaN where nothing was predicted.
  std::vector<float> mpjpe;
  float meanMpjpe() const;  // over the predicted frames; NaN when there are none
};

// One exported frame: the session frame it shows and what the renderer needs to draw it.
struct ExportFrame {
  int frame = 0;        // session frame
  int windowStart = 0;  // the window whose forecast is shown
  int step = 0;         // horizon step (1..outputN); <= 0 for an observed frame of the window
};

struct ExportFrames {
  ExportRange range = ExportRange::Window;
  double fps = 25.0;  // session rate
  std::vector<ExportFrame> frames;
  std::vector<ExportSequence> sequences;  // [0] is the ground truth
};

// Window: the inputN observed frames then the outputN predicted frames of the session's current
// window; models show the ground truth while they observe. Clip: every frame where a forecast
// made `horizon` steps earlier exists, each model showing that step-`horizon` forecast.
Result<ExportFrames> collectExportFrames(Session& session, ExportRange range, int horizon);

inline constexpr float kNotPredicted = std::numeric_limits<float>::quiet_NaN();

}  // namespace mocast::app
