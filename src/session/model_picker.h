// Which model to show when none is named: the committed model that forecast the clip's own past
// best. The clip benchmark scores each candidate on windows that end before the moment to
// forecast (no look ahead), over its own horizon beside the baselines over the same horizon, and
// the one furthest below the better baseline wins; with too little past, the model whose
// training rate is nearest the clip's. The choice says why (docs/viewer.md §3.7), and comes with
// its blend with the baselines, fit on the same past (§3.8).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/result.h"
#include "model/blended_predictor.h"
#include "model/dataset.h"
#include "model/predictor.h"
#include "session/clip_benchmark.h"

namespace mocast::app {

struct ModelChoice {
  std::string checkpoint;  // the folder
  std::string name;
  std::string why;  // one sentence for the user
  // Its blend with the baselines, fit on the past it was judged on; none when not asked for
  // (options.blend) or when it was chosen by rate.
  std::optional<model::BlendWeights> blend;
};

// The choice's model, blended with the baselines when the choice says so.
Result<std::unique_ptr<model::Predictor>> openChoice(const ModelChoice& choice,
                                                     model::Dataset datasetHint,
                                                     model::Precision precision);

// The candidates scored on the frames before `before` (a clip frame; -1: the first half of the
// clip), and the choice, or none where that past has too few windows to judge on.
struct PastJudgement {
  ClipScore past;  // one row per candidate, each at its own horizon and windows
  int before = 0;  // the clip frame the past ends at (`before`, or half the clip for -1)
  std::optional<ModelChoice> choice;
  std::string leftOut;  // why there is no choice although the past was long enough, or ""
};
Result<PastJudgement> judgeOnPast(const std::string& path,
                                  const std::vector<std::string>& candidates, int before,
                                  const ClipBenchmarkOptions& options = {});

// Where `judged` has no choice because the past was too short: the candidate whose training rate
// is nearest the clip's, among those the whole clip can feed (an error when it says why every one
// was left out).
Result<ModelChoice> pickByRate(const std::string& path, const PastJudgement& judged,
                               const ClipBenchmarkOptions& options = {});

// Picks among `candidates` for the clip at `path`, judging on the frames before `before` (a clip
// frame; -1: the first half of the clip); with too little past, by rate.
Result<ModelChoice> pickModel(const std::string& path, const std::vector<std::string>& candidates,
                              int before, const ClipBenchmarkOptions& options = {});

}  // namespace mocast::app
