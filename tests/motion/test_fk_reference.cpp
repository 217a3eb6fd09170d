// motion::forwardKinematics against an independent reference: tests/reference/fk_h36m.py, a numpy
// re-implementation of LearnTrajDep's fkl_torch (docs/data.md §5) run with Debian's python3.
// With the root zeroed and every second frame taken, the two must agree to 1e-3 mm.
#include <nlohmann/json.hpp>

#include "motion_test_util.h"

namespace mocast::testing {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

nlohmann::json reference(const std::string& file, const std::string& dataset,
                         const std::string& frames) {
  std::string cmd = std::string(kPython) + " " + sourceDir() + "/tests/reference/fk_h36m.py '" +
                    file + "' --dataset " + dataset + " " +
                    (frames == "all" ? "--all" : "--frames " + frames);
  CommandOutput r = runCommand(cmd);
  EXPECT_EQ(r.status, 0) << cmd;
  if (r.status != 0) return nullptr;
  return nlohmann::json::parse(r.out);
}

// Compares the library's 25 Hz zero-root positions with the reference's; returns the worst gap.
double compareWithReference(const std::string& file, const std::string& dataset,
                            const std::string& frames) {
  nlohmann::json ref = reference(file, dataset, frames);
  if (ref.is_null()) return 1e9;
  motion::Clip clip = loadOrFail(file);
  motion::FkOptions o;
  o.zeroRoot = true;
  o.datasetRate = true;
  motion::Positions p = motion::forwardKinematics(clip, o);
  EXPECT_EQ(p.fps, 25.0);
  EXPECT_EQ(p.frames, ref["frame_count_25hz"].get<int>()) << "frames at 25 Hz";
  double worst = 0;
  const auto& frameList = ref["frames"];
  const auto& positions = ref["positions_mm"];
  for (size_t k = 0; k < frameList.size(); ++k) {
    int f = frameList[k].get<int>();
    EXPECT_LT(f, p.frames);
    if (f >= p.frames) break;
    EXPECT_EQ(p.frameIndex[f], f);
    EXPECT_EQ(positions[k].size(), size_t(p.joints));
    for (int j = 0; j < p.joints; ++j)
      for (int a = 0; a < 3; ++a)
        worst =
            std::max(worst, std::fabs(double(p.at(f, j)[a]) - positions[k][j][a].get<double>()));
  }
  return worst;
}

TEST(FkReference, H36mEveryFrameOfOneClip) {
  EXPECT_LT(compareWithReference(sharedData() + "/h36m/S5/walking_1.txt", "h36m", "all"), 1e-3);
}

TEST(FkReference, H36mSomeFramesOfOtherClips) {
  for (const char* name : {"S5/sitting_1", "S5/greeting_1", "S1/directions_1", "S1/walkingdog_2"})
    EXPECT_LT(
        compareWithReference(sharedData() + "/h36m/" + name + ".txt", "h36m", "0,1,7,300,600"),
        1e-3)
        << name;
}

TEST(FkReference, CmuEveryFrameOfOneClip) {
  EXPECT_LT(compareWithReference(sharedData() + "/cmu/test/walking/walking_1.txt", "cmu", "all"),
            1e-3);
}

TEST(FkReference, CmuSomeFramesOfOtherClips) {
  // basketball_3 has 199 frames at 25 Hz.
  for (const char* name : {"test/jumping/jumping_1", "train/basketball/basketball_3"})
    EXPECT_LT(compareWithReference(sharedData() + "/cmu/" + name + ".txt", "cmu", "0,5,99,198"),
              1e-3)
        << name;
}

TEST(FkReference, ReferenceAgreesWithTheModelsMdQuirk) {
  // docs/data.md §5: joints whose parent is the root stay at their offset, and the root itself at
  // the origin, whatever columns 0-5 held. Joint 1 (RightUpLeg) offset (−132.948591, 0, 0).
  nlohmann::json ref = reference(sharedData() + "/h36m/S5/eating_1.txt", "h36m", "0,500");
  ASSERT_FALSE(ref.is_null());
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(ref["positions_mm"][k][0], nlohmann::json({0.0, 0.0, 0.0}));
    EXPECT_EQ(ref["positions_mm"][k][1], nlohmann::json({-132.948591, 0.0, 0.0}));
  }
}

}  // namespace
}  // namespace mocast::testing
