// "mirror" training (docs/models.md §4.1): the partners that node_mirror.h finds by name sit
// mirrored across the lateral axis in LearnTrajDep's rest skeletons, and a mirrored real CMU or
// H3.6M file keeps every bone at the length the skeleton gives it, which fails when a joint is
// paired with the wrong one. The training pool doubles; validation does not change. A set with no
// partners, or with one side only, is refused with a hint.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "model/train_config.h"
#include "model/training_data.h"
#include "model_test_util.h"
#include "motion/humanoid.h"
#include "motion/joint_map.h"
#include "motion/node_mirror.h"

namespace mocast::model {
namespace {

using namespace mocast::testing;

// Used joints with a partner: LearnTrajDep's lists (docs/models.md §5) less the spine and head.
// H3.6M's sides are equal to 0.01 mm but for the wrist ends (offsets of 100 and 137.5 mm);
// CMU's left and right offsets differ by a few per cent.
struct SetCase {
  const motion::JointSet& set;
  int pairedJoints;
  double restToleranceMm;
  double wristEndToleranceMm;
};

TEST(Mirror, PartnersSitMirroredAtRestInBothShippedSkeletons) {
  for (const SetCase& c :
       {SetCase{motion::h36m22(), 18, 0.01, 37.6}, SetCase{motion::cmu25(), 20, 25, 25}}) {
    auto mirror = motion::nodeMirror(c.set);
    ASSERT_TRUE(mirror.ok()) << mirror.error().format();
    EXPECT_EQ(mirror->lateralAxis, 0) << c.set.name;
    EXPECT_EQ(mirror->pairs, c.pairedJoints) << c.set.name;
    const auto rest = motion::restPositions(motion::datasetSkeleton(c.set));
    const std::vector<int> partner = motion::jointPartners(c.set);
    for (int j : c.set.used) {
      glm::dvec3 mirrored = rest[size_t(j)];
      mirrored.x = -mirrored.x;
      const bool wristEnd =
          motion::datasetJointName(c.set, j).find("Wrist_End") != std::string::npos;
      EXPECT_LT(glm::length(mirrored - rest[size_t(partner[size_t(j)])]),
                wristEnd ? c.wristEndToleranceMm : c.restToleranceMm)
          << c.set.name << " " << motion::datasetJointName(c.set, j);
    }
  }
}

TEST(Mirror, TheTorchTrainerHasTheSamePartnersTypedInByIndex) {
  // python/mocast_torch/joint_sets.py lists the partners by index from LearnTrajDep's parents.
  for (auto [dataset, set] : {std::pair{"cmu", &motion::cmu25()}, {"h36m", &motion::h36m22()}}) {
    ProcessResult r = runProcess(std::string(kPython) +
                                     " -c 'import json; from mocast_torch import joint_sets; "
                                     "print(json.dumps(joint_sets.mirror_nodes(\"" +
                                     dataset + "\")))'",
                                 sourceDir() + "/python");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out).get<std::vector<int>>(),
              motion::nodeMirror(*set)->sourceNode)
        << dataset;
  }
}

// A collection's own joints (motion/own_joints.h) that mirroring cannot pair.
motion::JointSet ownSet(const std::vector<std::string>& names, std::vector<int> used) {
  auto skeleton = std::make_shared<motion::Skeleton>();
  for (size_t j = 0; j < names.size(); ++j)
    skeleton->addJoint(names[j], j == 0 ? -1 : 0, glm::dvec3(j % 2 ? 100.0 : -100.0, 0, 0), {});
  motion::JointSet set;
  set.name = motion::kCollectionJointSet;
  set.skeleton = motion::Format::Bvh;
  set.skeletonJoints = int(names.size());
  set.used = std::move(used);
  set.own = skeleton;
  return set;
}

TEST(Mirror, ASetItCannotPairIsRefusedWithAHint) {
  auto unnamed = motion::nodeMirror(ownSet({"j0", "j1", "j2"}, {1, 2}));
  ASSERT_FALSE(unnamed.ok());
  EXPECT_NE(unnamed.error().what.find("no joint"), std::string::npos) << unnamed.error().what;
  EXPECT_NE(unnamed.error().hint.find("\"mirror\""), std::string::npos);
  auto oneSided = motion::nodeMirror(ownSet({"Hips", "LeftArm", "RightArm"}, {1}));
  ASSERT_FALSE(oneSided.ok());
  EXPECT_NE(oneSided.error().what.find("RightArm"), std::string::npos) << oneSided.error().what;
  auto paired = motion::nodeMirror(ownSet({"Hips", "Arm_L", "Arm_R"}, {1, 2}));
  ASSERT_TRUE(paired.ok()) << paired.error().format();
  EXPECT_EQ(paired->sourceNode, (std::vector<int>{1, 0}));
  EXPECT_EQ(paired->lateralAxis, 0);
}

// Every bone between two used joints, as node pairs (child, parent).
std::vector<std::pair<int, int>> usedBones(const motion::JointSet& set) {
  const motion::Skeleton& s = motion::datasetSkeleton(set);
  std::vector<std::pair<int, int>> bones;
  for (size_t k = 0; k < set.used.size(); ++k) {
    const int parent = s.joints[size_t(set.used[k])].parent;
    for (size_t q = 0; q < set.used.size(); ++q)
      if (set.used[q] == parent) bones.push_back({int(k), int(q)});
  }
  return bones;
}

double boneLength(const NodeSequence& s, int frame, std::pair<int, int> bone, int n) {  // mm
  const float* f = &s.nodes[size_t(frame) * n];
  return std::sqrt(std::pow(f[3 * bone.first] - f[3 * bone.second], 2) +
                   std::pow(f[3 * bone.first + 1] - f[3 * bone.second + 1], 2) +
                   std::pow(f[3 * bone.first + 2] - f[3 * bone.second + 2], 2));
}

TrainData load(const std::string& dataset, bool mirror, const motion::JointSet& set) {
  nlohmann::json j = {{"name", "mirror-test"},
                      {"arch", "ltd"},
                      {"dataset", dataset},
                      {"data_dir", sharedData() + "/" + dataset},
                      {"mirror", mirror}};
  if (dataset == "cmu") {
    j["preset"] = "cmu-3d-10-25";
  } else {
    j["preset"] = "h36m-3d-10-10";
    j["train_subjects"] = {5};  // one subject is enough here
    j["validation_subjects"] = nlohmann::json::array();
  }
  auto config = trainConfigFromJson(j, "mirror-test.json", ".");
  EXPECT_TRUE(config.ok()) << config.error().format();
  auto data = loadTrainData(*config, {}, set);
  EXPECT_TRUE(data.ok()) << data.error().format();
  return std::move(*data);
}

TEST(Mirror, MirroredRealFilesKeepEveryBoneAtItsLengthAndDoubleThePool) {
  for (auto [dataset, set] : {std::pair{"cmu", &motion::cmu25()}, {"h36m", &motion::h36m22()}}) {
    const TrainData plain = load(dataset, false, *set), mirrored = load(dataset, true, *set);
    EXPECT_EQ(mirrored.train.size(), 2 * plain.train.size()) << dataset;
    EXPECT_EQ(mirrored.validation.size(), plain.validation.size()) << dataset;
    ASSERT_EQ(mirrored.sequences.size(), plain.sequences.size() + size_t(plain.trainFiles));
    const motion::Skeleton& skeleton = motion::datasetSkeleton(*set);
    const int n = set->nodeCount();
    const auto bones = usedBones(*set);
    ASSERT_GT(bones.size(), 10u);
    // FK keeps every bone at its rest length, so a mirrored bone must be as long as a bone of
    // the skeleton in every frame: the partner bone, whose rest length is its child's offset. A
    // joint paired with the wrong one makes a "bone" whose length changes as the body moves.
    const auto node = motion::nodeMirror(*set)->sourceNode;
    for (int i = 0; i < plain.trainFiles; i += 5) {
      const NodeSequence& flipped = mirrored.sequences[plain.sequences.size() + size_t(i)];
      ASSERT_EQ(flipped.frames, plain.sequences[size_t(i)].frames);
      for (auto [child, parent] : bones) {
        const motion::Joint& partner =
            skeleton.joints[size_t(set->used[size_t(node[size_t(child)])])];
        ASSERT_EQ(partner.parent, set->used[size_t(node[size_t(parent)])])
            << dataset << " " << partner.name;
        const double rest = glm::length(partner.offset);
        for (int f = 0; f < flipped.frames; f += 25)
          EXPECT_NEAR(boneLength(flipped, f, {child, parent}, n), rest, 0.05)
              << dataset << " file " << i << " frame " << f << " " << partner.name;
      }
    }
  }
}

}  // namespace
}  // namespace mocast::model
