// Joint maps on the real shared BVH clips: every clip maps to h36m-22 and cmu-25 through the map
// written for its skeleton, the mapped bones have human proportions in mm, the model frame is
// upright and facing forward, the way back reproduces the clip's own FK, and a skeleton no map
// covers is refused with the missing joints named.
#include <glm/glm.hpp>

#include "base/file_io.h"
#include "motion/bvh_reader.h"
#include "motion/dataset_skeletons.h"
#include "motion/expmap_reader.h"
#include "motion/joint_map.h"
#include "motion/mapped_motion.h"
#include "motion_test_util.h"

namespace mocast::testing {
namespace {

// The skeleton family of each shared clip, from the table in docs/data.md §7.4.
std::string familyOf(const std::string& file) {
  if (file.find("daz165") != std::string::npos) return "daz";
  if (isBandaiClip(file)) return "bandai";
  if (file.rfind("cmu_102_", 0) == 0) return "asf";
  return "cgspeed";
}

const motion::JointSet* const kSets[] = {&motion::h36m22(), &motion::cmu25()};

glm::dvec3 at(const motion::MappedSample& s, const motion::JointSet& set, const char* name) {
  int j = motion::findDatasetJoint(set, name);
  EXPECT_GE(j, 0) << name;
  return j >= 0 ? s.target[size_t(j)] : glm::dvec3(0.0);
}

TEST(JointMaps, NamesMatchIgnoringCaseAndPunctuation) {
  EXPECT_EQ(motion::normalizeJointName("Left_Up-Leg"), motion::normalizeJointName("leftupleg"));
  EXPECT_EQ(motion::normalizeJointName("toe3-1.l"), "toe31l");
  EXPECT_NE(motion::normalizeJointName("LeftLeg"), motion::normalizeJointName("LeftUpLeg"));
}

TEST(JointMaps, ShippedMapsCoverEverySkeletonForBothSets) {
  for (const std::string family : {"cgspeed", "asf", "bandai", "daz"})
    for (const motion::JointSet* set : kSets) {
      int found = 0;
      for (const motion::JointMap& m : shippedMaps()) found += m.name == family + "-" + set->name;
      EXPECT_EQ(found, 1) << family << " → " << set->name;
    }
}

TEST(JointMaps, EverySharedBvhMapsWithHumanProportions) {
  for (const std::string& path : filesUnder(sharedData() + "/bvh", ".bvh")) {
    auto clip = motion::loadClip(path);
    ASSERT_TRUE(clip.ok()) << clip.error().format();
    for (const motion::JointSet* set : kSets) {
      SCOPED_TRACE(fileName(path) + " → " + set->name);
      auto b = motion::chooseJointMap(shippedMaps(), clip->skeleton, *set, "", path);
      ASSERT_TRUE(b.ok()) << b.error().format();
      EXPECT_EQ(b->map.name, familyOf(fileName(path)) + "-" + set->name) << b->summary();
      EXPECT_EQ(b->covered, b->required);
      motion::MappingOptions o;
      o.scaleBones = false;
      auto m = motion::MappedMotion::make(*clip, *b, o);
      ASSERT_TRUE(m.ok()) << m.error().format();
      int footDown = 0;  // frames with the left foot well below the pelvis
      for (int f : {0, clip->frameCount / 2, clip->frameCount - 1}) {
        motion::MappedSample s = m->sample(f / clip->fps);
        auto len = [&](const char* a, const char* b) {
          return glm::length(at(s, *set, a) - at(s, *set, b));
        };
        double lThigh = len("LeftUpLeg", "LeftLeg"), lShin = len("LeftLeg", "LeftFoot");
        double rThigh = len("RightUpLeg", "RightLeg"), rShin = len("RightLeg", "RightFoot");
        double lUpper = len("LeftArm", "LeftForeArm"), lFore = len("LeftForeArm", "LeftHand");
        EXPECT_GT(lThigh, 0.7 * lShin);
        EXPECT_GT(lShin, 0.7 * lThigh);
        EXPECT_GT(rThigh, 0.7 * rShin);
        EXPECT_NEAR(lThigh / rThigh, 1.0, 0.1);
        EXPECT_GT(lUpper, 0.7 * lFore);
        EXPECT_GT(lFore, 0.5 * lUpper);
        // Millimetres: an adult's thigh is 30-60 cm, whatever unit the file uses (102_01 states
        // none and reads as cm, a 66 cm thigh; hence the margin).
        EXPECT_GT(lThigh, 250.0) << clip->units.reason;
        EXPECT_LT(lThigh, 700.0) << clip->units.reason;
        // The model frame: pelvis at the origin, left +X, head up +Y, toes forward +Z.
        EXPECT_LT(glm::length(s.target[0]), 1e-6);
        EXPECT_GT(at(s, *set, "LeftUpLeg").x - at(s, *set, "RightUpLeg").x, 0.0);
        EXPECT_GT(at(s, *set, "Head").y, 300.0);
        footDown += at(s, *set, "LeftFoot").y < -300.0;
      }
      // Feet down on most of them: a bow or a dance may lift a foot or bend the knees in one.
      EXPECT_GE(footDown, 2);
      // Standing, walking and running figures are upright in the model frame most of the time.
      EXPECT_LT(m->meanUprightDegrees(), 35.0);
    }
  }
}

TEST(JointMaps, FiguresFaceForwardInTheModelFrame) {
  for (const std::string& path : filesUnder(sharedData() + "/bvh", ".bvh")) {
    auto clip = motion::loadClip(path);
    ASSERT_TRUE(clip.ok());
    const motion::JointSet& set = motion::h36m22();
    auto b = motion::chooseJointMap(shippedMaps(), clip->skeleton, set, "", path);
    ASSERT_TRUE(b.ok());
    auto m = motion::MappedMotion::make(*clip, *b, {});
    ASSERT_TRUE(m.ok());
    double forward = 0.0;
    for (int f = 0; f < clip->frameCount; f += 5) {
      motion::MappedSample s = m->sample(f / clip->fps);
      // Toes ahead of the ankles, knees bending forward of the hip-ankle line (a sprinter runs
      // on the toes, so the toes alone point down more than forward).
      for (const char* side : {"Left", "Right"}) {
        std::string s1 = side;
        glm::dvec3 hip = at(s, set, (s1 + "UpLeg").c_str()),
                   knee = at(s, set, (s1 + "Leg").c_str());
        glm::dvec3 ankle = at(s, set, (s1 + "Foot").c_str()),
                   toe = at(s, set, (s1 + "ToeBase").c_str());
        forward += (toe - ankle).z + (knee - 0.5 * (hip + ankle)).z;
      }
    }
    EXPECT_GT(forward, 0.0) << fileName(path) << " upright " << m->meanUprightDegrees();
  }
}

TEST(JointMaps, ScaledBonesHaveTheDatasetLengths) {
  auto clip = motion::loadClip(sharedData() + "/bvh/bandai1_walk_normal_001.bvh");
  ASSERT_TRUE(clip.ok());
  for (const motion::JointSet* set : kSets) {
    auto b = motion::chooseJointMap(shippedMaps(), clip->skeleton, *set, "", clip->path);
    ASSERT_TRUE(b.ok());
    auto m = motion::MappedMotion::make(*clip, *b, {});
    ASSERT_TRUE(m.ok());
    motion::Skeleton ds =
        set->skeleton == motion::Format::Cmu ? motion::cmuSkeleton() : motion::h36mSkeleton();
    motion::MappedSample s = m->sample(1.0);
    for (int j : set->used) {
      int parent = ds.joints[size_t(j)].parent;
      EXPECT_NEAR(glm::length(s.dataset[size_t(j)] - s.dataset[size_t(parent)]),
                  glm::length(ds.joints[size_t(j)].offset), 1e-6)
          << set->name << " " << motion::datasetJointName(*set, j);
    }
  }
}

// What the model sees, taken back through toSource, is the clip's own FK (mm, Y up), every joint.
TEST(JointMaps, TheWayBackReproducesTheClipsFk) {
  for (const std::string& path : filesUnder(sharedData() + "/bvh", ".bvh")) {
    auto clip = motion::loadClip(path);
    ASSERT_TRUE(clip.ok());
    motion::FkOptions fk;
    fk.yUp = true;
    motion::Positions truth = motion::forwardKinematics(*clip, fk);
    for (const motion::JointSet* set : kSets)
      for (bool scale : {true, false}) {
        auto b = motion::chooseJointMap(shippedMaps(), clip->skeleton, *set, "", path);
        ASSERT_TRUE(b.ok());
        motion::MappingOptions o;
        o.scaleBones = scale;
        auto m = motion::MappedMotion::make(*clip, *b, o);
        ASSERT_TRUE(m.ok());
        int f = clip->frameCount / 3;
        motion::MappedSample s = m->sample(f / clip->fps);
        std::vector<float> dataset, back(size_t(truth.joints) * 3);
        for (const glm::dvec3& p : s.dataset)
          dataset.insert(dataset.end(), {float(p.x), float(p.y), float(p.z)});
        m->toSource(dataset.data(), s, s, back.data());
        double worst = 0.0;
        for (int k = 0; k < truth.joints; ++k)
          for (int a = 0; a < 3; ++a)
            worst = std::max(worst, double(std::fabs(back[size_t(3 * k + a)] - truth.at(f, k)[a])));
        EXPECT_LT(worst, 0.05) << fileName(path) << " " << set->name << " scale " << scale;
      }
  }
}

TEST(JointMaps, UncoveredSkeletonNamesTheMissingJoints) {
  auto text = readWholeFile(sharedData() + "/bvh/cmu_01_01_playground_forward_jumps.bvh");
  ASSERT_TRUE(text.ok());
  // Rename the left knee to a name no map knows.
  std::string renamed = *text;
  size_t at = renamed.find("JOINT LeftLeg");
  ASSERT_NE(at, std::string::npos);
  renamed.replace(at, 13, "JOINT LeftShinBone");
  auto clip = motion::parseBvh("renamed.bvh", renamed);
  ASSERT_TRUE(clip.ok());
  for (const motion::JointSet* set : kSets) {
    auto b = motion::chooseJointMap(shippedMaps(), clip->skeleton, *set, "", "renamed.bvh");
    ASSERT_FALSE(b.ok());
    EXPECT_NE(b.error().what.find("missing LeftLeg"), std::string::npos) << b.error().what;
    EXPECT_NE(b.error().what.find("cgspeed-" + set->name), std::string::npos) << b.error().what;
    EXPECT_FALSE(b.error().hint.empty());
  }
  // Forcing a map of another skeleton reports what it misses instead of guessing.
  auto bandai = motion::chooseJointMap(shippedMaps(), clip->skeleton, motion::h36m22(),
                                       "bandai-h36m-22", "renamed.bvh");
  ASSERT_FALSE(bandai.ok());
  EXPECT_NE(bandai.error().what.find("bandai-h36m-22"), std::string::npos) << bandai.error().what;
  EXPECT_NE(bandai.error().what.find("missing"), std::string::npos) << bandai.error().what;
}

// The design places the dataset's constant joints at their rest positions: check on real data
// that LTD's zero-root FK keeps them exactly there.
TEST(JointMaps, ConstantDatasetJointsSitAtRest) {
  for (auto [path, set] :
       {std::pair{sharedData() + "/cmu/train/walking/walking_1.txt", &motion::cmu25()},
        std::pair{sharedData() + "/h36m/S1/walking_1.txt", &motion::h36m22()}}) {
    auto clip = motion::loadClip(path);
    ASSERT_TRUE(clip.ok()) << clip.error().format();
    motion::FkOptions fk;
    fk.zeroRoot = true;
    motion::Positions p = motion::forwardKinematics(*clip, fk);
    const motion::Skeleton& ds = motion::datasetSkeleton(*set);
    std::vector<glm::dvec3> rest(size_t(ds.jointCount()));
    for (int j = 0; j < ds.jointCount(); ++j)
      rest[size_t(j)] =
          (ds.joints[size_t(j)].parent < 0 ? glm::dvec3(0.0)
                                           : rest[size_t(ds.joints[size_t(j)].parent)]) +
          ds.joints[size_t(j)].offset;
    for (int j = 0; j < ds.jointCount(); ++j) {
      if (!set->isConstant(j)) continue;
      double worst = 0.0;
      for (int f = 0; f < p.frames; f += 7)
        worst = std::max(
            worst,
            glm::length(glm::dvec3(p.at(f, j)[0], p.at(f, j)[1], p.at(f, j)[2]) - rest[size_t(j)]));
      EXPECT_LT(worst, 0.01) << path << " joint " << j;
    }
  }
}

}  // namespace
}  // namespace mocast::testing
