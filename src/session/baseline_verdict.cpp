// A model's clip error against the baselines' (see baseline_verdict.h).
#include "session/baseline_verdict.h"

#include <cmath>
#include <cstdio>

#include "session/predictors.h"

namespace mocast::app {

namespace {

std::optional<size_t> trackOf(const Session& s, const char* source) {
  for (size_t t = 0; t < s.tracks().size(); ++t)
    if (s.tracks()[t].source == source) return t;
  return std::nullopt;
}

}  // namespace

std::string BaselineVerdict::warning() const {
  if (!loses()) return "";
  const bool zero = zeroVelocityMm <= constantVelocityMm;
  char text[200];
  std::snprintf(text, sizeof text,
                "no better than %s on this clip: %.1f mm against %.1f (%d windows)",
                zero ? "zero velocity" : "constant velocity", modelMm,
                zero ? zeroVelocityMm : constantVelocityMm, windows);
  return text;
}

std::optional<BaselineVerdict> baselineVerdict(const Session& session, size_t track) {
  const auto zero = trackOf(session, kZeroVelocity);
  const auto constant = trackOf(session, kConstantVelocity);
  if (!zero || !constant || track >= session.tracks().size()) return std::nullopt;
  const std::vector<float> m = session.rollingError(track), z = session.rollingError(*zero),
                           c = session.rollingError(*constant);
  BaselineVerdict v;
  for (size_t i = 0; i < m.size() && i < z.size() && i < c.size(); ++i) {
    if (!std::isfinite(m[i]) || !std::isfinite(z[i]) || !std::isfinite(c[i])) continue;
    v.modelMm += m[i], v.zeroVelocityMm += z[i], v.constantVelocityMm += c[i];
    ++v.windows;
  }
  if (v.windows == 0) return std::nullopt;
  v.modelMm /= v.windows, v.zeroVelocityMm /= v.windows, v.constantVelocityMm /= v.windows;
  return v;
}

}  // namespace mocast::app
