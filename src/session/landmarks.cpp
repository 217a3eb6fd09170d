// Landmark joints of a clip (see landmarks.h).
#include "session/landmarks.h"

#include "motion/humanoid.h"

namespace mocast::app {

std::vector<int> Landmarks::trailJoints() const {
  std::vector<int> out;
  for (int j : {head, wrists[0], wrists[1], ankles[0], ankles[1]})
    if (j >= 0) out.push_back(j);
  return out;
}

Landmarks findLandmarks(const motion::Clip& clip) {
  Landmarks l;
  if (clip.skeleton.jointCount() == 0) return l;
  // The first frame usually stands; the rest pose helps where it does not (as joint maps do).
  std::vector<motion::SkeletonPose> poses{motion::framePose(clip, 0),
                                          motion::restPose(clip.skeleton)};
  for (const motion::SkeletonPose& pose : poses) {
    auto h = motion::findHumanoid(clip.skeleton, pose, clip.up, clip.path, poses);
    if (!h) continue;
    for (int side = 0; side < 2; ++side) {
      l.hips[side] = h->legs[side].hip;
      l.ankles[side] = h->legs[side].ankle;
      l.wrists[side] = h->arms[side].wrist;
    }
    l.head = h->headTop >= 0 ? h->headTop : h->head;
    return l;
  }
  return l;
}

std::string displayJointName(const motion::Skeleton& skeleton, int j) {
  const motion::Joint& joint = skeleton.joints[size_t(j)];
  if (joint.parent < 0) return joint.name;
  bool leaf = true;
  for (const motion::Joint& other : skeleton.joints) leaf = leaf && other.parent != j;
  // H3.6M's leaves are all "Site", CMU's "<Something>_End", a BVH End Site "<Parent>_End".
  const std::string suffix = "_End";
  const bool endName =
      joint.name.size() > suffix.size() &&
      joint.name.compare(joint.name.size() - suffix.size(), suffix.size(), suffix) == 0;
  if (leaf && (joint.name == "Site" || endName || joint.endSite))
    return skeleton.joints[size_t(joint.parent)].name + " end";
  return joint.name;
}

}  // namespace mocast::app
