// Left-right mirroring of a joint set's node vectors, so that training can also see every window
// as the other side of the body would move it (docs/models.md §4.1). Partners are found by name
// (Left/Right, L/R); the lateral axis is the one along which the partners' rest positions differ.
#pragma once

#include <vector>

#include "base/result.h"
#include "motion/joint_set.h"

namespace mocast::motion {

struct NodeMirror {
  // Mirrored node k takes the coordinates of node sourceNode[k], its lateral one negated.
  std::vector<int> sourceNode;
  int lateralAxis = 0;  // 0, 1 or 2: x, y or z
  int pairs = 0;        // used joints that have a partner on the other side
};

// The partner of every joint of `set`'s skeleton (itself for a joint on the midline), by name.
std::vector<int> jointPartners(const JointSet& set);

// Fails when a used joint's partner is not used, or when no used joint has a partner.
Result<NodeMirror> nodeMirror(const JointSet& set);

// `frames` node vectors from `in` to `out` (nodeCount floats each), mirrored.
void mirrorNodes(const NodeMirror& mirror, const float* in, int frames, float* out);

}  // namespace mocast::motion
