// Fitting the blend of a model with the baselines (model/blended_predictor.h) to a clip's past: on
// the windows before options.endFrame, for each future frame, the weights (summing to one, none
// negative) whose blend of the model's, constant velocity's and zero velocity's forecasts is
// nearest the clip in squared error, on the clip joints the errors are scored on (docs/viewer.md
// §3.8).
#pragma once

#include <string>
#include <vector>

#include "base/result.h"
#include "model/blended_predictor.h"
#include "session/clip_benchmark.h"

namespace mocast::app {

// The weights for `checkpoint` on the clip at `path`, per output frame of the model, fit on the
// windows of every past in `pasts` together (the picker's: the past as it was, and played
// backwards; docs/viewer.md §3.10). An error when they hold no window the model can forecast.
Result<model::BlendWeights> fitBlend(const std::string& path, const std::string& checkpoint,
                                     const std::vector<ClipBenchmarkOptions>& pasts);
// The same on one past.
Result<model::BlendWeights> fitBlend(const std::string& path, const std::string& checkpoint,
                                     const ClipBenchmarkOptions& past);

// The weights (a, c) on the triangle a, c ≥ 0, a + c ≤ 1 minimising
// |z + a (m − z) + c (v − z) − truth|², given G = [[u·u, u·v], [u·v, v·v]] and b = [u·r, v·r]
// for u = m − z, v = v − z, r = truth − z.
struct BlendPair {
  double model = 0.0, constantVelocity = 0.0;
};
BlendPair bestBlendOnTriangle(const double g[2][2], const double b[2]);

}  // namespace mocast::app
