// Mapping by structure on the real shared BVH clips: with every joint renamed j0, j1, ..., each
// skeleton still binds to h36m-22 and cmu-25, to the joints the shipped map names (its core
// joints exactly, the rest within a few centimetres at rest). Left and right come from the
// geometry, not the names; joints a skeleton lacks are synthesized and marked; and a skeleton
// that is no humanoid is refused, naming the part it lacks.
#include <set>

#include <glm/glm.hpp>

#include "base/file_io.h"
#include "motion/bvh_reader.h"
#include "motion/humanoid.h"
#include "motion/joint_map.h"
#include "motion/mapped_motion.h"
#include "motion/structure_map.h"
#include "motion_test_util.h"

namespace mocast::testing {
namespace {

const motion::JointSet* const kSets[] = {&motion::h36m22(), &motion::cmu25()};

motion::Skeleton renamed(motion::Skeleton s) {
  for (size_t j = 0; j < s.joints.size(); ++j) s.joints[j].name = "j" + std::to_string(j);
  return s;
}

// Where a binding puts dataset joint `d` on the skeleton in `pose` (file units).
glm::dvec3 posedPlace(const motion::MapBinding& b, const motion::SkeletonPose& pose, int d) {
  const motion::MapBinding::Place& p = b.place[size_t(d)];
  if (p.joint >= 0) return pose.position[size_t(p.joint)];
  if (p.frame >= 0)
    return pose.position[size_t(p.frame)] + pose.rotation[size_t(p.frame)] * p.offset;
  return glm::mix(pose.position[size_t(p.from)], pose.position[size_t(p.to)], p.t);
}

// The joints every humanoid has, which a structure binding must find exactly where a shipped
// map names them.
bool coreJoint(const std::string& name) {
  static const std::set<std::string> kCore = {
      "Hips",    "LeftUpLeg",   "LeftLeg",  "LeftFoot", "RightUpLeg",   "RightLeg",  "RightFoot",
      "LeftArm", "LeftForeArm", "LeftHand", "RightArm", "RightForeArm", "RightHand", "Head"};
  return kCore.count(name) > 0;
}

TEST(StructureMap, EverySharedSkeletonBindsWithItsNamesRemovedToTheShippedMapsJoints) {
  for (const std::string& path : filesUnder(sharedData() + "/bvh", ".bvh")) {
    motion::Clip clip = loadOrFail(path);
    motion::Clip anonymous = clip;
    anonymous.skeleton = renamed(clip.skeleton);
    const motion::SkeletonPose pose = motion::framePose(clip, 0);
    for (const motion::JointSet* set : kSets) {
      SCOPED_TRACE(fileName(path) + " → " + set->name);
      auto shipped = motion::chooseJointMap(shippedMaps(), clip.skeleton, *set, "", path);
      ASSERT_TRUE(shipped.ok()) << shipped.error().format();
      auto structural = motion::bindClipSkeleton(shippedMaps(), anonymous, *set, "structure");
      ASSERT_TRUE(structural.ok()) << structural.error().format();
      EXPECT_TRUE(structural->complete());
      for (int d : motion::requiredTargets(*set)) {
        const std::string name = motion::datasetJointName(*set, d);
        const motion::MapBinding::Place &s = structural->place[size_t(d)],
                                        &m = shipped->place[size_t(d)];
        if (coreJoint(name) && m.joint >= 0) {
          EXPECT_EQ(s.joint, m.joint)
              << name << ": shipped " << clip.skeleton.joints[size_t(m.joint)].name;
          continue;
        }
        // The ends (head top, toe and finger tips) are often guesses on both sides: a shipped map
        // extends a bone by a factor, the structure takes an end joint or extends another bone.
        const bool end =
            name.find("Site") != std::string::npos || name.find("End") != std::string::npos ||
            name.find("Thumb") != std::string::npos || name.find("Index") != std::string::npos;
        double apart =
            glm::length(posedPlace(*structural, pose, d) - posedPlace(*shipped, pose, d));
        EXPECT_LT(apart * clip.units.mmPerUnit(), end ? 100.0 : 60.0) << name;
      }
    }
  }
}

// Swapping every Left and Right in the names changes nothing: the toes say where forward is.
TEST(StructureMap, LeftAndRightComeFromTheGeometry) {
  motion::Clip clip = loadOrFail(sharedData() + "/bvh/cmu_01_01_playground_forward_jumps.bvh");
  motion::Skeleton mirrored = clip.skeleton;
  for (motion::Joint& j : mirrored.joints) {
    std::string& n = j.name;
    for (auto [from, to] : {std::pair{"Left", "Tmp"}, {"Right", "Left"}, {"Tmp", "Right"}})
      if (size_t at = n.find(from); at != std::string::npos)
        n.replace(at, std::string(from).size(), to);
  }
  auto shipped = motion::chooseJointMap(shippedMaps(), clip.skeleton, motion::h36m22(), "", "");
  auto structural =
      motion::bindByStructure(mirrored, motion::framePose(clip, 0), clip.up, motion::h36m22(), "");
  ASSERT_TRUE(shipped.ok() && structural.ok());
  for (const char* name : {"LeftUpLeg", "LeftFoot", "LeftArm", "LeftHand", "RightLeg"}) {
    int d = motion::findDatasetJoint(motion::h36m22(), name);
    EXPECT_EQ(structural->place[size_t(d)].joint, shipped->place[size_t(d)].joint) << name;
  }
}

// Removes joint `name` from the skeleton and the pose: its children hang from its parent, where
// they were.
void removeJoint(motion::Skeleton& s, motion::SkeletonPose& pose, const std::string& name) {
  int gone = s.find(name);
  ASSERT_GE(gone, 0) << name;
  motion::Skeleton out;
  motion::SkeletonPose kept;
  std::vector<int> index(s.joints.size(), -1);
  for (int j = 0; j < s.jointCount(); ++j) {
    if (j == gone) continue;
    motion::Joint joint = s.joints[size_t(j)];
    if (joint.parent == gone) {
      joint.offset += s.joints[size_t(gone)].offset;
      joint.parent = s.joints[size_t(gone)].parent;
    }
    joint.parent = joint.parent >= 0 ? index[size_t(joint.parent)] : -1;
    index[size_t(j)] = out.jointCount();
    out.joints.push_back(joint);
    kept.position.push_back(pose.position[size_t(j)]);
    kept.rotation.push_back(pose.rotation[size_t(j)]);
  }
  s = out;
  pose = kept;
}

TEST(StructureMap, ASkeletonWithNoNeckAndNoShouldersBindsWithThemSynthesized) {
  motion::Clip clip = loadOrFail(sharedData() + "/bvh/bandai1_walk_normal_001.bvh");
  motion::Skeleton s = clip.skeleton;
  motion::SkeletonPose pose = motion::framePose(clip, 0);
  for (const char* name : {"Neck", "Shoulder_L", "Shoulder_R"}) removeJoint(s, pose, name);
  auto shippedFails = motion::chooseJointMap(shippedMaps(), s, motion::h36m22(), "", "x.bvh");
  EXPECT_FALSE(shippedFails.ok());
  auto h36m = motion::bindByStructure(s, pose, clip.up, motion::h36m22(), "x.bvh");
  ASSERT_TRUE(h36m.ok()) << h36m.error().format();
  EXPECT_EQ(h36m->map.name, "structure-h36m-22");
  EXPECT_NE(motion::synthesizedNames(*h36m).find("Neck"), std::string::npos)
      << motion::synthesizedNames(*h36m);
  for (const char* synthesized : {"Neck", "LeftShoulder", "RightShoulder", "LeftHandThumb_Site"})
    EXPECT_TRUE(h36m->synthesized[size_t(motion::findDatasetJoint(motion::h36m22(), synthesized))])
        << synthesized;
  for (const char* own : {"Hips", "LeftArm", "RightForeArm", "Head", "LeftToeBase"})
    EXPECT_FALSE(h36m->synthesized[size_t(motion::findDatasetJoint(motion::h36m22(), own))]) << own;
  // The synthesized neck lies between the chest and the head.
  glm::dvec3 neck = posedPlace(*h36m, pose, motion::findDatasetJoint(motion::h36m22(), "Neck"));
  EXPECT_GT(neck.y, pose.position[size_t(s.find("Chest"))].y);
  EXPECT_LT(neck.y, pose.position[size_t(s.find("Head"))].y);
  auto cmu = motion::bindByStructure(s, pose, clip.up, motion::cmu25(), "x.bvh");
  ASSERT_TRUE(cmu.ok()) << cmu.error().format();
  EXPECT_TRUE(cmu->synthesized[size_t(motion::findDatasetJoint(motion::cmu25(), "Neck1"))]);
}

TEST(StructureMap, ARenamedClipIsFedToTheModelsThroughTheStructureBinding) {
  auto text = readWholeFile(sharedData() + "/bvh/cmu_131_01_mj_style_start_walk_stop.bvh");
  ASSERT_TRUE(text.ok());
  std::string bvh = *text;
  // Names no shipped map knows, for joints every map needs.
  for (auto [name, other] : {std::pair{"LeftKnee", "ShinTopA"},
                             {"RightKnee", "ShinTopB"},
                             {"Chest2", "Torso3"},
                             {"LeftElbow", "MidArmA"}})
    for (size_t at = bvh.find(name); at != std::string::npos; at = bvh.find(name, at))
      bvh.replace(at, std::string(name).size(), other);
  auto clip = motion::parseBvh("renamed.bvh", bvh);
  ASSERT_TRUE(clip.ok());
  for (const motion::JointSet* set : kSets) {
    auto b = motion::bindClipSkeleton(shippedMaps(), *clip, *set, "");
    ASSERT_TRUE(b.ok()) << b.error().format();
    EXPECT_EQ(b->map.name, "structure-" + set->name);
    auto m = motion::MappedMotion::make(*clip, *b, {});
    ASSERT_TRUE(m.ok()) << m.error().format();
    EXPECT_LT(m->meanUprightDegrees(), 35.0);
    motion::MappedSample s = m->sample(1.0);
    for (const glm::dvec3& p : s.dataset) EXPECT_TRUE(std::isfinite(p.x + p.y + p.z));
  }
}

TEST(StructureMap, ATailIsNoHumanoidAndTheMessageSaysWhatIsMissing) {
  std::string bvh =
      "HIERARCHY\nROOT Base\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n";
  for (int k = 1; k <= 6; ++k)
    bvh += "JOINT Tail" + std::to_string(k) +
           "\n{\n  OFFSET 0 0 -10\n  CHANNELS 3 Zrotation Xrotation Yrotation\n";
  bvh += "End Site\n{\n  OFFSET 0 0 -10\n}\n";
  for (int k = 1; k <= 6; ++k) bvh += "}\n";
  bvh += "}\nMOTION\nFrames: 1\nFrame Time: 0.0333333\n";
  for (int k = 0; k < 21; ++k) bvh += "0 ";
  bvh += "\n";
  auto clip = motion::parseBvh("tail.bvh", bvh);
  ASSERT_TRUE(clip.ok()) << clip.error().format();
  auto b = motion::bindClipSkeleton(shippedMaps(), *clip, motion::h36m22(), "");
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().file, "tail.bvh");
  EXPECT_NE(b.error().what.find("not a humanoid skeleton"), std::string::npos) << b.error().what;
  EXPECT_NE(b.error().what.find("end joint"), std::string::npos) << b.error().what;
  EXPECT_FALSE(b.error().hint.empty());
}

}  // namespace
}  // namespace mocast::testing
