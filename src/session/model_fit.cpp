// Model fit (see model_fit.h).
#include "session/model_fit.h"

#include <cmath>
#include <cstdio>

#include "motion/structure_map.h"

namespace mocast::app {

namespace {

// Resampling by more than this either way changes the motion's dynamics enough to warn.
constexpr double kResamplingWarning = 1.5;

std::string formatted(const char* format, double a, double b, double c) {
  char buf[200];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

}  // namespace

ModelFit modelFit(const Session& session, const model::PredictorInfo& model) {
  ModelFit fit;
  if (const motion::MappedMotion* m = session.mappedFor(model)) {
    fit.modelFps = m->modelFps();
    fit.clipFps = m->clipFps();
    const motion::MapBinding& b = m->binding();
    fit.map = b.map.name;
    fit.covered = b.covered;
    fit.required = b.required;
    for (bool s : b.synthesized) fit.synthesized += s;
  } else {
    // A dataset clip is fed at the model's own convention: the same frames it was trained on.
    fit.clipFps = fit.modelFps = 1000.0 / session.realFrameMs();
    fit.covered = fit.required = int(model.jointSet.used.size());
  }
  fit.resampling = fit.clipFps > 0 ? fit.modelFps / fit.clipFps : 1.0;
  if (fit.resampling > kResamplingWarning)
    fit.warnings.push_back(
        formatted("resampled %.1fx up from %g Hz: this model was trained on %g Hz motion",
                  fit.resampling, fit.clipFps, fit.modelFps));
  else if (fit.resampling < 1.0 / kResamplingWarning)
    fit.warnings.push_back(
        formatted("resampled %.1fx down from %g Hz: this model was trained on %g Hz motion",
                  1.0 / fit.resampling, fit.clipFps, fit.modelFps));
  if (fit.synthesized > 0)
    fit.warnings.push_back(std::to_string(fit.synthesized) + " of the " +
                           std::to_string(fit.required) +
                           " joints the model needs are synthesized (the skeleton lacks them)");
  return fit;
}

}  // namespace mocast::app
