// Checkpoint metadata (checkpoint_meta.h): meta.json round trip (a BVH collection's own joint set
// included), and every broken meta.json or a missing folder gives an error that names meta.json
// and says what to do, both through the C++ API and through `mocast eval --checkpoint` (exit
// status 2, `FILE:LINE:COL: error:` + `hint:`, no crash, nothing written).
#include <filesystem>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "model/checkpoint_meta.h"
#include "model/predictor.h"
#include "model_test_util.h"
#include "motion/load.h"
#include "motion/own_joints.h"

namespace mocast::model {
namespace {

namespace fs = std::filesystem;
using testing::expectCliError;
using testing::mocastBinary;
using testing::runProcess;
using testing::scratchDir;
using testing::sharedData;
using testing::shellQuote;
using testing::writeText;

CheckpointMeta cmuMeta(Arch arch) {
  CheckpointMeta m;
  m.spec.arch = arch;
  EXPECT_TRUE(applyPreset("cmu-3d-10-25", m.spec, &m.dataset));
  m.name = std::string(archName(arch)) + "-cmu-3d-10-25";
  m.skeleton = "cmu";
  m.skeletonJoints = 38;
  m.parameters = parameterCount(m.spec);
  return m;
}

TEST(CheckpointMeta, RoundTripKeepsTheSpec) {
  for (Arch arch : {Arch::Ltd, Arch::Dense}) {
    CheckpointMeta m = cmuMeta(arch);
    m.spec.growth = 64;
    m.spec.firstLayer = DenseFirstLayer::Keep;
    m.spec.leakySlope = 0.2;
    m.spec.padding = ObservedPadding::ConstantVelocity;
    m.frameStep = 5;
    auto back = metaFromJson(metaToJson(m), "meta.json");
    ASSERT_TRUE(back.ok()) << back.error().format();
    EXPECT_EQ(back->spec.arch, arch);
    EXPECT_EQ(back->spec.nodeCount, 75);
    EXPECT_EQ(back->spec.dctN, 30);
    EXPECT_EQ(back->spec.outputN, 25);
    EXPECT_EQ(back->spec.jointSet, "cmu-25");
    EXPECT_EQ(back->skeletonJoints, 38);
    EXPECT_EQ(back->parameters, m.parameters);
    EXPECT_EQ(back->spec.padding, ObservedPadding::ConstantVelocity);
    EXPECT_EQ(back->frameStep, 5);
    EXPECT_DOUBLE_EQ(infoFromMeta(*back, "dir").framesHz(), 24.0);
    if (arch == Arch::Dense) {
      EXPECT_EQ(back->spec.growth, 64);
      EXPECT_EQ(back->spec.firstLayer, DenseFirstLayer::Keep);
      EXPECT_DOUBLE_EQ(back->spec.leakySlope, 0.2);
    }
  }
}

// siMLPe (docs/models.md §12): its step, its source record, and the shape checks that follow
// from its window.
TEST(CheckpointMeta, SimlpeKeepsItsStepAndSourceAndChecksItsShape) {
  CheckpointMeta m;
  m.spec.arch = Arch::Simlpe;
  ASSERT_TRUE(applyPreset("h36m-3d-50-25", m.spec, &m.dataset));
  applyArchDefaults(m.spec);
  m.name = "simlpe-h36m-3d-50-25";
  m.source = {{"repository", "dulucas/siMLPe"}, {"sha256", "ab"}};
  nlohmann::json j = metaToJson(m);
  EXPECT_EQ(j["arch"], "simlpe");
  EXPECT_EQ(j["hyper"]["step_n"], 10);
  auto back = metaFromJson(j, "meta.json");
  ASSERT_TRUE(back.ok()) << back.error().format();
  EXPECT_EQ(back->spec.arch, Arch::Simlpe);
  EXPECT_EQ(back->spec.stepN, 10);
  EXPECT_EQ(back->spec.inputN, 50);
  EXPECT_EQ(back->source, m.source);
  EXPECT_FALSE(metaToJson(cmuMeta(Arch::Ltd)).contains("source"));
  const std::pair<const char*, nlohmann::json> broken[] = {
      {"hyper.hidden", {{"hyper", {{"hidden", 64}}}}},
      {"dct_n", {{"dct_n", 30}}},
      {"hyper.step_n", {{"hyper", {{"step_n", 51}}}}},
  };
  for (const auto& [key, patch] : broken) {
    SCOPED_TRACE(key);
    nlohmann::json bad = j;
    bad.merge_patch(patch);
    auto r = metaFromJson(bad, "meta.json");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().what.find(std::string("'") + key + "'"), std::string::npos)
        << r.error().what;
  }
}

// A model of the Bandai clips' own joints (joint_set "collection").
CheckpointMeta ownMeta() {
  CheckpointMeta m;
  EXPECT_TRUE(applyPreset("h36m-3d-10-10", m.spec));
  auto clip = motion::loadClip(sharedData() + "/bvh/bandai1_walk_normal_001.bvh");
  EXPECT_TRUE(clip.ok()) << (clip.ok() ? "" : clip.error().format());
  if (!clip) return m;
  auto set = motion::ownJointSet(*clip);
  EXPECT_TRUE(set.ok()) << (set.ok() ? "" : set.error().format());
  if (!set) return m;
  m.name = "ltd-bandai-own";
  m.spec.jointSet = "collection";
  m.spec.nodeCount = set->nodeCount();
  m.jointSet = *set;
  m.dataset = m.skeleton = "bvh";
  m.skeletonJoints = set->skeletonJoints;
  return m;
}

TEST(CheckpointMeta, OwnJointSetIsWrittenInFullAndReadBack) {
  CheckpointMeta m = ownMeta();
  ASSERT_TRUE(m.jointSet.own);
  nlohmann::json j = metaToJson(m);
  EXPECT_EQ(j["joint_set"], "collection");
  EXPECT_EQ(j["joints"]["root"], "Hips");
  EXPECT_EQ(j["joints"]["names"].size(), 26u);
  EXPECT_EQ(j["joints"]["used"].size(), 20u);
  EXPECT_EQ(j["skeleton"]["format"], "bvh");
  auto back = metaFromJson(nlohmann::json::parse(j.dump()), "meta.json");
  ASSERT_TRUE(back.ok()) << back.error().format();
  const motion::JointSet& set = back->jointSet;
  ASSERT_TRUE(set.own);
  EXPECT_TRUE(motion::sameJointSet(set, m.jointSet));
  EXPECT_EQ(set.twins, m.jointSet.twins);
  EXPECT_EQ(back->spec.nodeCount, 60);
  EXPECT_EQ(back->skeletonJoints, 26);
  EXPECT_EQ(back->skeleton, "bvh");
  for (int k = 0; k < set.skeletonJoints; ++k)
    EXPECT_LT(
        glm::length(set.own->joints[size_t(k)].offset - m.jointSet.own->joints[size_t(k)].offset),
        1e-3);
  // A shipped set's name is enough: no joints block.
  EXPECT_FALSE(metaToJson(cmuMeta(Arch::Ltd)).contains("joints"));
}

TEST(CheckpointMeta, EveryBrokenPartOfAnOwnJointSetIsNamed) {
  const struct {
    const char* name;
    void (*mutate)(nlohmann::json&);
    const char* what;
  } bad[] = {
      {"no-joints", [](nlohmann::json& j) { j.erase("joints"); }, "'joints' is missing"},
      {"parent-after", [](nlohmann::json& j) { j["joints"]["parents"][3] = 7; },
       "'joints.parents' entry 3"},
      {"unknown-used", [](nlohmann::json& j) { j["joints"]["used"][0] = "Tail"; },
       "'joints.used' names 'Tail'"},
      {"short-offsets", [](nlohmann::json& j) { j["joints"]["offsets_mm"].erase(0); },
       "one entry per name"},
      {"repeated-name", [](nlohmann::json& j) { j["joints"]["names"][2] = "Hips"; },
       "repeated name ('Hips')"},
      {"node-n", [](nlohmann::json& j) { j["node_n"] = 66; }, "'node_n' is 66"},
  };
  for (const auto& b : bad) {
    nlohmann::json j = metaToJson(ownMeta());
    b.mutate(j);
    auto m = metaFromJson(j, "ckpt/meta.json");
    ASSERT_FALSE(m.ok()) << b.name;
    EXPECT_EQ(m.error().file, "ckpt/meta.json") << b.name;
    EXPECT_NE(m.error().what.find(b.what), std::string::npos) << b.name << ": " << m.error().what;
    EXPECT_FALSE(m.error().hint.empty()) << b.name;
  }
}

struct BadMeta {
  const char* name;
  void (*mutate)(nlohmann::json&);
  const char* what;  // expected in the error line
};

const BadMeta kBadMetas[] = {
    {"bad-magic", [](nlohmann::json& j) { j["magic"] = "pytorch-checkpoint"; }, "'magic'"},
    {"missing-field", [](nlohmann::json& j) { j.erase("dct_n"); }, "'dct_n' is missing"},
    {"wrong-node-n", [](nlohmann::json& j) { j["node_n"] = 66; }, "'node_n' is 66"},
    {"unknown-joint-set", [](nlohmann::json& j) { j["joint_set"] = "cmu-31"; },
     "'joint_set' is 'cmu-31'"},
    {"wrong-type", [](nlohmann::json& j) { j["input_n"] = "ten"; }, "'input_n' must be an integer"},
    {"newer-version", [](nlohmann::json& j) { j["format_version"] = 99; }, "format_version 99"},
    {"zero-frame-step", [](nlohmann::json& j) { j["frame_step"] = 0; }, "'frame_step' must be"},
    {"fractional-frame-step", [](nlohmann::json& j) { j["frame_step"] = 2.5; },
     "'frame_step' must be"},
};

TEST(CheckpointMeta, EveryBrokenFieldIsNamedWithAHint) {
  for (const BadMeta& bad : kBadMetas) {
    nlohmann::json j = metaToJson(cmuMeta(Arch::Ltd));
    bad.mutate(j);
    auto m = metaFromJson(j, "ckpt/meta.json");
    ASSERT_FALSE(m.ok()) << bad.name;
    EXPECT_EQ(m.error().file, "ckpt/meta.json") << bad.name;
    EXPECT_NE(m.error().what.find(bad.what), std::string::npos)
        << bad.name << ": " << m.error().what;
    EXPECT_FALSE(m.error().hint.empty()) << bad.name;
  }
}

TEST(CheckpointMeta, MissingFolderAndInvalidJson) {
  std::string dir = scratchDir("meta-missing");
  auto missing = readMeta(dir + "/no-such-checkpoint");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().what.find("checkpoint folder not found"), std::string::npos);
  EXPECT_FALSE(missing.error().hint.empty());
  fs::create_directories(dir + "/broken");
  writeText(dir + "/broken/meta.json", "{\"magic\": \"mocast-checkpoint\", ");
  auto broken = readMeta(dir + "/broken");
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.error().file.find("meta.json"), std::string::npos);
  EXPECT_NE(broken.error().what.find("not valid JSON"), std::string::npos);
}

// Snapshot of every file under `dir` (to check that a failing command wrote nothing).
std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(CheckpointMeta, EvalCommandReportsBrokenMetaCleanly) {
#ifndef MOCAST_TEST_WITH_PLUGIN
  GTEST_SKIP() << "built without LibTorch: mocast eval --checkpoint needs the model plugin";
#endif
  std::string root = scratchDir("meta-cli");
  for (const BadMeta& bad : kBadMetas) {
    std::string dir = root + "/" + bad.name;
    fs::create_directories(dir);
    nlohmann::json j = metaToJson(cmuMeta(Arch::Ltd));
    bad.mutate(j);
    writeText(dir + "/meta.json", j.dump(2));
    writeText(dir + "/weights.pt", "not reached");
  }
  std::vector<std::string> before = listing(root);
  const std::string eval = shellQuote(mocastBinary()) + " eval --data " +
                           shellQuote(sharedData() + "/cmu") + " --checkpoint ";
  for (const BadMeta& bad : kBadMetas) {
    SCOPED_TRACE(bad.name);
    expectCliError(runProcess(eval + shellQuote(root + "/" + bad.name)),
                   std::string(bad.name) + "/meta.json", bad.what);
  }
  SCOPED_TRACE("missing folder");
  expectCliError(runProcess(eval + shellQuote(root + "/absent")), "absent",
                 "checkpoint folder not found");
  EXPECT_EQ(listing(root), before);
}

}  // namespace
}  // namespace mocast::model
