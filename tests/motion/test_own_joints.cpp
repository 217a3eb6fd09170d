// A BVH collection's own joints as a model joint set, on the real Bandai-Namco clips: the set is
// the pelvis's subtree in mm with its non-zero bones predicted, every Bandai clip binds to it by
// name and is seen with its root's translation and rotation removed, and a clip of another
// skeleton (cgspeed CMU) or another tree is refused with the joints named.
#include <glm/glm.hpp>

#include "motion/fk.h"
#include "motion/load.h"
#include "motion/mapped_motion.h"
#include "motion/own_joints.h"
#include "motion_test_util.h"

namespace mocast::testing {
namespace {

std::string bandai(const std::string& name) {
  return sharedData() + "/bvh/bandai1_" + name + "_001.bvh";
}

motion::Clip load(const std::string& path) {
  auto clip = motion::loadClip(path);
  EXPECT_TRUE(clip.ok()) << (clip.ok() ? "" : clip.error().format());
  return clip.ok() ? std::move(*clip) : motion::Clip{};
}

motion::JointSet bandaiSet() {
  auto set = motion::ownJointSet(load(bandai("walk_normal")));
  EXPECT_TRUE(set.ok()) << (set.ok() ? "" : set.error().format());
  return set.ok() ? *set : motion::JointSet{};
}

int jointOf(const motion::JointSet& set, const std::string& name) {
  int j = set.own ? set.own->find(name) : -1;
  EXPECT_GE(j, 0) << name;
  return std::max(j, 0);
}

TEST(OwnJoints, BandaiSetIsThePelvisSubtreeWithItsBonesPredicted) {
  motion::Clip clip = load(bandai("walk_normal"));
  EXPECT_EQ(clip.skeleton.joints[size_t(motion::pelvisJoint(clip.skeleton))].name, "Hips");
  motion::JointSet set = bandaiSet();
  ASSERT_TRUE(set.own);
  EXPECT_EQ(set.name, "collection");
  // 27 file joints (22 with channels + 5 End Sites) less the static floor root joint_Root.
  EXPECT_EQ(set.skeletonJoints, 26);
  EXPECT_EQ(set.own->joints.front().name, "Hips");
  EXPECT_EQ(set.own->find("joint_Root"), -1);
  // Every joint with a bone: spine 4, each arm 4, each leg 4 (the End Sites have zero offsets).
  EXPECT_EQ(set.used.size(), 20u);
  EXPECT_EQ(set.nodeCount(), 60);
  EXPECT_FALSE(set.isUsed(0));
  EXPECT_EQ(set.twins.size(), 5u);
  for (auto [ignored, twin] : set.twins)
    EXPECT_EQ(set.own->joints[size_t(ignored)].name, set.own->joints[size_t(twin)].name + "_End");
  // Offsets in mm (the file is in cm): thigh and shin about 0.4 m.
  EXPECT_EQ(clip.units.units, motion::Units::Centimetre);
  for (const char* bone : {"LowerLeg_L", "Foot_L", "LowerLeg_R", "Foot_R"}) {
    double mm = glm::length(set.own->joints[size_t(jointOf(set, bone))].offset);
    EXPECT_GT(mm, 300.0) << bone;
    EXPECT_LT(mm, 500.0) << bone;
  }
}

TEST(OwnJoints, EveryBandaiClipBindsByNameWithItsRootRemoved) {
  const motion::JointSet set = bandaiSet();
  ASSERT_TRUE(set.own);
  const int spine = jointOf(set, "Spine"), hipL = jointOf(set, "UpperLeg_L");
  for (const std::string& path : filesUnder(sharedData() + "/bvh", ".bvh")) {
    if (!isBandaiClip(path)) continue;
    SCOPED_TRACE(path);
    motion::Clip clip = load(path);
    auto b = motion::bindOwnJoints(set, clip.skeleton, path);
    ASSERT_TRUE(b.ok()) << b.error().format();
    EXPECT_TRUE(b->complete());
    EXPECT_EQ(b->covered, b->required);
    EXPECT_EQ(b->unmapped, std::vector<std::string>{"joint_Root"});
    motion::MappingOptions own;
    own.scaleBones = false;
    auto m = motion::MappedMotion::make(clip, *b, own);
    ASSERT_TRUE(m.ok()) << m.error().format();
    EXPECT_DOUBLE_EQ(m->modelFps(), 25.0);
    EXPECT_EQ(m->scoredJoints().size(), 20u);
    motion::FkOptions fk;
    motion::Positions world = motion::forwardKinematics(clip, fk);
    const int hips = clip.skeleton.find("Hips");
    for (int f : {0, clip.frameCount / 2, clip.frameCount - 1}) {
      motion::MappedSample s = m->sample(f / clip.fps);
      // Root at the origin, and the joints the pelvis carries rigidly at their rest offsets at
      // every frame: the pelvis's translation and rotation are gone.
      EXPECT_LT(glm::length(s.dataset[0]), 1e-6);
      for (int j : {spine, hipL})
        EXPECT_LT(glm::length(s.dataset[size_t(j)] - set.own->joints[size_t(j)].offset), 1e-3)
            << set.own->joints[size_t(j)].name << " at frame " << f;
      // Distances from the root are the clip's own FK distances, in mm.
      for (int j = 1; j < set.skeletonJoints; ++j) {
        int k = clip.skeleton.find(set.own->joints[size_t(j)].name);
        glm::dvec3 d(world.at(f, k)[0] - world.at(f, hips)[0],
                     world.at(f, k)[1] - world.at(f, hips)[1],
                     world.at(f, k)[2] - world.at(f, hips)[2]);
        EXPECT_NEAR(glm::length(s.dataset[size_t(j)]), glm::length(d), 0.05)
            << set.own->joints[size_t(j)].name << " at frame " << f;
      }
    }
  }
}

TEST(OwnJoints, AnotherSkeletonIsRefusedWithTheMissingJointsNamed) {
  const motion::JointSet set = bandaiSet();
  const std::string cgspeed = sharedData() + "/bvh/cmu_01_01_playground_forward_jumps.bvh";
  motion::Clip clip = load(cgspeed);
  auto b = motion::bindOwnJoints(set, clip.skeleton, cgspeed);
  ASSERT_FALSE(b.ok());
  const std::string what = b.error().what;
  EXPECT_NE(what.find("lacks"), std::string::npos) << what;
  for (const char* joint : {"Chest", "Shoulder_L", "UpperLeg_R", "Toes_L"})
    EXPECT_NE(what.find(joint), std::string::npos) << joint << " not named in: " << what;
  EXPECT_EQ(what.find("Hips,"), std::string::npos) << "Hips is in both skeletons: " << what;
  EXPECT_FALSE(b.error().hint.empty());
}

TEST(OwnJoints, TheSameNamesInAnotherTreeAreRefused) {
  const motion::JointSet set = bandaiSet();
  motion::Clip clip = load(bandai("kick_normal"));
  // Hang the left hand from the chest: every name is there, the tree is not the model's.
  clip.skeleton.joints[size_t(clip.skeleton.find("Hand_L"))].parent = clip.skeleton.find("Chest");
  auto b = motion::bindOwnJoints(set, clip.skeleton, clip.path);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().what.find("Hand_L does not hang below LowerArm_L"), std::string::npos)
      << b.error().what;
}

}  // namespace
}  // namespace mocast::testing
