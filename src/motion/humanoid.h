// The parts of a humanoid skeleton found from its hierarchy and rest pose, not its joint names:
// the pelvis, the spine up to the head, two legs and two arms, with left and right told apart by
// the geometry (the toes point forward). Names are only a hint where the geometry cannot decide.
// This is how a BVH clip no shipped joint map names still reaches a model (docs/viewer.md §3.6).
#pragma once

#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "base/result.h"
#include "motion/clip.h"
#include "motion/skeleton.h"
#include "motion/units.h"

namespace mocast::motion {

// One leg, from the hip socket down: -1 where the skeleton has no such joint.
struct HumanoidLeg {
  int hip = -1, knee = -1, ankle = -1, toe = -1, toeEnd = -1;
};

// One arm, from where it leaves the spine: -1 where the skeleton has no such joint.
struct HumanoidArm {
  int clavicle = -1;  // the first joint of the arm's branch, when it is not the shoulder itself
  int shoulder = -1, elbow = -1, wrist = -1, hand = -1, handEnd = -1;
};

struct Humanoid {
  int pelvis = -1;         // where the legs branch
  std::vector<int> spine;  // pelvis → thorax, both included
  int thorax = -1;         // where the arms branch (the spine's top)
  std::vector<int> neck;   // joints between the thorax and the head, bottom first (may be empty)
  int head = -1;
  int headTop = -1;              // a joint above the head, or -1
  HumanoidLeg legs[2];           // [0] left, [1] right
  HumanoidArm arms[2];           // [0] left, [1] right
  glm::dvec3 up{0, 1, 0};        // the rest pose's axes, in file coordinates
  glm::dvec3 forward{0, 0, 1};   // where the toes point
  glm::dvec3 left{1, 0, 0};      // up × forward
  std::vector<glm::dvec3> rest;  // every joint in the pose it was found in, file units
  double height = 0.0;           // that figure's height, file units
};

// A skeleton at one instant: every joint's world position and rotation, in file units and axes.
struct SkeletonPose {
  std::vector<glm::dvec3> position;
  std::vector<glm::dquat> rotation;
};

// The OFFSETs alone, every rotation zero. Some exporters' rest pose is no standing figure (bones
// along one axis, rotated into place by every frame): the parts are found in a posed frame.
SkeletonPose restPose(const Skeleton& skeleton);
std::vector<glm::dvec3> restPositions(const Skeleton& skeleton);
// The clip at `frame` (clamped to its frames; the rest pose when it has none).
SkeletonPose framePose(const Clip& clip, int frame);

// The humanoid in `skeleton` posed as `pose`, whose up axis is `up`; `sidePoses` (other frames of
// the clip) help tell left from right where `pose` alone does not. An error (at `path`) says
// which part is missing when it is not a humanoid: two legs and two arms beside and below a head.
Result<Humanoid> findHumanoid(const Skeleton& skeleton, const SkeletonPose& pose, UpAxis up,
                              const std::string& path,
                              const std::vector<SkeletonPose>& sidePoses = {});

}  // namespace mocast::motion
