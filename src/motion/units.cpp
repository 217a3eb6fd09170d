// Unit and up-axis detection. A standing adult is about 1.7 m tall, so the unit whose reading of
// the rest-pose height lands closest to that (on a log scale) wins. CMU's ASF unit is 1/0.45 inch.
#include "motion/units.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/glm.hpp>

#include "motion/clip.h"
#include "motion/fk.h"

namespace mocast::motion {

namespace {
constexpr double kTypicalHeightMm = 1700.0;
constexpr double kSpanPerHeight = 1.5;
// Beyond this factor from the typical height no adult fits (and the Bandai actors, whose rest
// skeleton has no fingers, still read 1.32 m), so the unit is likely not a standard one.
constexpr double kUnusualHeightFactor = 1.35;

// Bone vectors: the OFFSETs, or the first frame's values where position channels replace them.
// A joint whose position channels move over the clip carries the body's travel, not a bone
// (Bandai's Hips, below a static floor root), so its link is left out.
std::vector<glm::dvec3> effectiveOffsets(const Clip& clip) {
  const Skeleton& s = clip.skeleton;
  std::vector<glm::dvec3> offsets(s.joints.size());
  for (int i = 0; i < s.jointCount(); ++i) {
    const Joint& j = s.joints[i];
    offsets[i] = j.offset;
    if (j.parent < 0 || clip.frameCount == 0) continue;
    for (size_t k = 0; k < j.channels.size(); ++k) {
      if (!isPosition(j.channels[k])) continue;
      int column = j.firstChannel + int(k);
      float lo = clip.row(0)[column], hi = lo;
      for (int f = 1; f < clip.frameCount; ++f)
        lo = std::min(lo, clip.row(f)[column]), hi = std::max(hi, clip.row(f)[column]);
      if (hi - lo > 1e-3 * (1.0 + std::fabs(lo))) {
        offsets[i] = glm::dvec3(0.0);
        break;
      }
      offsets[i][channelAxis(j.channels[k])] = lo;
    }
  }
  return offsets;
}

// Longest path between two joints, measured along bones (the tree's weighted diameter).
double boneSpan(const Skeleton& s, const std::vector<glm::dvec3>& offsets) {
  const int n = s.jointCount();
  if (n == 0) return 0.0;
  std::vector<std::vector<std::pair<int, double>>> adjacent(n);
  for (int i = 0; i < n; ++i)
    if (s.joints[i].parent >= 0) {
      double len = glm::length(offsets[i]);
      adjacent[i].push_back({s.joints[i].parent, len});
      adjacent[s.joints[i].parent].push_back({i, len});
    }
  auto farthest = [&](int from, double& distance) {
    std::vector<double> dist(n, -1.0);
    std::vector<int> stack{from};
    dist[from] = 0.0;
    int best = from;
    while (!stack.empty()) {
      int v = stack.back();
      stack.pop_back();
      if (dist[v] > dist[best]) best = v;
      for (auto [w, len] : adjacent[v])
        if (dist[w] < 0) dist[w] = dist[v] + len, stack.push_back(w);
    }
    distance = dist[best];
    return best;
  };
  double span = 0.0;
  for (int root : s.roots()) {
    double d;
    int end = farthest(root, d);
    farthest(end, d);
    span = std::max(span, d);
  }
  return span;
}
}  // namespace

double millimetresPer(Units u) {
  switch (u) {
    case Units::Millimetre:
      return 1.0;
    case Units::Centimetre:
      return 10.0;
    case Units::Metre:
      return 1000.0;
    case Units::Inch:
      return 25.4;
    case Units::Foot:
      return 304.8;
    case Units::CmuUnit:
      return 25.4 / 0.45;
  }
  return 1.0;
}

std::optional<UpAxis> parseUpAxis(std::string_view s) {
  if (s.size() != 1) return std::nullopt;
  return kUpAxisNames.parse(std::string(1, char(std::tolower(static_cast<unsigned char>(s[0])))));
}

UpAxis detectUpAxis(const Clip& clip) {
  const Skeleton& s = clip.skeleton;
  std::vector<glm::dvec3> p(s.jointCount());
  if (clip.frameCount > 0) {
    poseFrame(s, clip.row(0), false, NonRootPositions::Replace, p.data());
  } else {
    for (int i = 0; i < s.jointCount(); ++i)
      p[i] =
          (s.joints[i].parent >= 0 ? p[s.joints[i].parent] : glm::dvec3(0.0)) + s.joints[i].offset;
  }
  // Roots are left out: some files keep a static root on the floor far from the body.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int i = 0; i < s.jointCount(); ++i) {
    if (s.joints[i].parent < 0 && s.jointCount() > 1) continue;
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[i][a]), hi[a] = std::max(hi[a], p[i][a]);
  }
  double y = hi[1] - lo[1], z = hi[2] - lo[2];
  return z > 1.3 * y ? UpAxis::Z : UpAxis::Y;
}

UnitsDecision detectUnits(const Clip& clip) {
  UnitsDecision d;
  double span = boneSpan(clip.skeleton, effectiveOffsets(clip));
  d.figureHeight = span / kSpanPerHeight;
  if (!(d.figureHeight > 0.0)) {
    d.units = Units::Centimetre;
    d.reason = "the skeleton has no bone lengths; assuming cm";
    return d;
  }
  double best = 1e300;
  for (Units u : kUnitsNames.values()) {
    double miss = std::fabs(std::log(d.figureHeight * millimetresPer(u) / kTypicalHeightMm));
    if (miss < best) best = miss, d.units = u;
  }
  d.detected = d.units;
  const double metres = d.figureHeight * millimetresPer(d.units) / 1000.0;
  d.unusualHeight = best > std::log(kUnusualHeightFactor);
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "bones span %.4g units end to end, a figure about %.4g tall: %.2f m in %s", span,
                d.figureHeight, metres, std::string(unitsName(d.units)).c_str());
  d.reason = buf;
  if (d.unusualHeight)
    d.reason +=
        std::string(metres > 1.7 ? "; taller than a person" : "; shorter than an adult") +
        ", so the file may use a unit of its own: if the figure looks wrong, pick the units";
  return d;
}

}  // namespace mocast::motion
