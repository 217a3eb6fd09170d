// A collection's own joint set and by-name binding (see own_joints.h).
#include "motion/own_joints.h"

#include <algorithm>

#include <glm/glm.hpp>

namespace mocast::motion {

namespace {

std::vector<std::vector<int>> childrenOf(const Skeleton& s) {
  std::vector<std::vector<int>> children(size_t(s.jointCount()));
  for (int j = 0; j < s.jointCount(); ++j)
    if (int p = s.joints[size_t(j)].parent; p >= 0) children[size_t(p)].push_back(j);
  return children;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

int findByName(const Skeleton& s, const std::string& name) {
  if (int k = s.find(name); k >= 0) return k;
  const std::string want = normalizeJointName(name);
  for (int k = 0; k < s.jointCount(); ++k)
    if (normalizeJointName(s.joints[size_t(k)].name) == want) return k;
  return -1;
}

bool isAncestor(const Skeleton& s, int ancestor, int joint) {
  for (int j = s.joints[size_t(joint)].parent; j >= 0; j = s.joints[size_t(j)].parent)
    if (j == ancestor) return true;
  return false;
}

}  // namespace

int pelvisJoint(const Skeleton& s) {
  std::vector<int> roots = s.roots();
  if (roots.empty()) return -1;
  const auto children = childrenOf(s);
  int j = roots.front();
  while (children[size_t(j)].size() == 1) j = children[size_t(j)].front();
  return children[size_t(j)].empty() ? roots.front() : j;
}

JointSet makeOwnJointSet(const std::vector<std::string>& names, const std::vector<int>& parents,
                         const std::vector<glm::dvec3>& offsetsMm, std::vector<int> used,
                         std::vector<std::pair<int, int>> twins) {
  auto skeleton = std::make_shared<Skeleton>();
  for (size_t j = 0; j < names.size(); ++j) {
    Joint joint;
    joint.name = names[j];
    joint.parent = parents[j];
    joint.offset = offsetsMm[j];
    skeleton->joints.push_back(std::move(joint));
  }
  JointSet s;
  s.name = kCollectionJointSet;
  s.skeleton = Format::Bvh;
  s.skeletonJoints = int(names.size());
  std::sort(used.begin(), used.end());
  s.used = std::move(used);
  s.twins = std::move(twins);
  s.own = std::move(skeleton);
  return s;
}

Result<JointSet> ownJointSet(const Clip& clip) {
  const Skeleton& src = clip.skeleton;
  const int pelvis = pelvisJoint(src);
  if (pelvis < 0)
    return makeError(clip.path, 0, 0, "the skeleton has no joints", "open a BVH file with joints");
  // The pelvis's subtree, in file order (parents come before their children).
  std::vector<int> index(size_t(src.jointCount()), -1);
  std::vector<std::string> names;
  std::vector<int> parents;
  std::vector<glm::dvec3> offsets;
  const double mm = clip.units.mmPerUnit();
  for (int j = pelvis; j < src.jointCount(); ++j) {
    const Joint& joint = src.joints[size_t(j)];
    if (j != pelvis && (joint.parent < 0 || index[size_t(joint.parent)] < 0)) continue;
    index[size_t(j)] = int(names.size());
    names.push_back(joint.name);
    parents.push_back(j == pelvis ? -1 : index[size_t(joint.parent)]);
    offsets.push_back(j == pelvis ? glm::dvec3(0.0) : joint.offset * mm);
  }
  JointSet set = makeOwnJointSet(names, parents, offsets, {}, {});
  std::vector<int> used;
  std::vector<std::pair<int, int>> twins;
  for (int j = 1; j < set.skeletonJoints; ++j)
    if (!zeroLengthJoint(set, j)) used.push_back(j);
  for (int j = 1; j < set.skeletonJoints; ++j) {
    if (!zeroLengthJoint(set, j)) continue;
    // A zero-length joint sits on its parent: it copies the nearest used ancestor, or stays
    // constant when it sits on the root.
    int a = parents[size_t(j)];
    while (a > 0 && zeroLengthJoint(set, a)) a = parents[size_t(a)];
    if (a > 0) twins.push_back({j, a});
  }
  if (used.empty())
    return makeError(clip.path, 0, 0,
                     "no joint below the pelvis (" + names.front() + ") has a non-zero rest offset",
                     "a collection's own joint set needs a skeleton with bones; use a shipped "
                     "joint set through a joint map");
  return makeOwnJointSet(names, parents, offsets, std::move(used), std::move(twins));
}

Result<MapBinding> bindOwnJoints(const JointSet& set, const Skeleton& source,
                                 const std::string& clipPath) {
  const Skeleton& own = datasetSkeleton(set);
  MapBinding b;
  b.map.name = kByNameBinding;
  b.map.jointSet = set.name;
  b.map.skeleton = "the model's own joints (" + own.joints.front().name + " and below), by name";
  b.set = set;
  b.place.assign(size_t(set.skeletonJoints), {});
  b.datasetOf.assign(size_t(source.jointCount()), -1);
  for (int j = 0; j < set.skeletonJoints; ++j) {
    int k = findByName(source, own.joints[size_t(j)].name);
    b.place[size_t(j)].joint = k;
    if (k >= 0 && b.datasetOf[size_t(k)] < 0) b.datasetOf[size_t(k)] = j;
  }
  std::vector<int> required = requiredTargets(set);
  b.required = int(required.size());
  for (int j : required) {
    if (b.place[size_t(j)].resolved())
      ++b.covered;
    else
      b.missing.push_back(own.joints[size_t(j)].name);
  }
  if (!b.missing.empty())
    return makeError(clipPath, 0, 0,
                     "this clip lacks " + std::to_string(b.missing.size()) + " of the " +
                         std::to_string(b.required) +
                         " joints the model needs (it was trained on a BVH collection's own "
                         "joints): " +
                         joinNames(b.missing),
                     "open a clip of the skeleton the model was trained on (root " +
                         own.joints.front().name +
                         "), or use a model of a shipped joint set (h36m-22, cmu-25), which "
                         "reaches other skeletons through a joint map");
  // The same tree: each joint below its parent's match (joints between them may be extra).
  for (int j = 1; j < set.skeletonJoints; ++j) {
    int k = b.place[size_t(j)].joint, p = own.joints[size_t(j)].parent;
    while (p > 0 && b.place[size_t(p)].joint < 0) p = own.joints[size_t(p)].parent;
    if (k < 0 || p < 0) continue;
    int kp = b.place[size_t(p)].joint;
    if (kp < 0 || kp == k || !isAncestor(source, kp, k))
      return makeError(clipPath, 0, 0,
                       "joint " + source.joints[size_t(k)].name + " does not hang below " +
                           own.joints[size_t(p)].name +
                           " in this clip, as it does in the model's skeleton",
                       "open a clip of the skeleton the model was trained on");
  }
  for (int i = 0; i < source.jointCount(); ++i)
    if (b.datasetOf[size_t(i)] < 0 && !source.joints[size_t(i)].endSite)
      b.unmapped.push_back(source.joints[size_t(i)].name);
  return b;
}

}  // namespace mocast::motion
