// The shipped joint sets and set comparison (see joint_set.h); indices are LearnTrajDep's.
#include "motion/joint_set.h"

#include <algorithm>

namespace mocast::motion {

namespace {

JointSet makeSet(std::string name, Format f, int joints, std::vector<int> ignored,
                 std::vector<std::pair<int, int>> twins) {
  JointSet s;
  s.name = std::move(name);
  s.skeleton = f;
  s.skeletonJoints = joints;
  for (int j = 0; j < joints; ++j)
    if (std::find(ignored.begin(), ignored.end(), j) == ignored.end()) s.used.push_back(j);
  s.twins = std::move(twins);
  return s;
}

}  // namespace

std::vector<int> JointSet::usedDims() const {
  std::vector<int> dims;
  for (int j : used)
    for (int a = 0; a < 3; ++a) dims.push_back(3 * j + a);
  return dims;
}

bool JointSet::isUsed(int joint) const {
  return std::binary_search(used.begin(), used.end(), joint);
}

bool JointSet::isConstant(int joint) const {
  if (isUsed(joint)) return false;
  for (auto [ignored, twin] : twins)
    if (ignored == joint) return false;
  return true;
}

bool sameJointSet(const JointSet& a, const JointSet& b) {
  if (a.name != b.name || a.used != b.used || a.skeletonJoints != b.skeletonJoints) return false;
  if (!a.own || !b.own) return !a.own && !b.own;
  return a.own->names() == b.own->names() && a.own->parents() == b.own->parents();
}

const JointSet& h36m22() {
  static const JointSet s =
      makeSet("h36m-22", Format::H36m, 32, {0, 1, 6, 11, 16, 20, 23, 24, 28, 31},
              {{16, 13}, {20, 19}, {23, 22}, {24, 13}, {28, 27}, {31, 30}});
  return s;
}

const JointSet& cmu25() {
  static const JointSet s =
      makeSet("cmu-25", Format::Cmu, 38, {0, 1, 2, 7, 8, 13, 16, 20, 29, 24, 27, 33, 36},
              {{16, 15}, {20, 15}, {29, 15}, {24, 23}, {27, 23}, {33, 32}, {36, 32}});
  return s;
}

std::optional<JointSet> findJointSet(std::string_view name) {
  if (name == "h36m-22") return h36m22();
  if (name == "cmu-25") return cmu25();
  return std::nullopt;
}

std::vector<std::string> jointSetNames() {
  return {"h36m-22", "cmu-25"};
}

std::string everyNthFrame(int step) {
  if (step <= 1) return "every frame";
  if (step == 2) return "every second frame";
  const char* suffix = step == 3 ? "rd" : "th";
  return "every " + std::to_string(step) + suffix + " frame";
}

double datasetFileHz(Format format) {
  return format == Format::H36m ? 50.0 : format == Format::Cmu ? 120.0 : 0.0;
}

double trainingFramesHz(const JointSet& set, int frameStep) {
  const double files = datasetFileHz(set.skeleton);
  return files > 0 ? files / std::max(1, frameStep) : 25.0;
}

std::optional<JointSet> jointSetFor(Format f) {
  if (f == Format::H36m) return h36m22();
  if (f == Format::Cmu) return cmu25();
  return std::nullopt;
}

}  // namespace mocast::motion
