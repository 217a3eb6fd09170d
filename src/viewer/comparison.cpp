// Ranking windows for the comparison list (see comparison.h).
#include "viewer/comparison.h"

#include <algorithm>
#include <cmath>

namespace mocast::app {

namespace {
bool validTrack(const Session& s, int t) {
  return t >= 0 && t < int(s.tracks().size());
}
}  // namespace

float windowValue(const Session& session, int a, int b, int start) {
  if (!validTrack(session, a)) return NAN;
  const std::vector<float> ea = session.rollingError(size_t(a));
  if (start < 0 || start >= int(ea.size())) return NAN;
  if (!validTrack(session, b) || b == a) return ea[size_t(start)];
  const std::vector<float> eb = session.rollingError(size_t(b));
  return start < int(eb.size()) ? ea[size_t(start)] - eb[size_t(start)] : NAN;
}

std::vector<RankedWindow> rankWindows(const Session& session, int a, int b) {
  std::vector<RankedWindow> all;
  if (!validTrack(session, a)) return all;
  const std::vector<float> ea = session.rollingError(size_t(a));
  const bool difference = validTrack(session, b) && b != a;
  const std::vector<float> eb = difference ? session.rollingError(size_t(b)) : std::vector<float>();
  for (size_t s = 0; s < ea.size(); ++s) {
    const float v = difference ? (s < eb.size() ? ea[s] - eb[s] : NAN) : ea[s];
    if (std::isfinite(v)) all.push_back({int(s), v});
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const RankedWindow& x, const RankedWindow& y) { return x.value > y.value; });
  // Greedy suppression: keep a window only when no kept one lies within a horizon of it.
  const int spacing = std::max(1, session.outputN());
  std::vector<char> taken(ea.size(), 0);
  std::vector<RankedWindow> kept;
  for (const RankedWindow& w : all) {
    const int lo = std::max(0, w.start - spacing + 1),
              hi = std::min(int(taken.size()) - 1, w.start + spacing - 1);
    bool near = false;
    for (int s = lo; s <= hi && !near; ++s) near = taken[size_t(s)];
    if (near) continue;
    taken[size_t(w.start)] = 1;
    kept.push_back(w);
  }
  return kept;
}

int nextRankedWindow(const std::vector<RankedWindow>& ranked, float current, bool worse) {
  if (ranked.empty()) return -1;
  if (!std::isfinite(current)) return worse ? ranked.front().start : ranked.back().start;
  // `ranked` runs from the largest value down.
  if (worse) {
    for (auto it = ranked.rbegin(); it != ranked.rend(); ++it)
      if (it->value > current) return it->start;
    return -1;
  }
  for (const RankedWindow& w : ranked)
    if (w.value < current) return w.start;
  return -1;
}

}  // namespace mocast::app
