// Whether a model forecasts the open clip better than standing still: its mean error over the
// clip's windows beside the zero- and constant-velocity baselines' on the same windows, from the
// session's rolling errors (docs/viewer.md §3.7). The viewer flags a model that loses.
#pragma once

#include <optional>
#include <string>

#include "session/session.h"

namespace mocast::app {

struct BaselineVerdict {
  int windows = 0;  // window starts where the model and both baselines have an error
  double modelMm = 0.0, zeroVelocityMm = 0.0, constantVelocityMm = 0.0;
  bool losesToZeroVelocity() const { return modelMm >= zeroVelocityMm; }
  bool losesToConstantVelocity() const { return modelMm >= constantVelocityMm; }
  bool loses() const { return losesToZeroVelocity() || losesToConstantVelocity(); }
  // "no better than constant velocity on this clip: 48.7 mm against 33.1 (120 windows)"; "" when
  // the model wins.
  std::string warning() const;
};

// The verdict on `track` (a model, not a baseline) against the session's baseline tracks; none
// while either baseline is missing or no window has all three errors yet.
std::optional<BaselineVerdict> baselineVerdict(const Session& session, size_t track);

}  // namespace mocast::app
