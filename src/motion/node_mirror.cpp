// Node mirroring (see node_mirror.h).
#include "motion/node_mirror.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>

#include <glm/vec3.hpp>

#include "motion/humanoid.h"
#include "motion/joint_map.h"

namespace mocast::motion {

namespace {

// Side markers as exporters write them: a prefix ("LeftArm", "LThumb", "l_hip") or a suffix
// ("Arm_L", "arm.l"). A one-letter prefix counts only before a capital or a separator, so that
// "LowerBack" is no left joint.
struct SideMarker {
  const char* left;
  const char* right;
  bool prefix;
};
constexpr std::array<SideMarker, 10> kSideMarkers{{{"Left", "Right", true},
                                                   {"left", "right", true},
                                                   {"L_", "R_", true},
                                                   {"l_", "r_", true},
                                                   {"L", "R", true},
                                                   {"_L", "_R", false},
                                                   {"_l", "_r", false},
                                                   {".L", ".R", false},
                                                   {".l", ".r", false},
                                                   {"Left", "Right", false}}};

bool startsWith(const std::string& s, const std::string& p) {
  return s.size() > p.size() && s.compare(0, p.size(), p) == 0;
}
bool endsWith(const std::string& s, const std::string& p) {
  return s.size() > p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0;
}

// `name` with its side swapped, or "" when it names no side.
std::string swappedSide(const std::string& name) {
  for (const SideMarker& m : kSideMarkers)
    for (auto [from, to] : {std::pair{m.left, m.right}, std::pair{m.right, m.left}}) {
      const std::string f = from, t = to;
      if (m.prefix && startsWith(name, f)) {
        const char next = name[f.size()];
        if (f.size() == 1 && !std::isupper(static_cast<unsigned char>(next)) && next != '_')
          continue;
        return t + name.substr(f.size());
      }
      if (!m.prefix && endsWith(name, f)) return name.substr(0, name.size() - f.size()) + t;
    }
  return "";
}

// The axis along which partners sit apart at rest (x for LearnTrajDep's skeletons).
int lateralAxis(const JointSet& set, const std::vector<int>& partner) {
  const std::vector<glm::dvec3> rest = restPositions(datasetSkeleton(set));
  glm::dvec3 apart(0.0);
  for (size_t j = 0; j < partner.size(); ++j) {
    const glm::dvec3 d = rest[j] - rest[size_t(partner[j])];
    apart += glm::dvec3(std::abs(d.x), std::abs(d.y), std::abs(d.z));
  }
  return apart.x >= apart.y && apart.x >= apart.z ? 0 : (apart.y >= apart.z ? 1 : 2);
}

}  // namespace

std::vector<int> jointPartners(const JointSet& set) {
  const int joints = datasetSkeleton(set).jointCount();
  std::vector<int> partner(static_cast<size_t>(joints));
  for (int j = 0; j < joints; ++j) {
    const std::string other = swappedSide(datasetJointName(set, j));
    const int k = other.empty() ? -1 : findDatasetJoint(set, other);
    partner[size_t(j)] = k >= 0 ? k : j;
  }
  return partner;
}

Result<NodeMirror> nodeMirror(const JointSet& set) {
  const std::vector<int> partner = jointPartners(set);
  NodeMirror m;
  m.lateralAxis = lateralAxis(set, partner);
  for (int j : set.used) {
    const int p = partner[size_t(j)];
    if (!set.isUsed(p))
      return makeError("", 0, 0,
                       "joint set '" + set.name + "' uses " + datasetJointName(set, j) +
                           " but not its partner " + datasetJointName(set, p),
                       "mirroring needs both sides of the body; leave \"mirror\" out");
    const auto at = std::lower_bound(set.used.begin(), set.used.end(), p) - set.used.begin();
    m.sourceNode.push_back(int(at));
    m.pairs += p != j ? 1 : 0;
  }
  if (m.pairs == 0)
    return makeError("", 0, 0, "no joint of set '" + set.name + "' has a partner on the other side",
                     "mirroring finds partners by name (Left/Right, L/R, _L/_R); leave \"mirror\" "
                     "out");
  return m;
}

void mirrorNodes(const NodeMirror& m, const float* in, int frames, float* out) {
  const size_t joints = m.sourceNode.size(), n = 3 * joints;
  for (int f = 0; f < frames; ++f) {
    const float* from = in + size_t(f) * n;
    float* to = out + size_t(f) * n;
    for (size_t k = 0; k < joints; ++k) {
      for (int a = 0; a < 3; ++a) to[3 * k + a] = from[3 * size_t(m.sourceNode[k]) + a];
      to[3 * k + size_t(m.lateralAxis)] = -to[3 * k + size_t(m.lateralAxis)];
    }
  }
}

}  // namespace mocast::motion
