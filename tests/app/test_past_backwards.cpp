// The past played backwards (session/past_backwards.h, docs/viewer.md §3.10): which of the real
// Bandai clips stand in place over their first half (their content, named in the file name, is the
// reference: bows and waves stand, but for a brisk one that steps, and walks, runs and dashes
// travel; some styles of pointing the way take a step, so guides are not asserted), the backwards
// past's reading options, and the pooling of two pasts' scores against hand-computed means.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "motion/fk.h"
#include "motion/load.h"
#include "session/past_backwards.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

bool contentIs(const std::string& file, const std::string& content) {
  return file.rfind("dataset-1_" + content + "_", 0) == 0;
}

TEST(PastBackwards, BowsAndWavesStayInPlaceAndWalksAndRunsDoNot) {
  int standing = 0, gestures = 0, travels = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(sharedData() + "/bvh/bandai-dataset-1")) {
    const std::string file = entry.path().filename().string();
    const bool gesture =
        contentIs(file, "bow") || contentIs(file, "bye") || contentIs(file, "byebye");
    const bool travel = contentIs(file, "walk") || contentIs(file, "run") ||
                        contentIs(file, "dash") || contentIs(file, "walk-left") ||
                        contentIs(file, "walk-right") || contentIs(file, "walk-back");
    if (!gesture && !travel) continue;
    auto clip = motion::loadClip(entry.path().string());
    ASSERT_TRUE(clip.ok()) << clip.error().format();
    const bool inPlace = app::staysInPlace(*clip, clip->frameCount / 2);
    if (travel) {
      EXPECT_FALSE(inPlace) << file;
      ++travels;
    } else {
      standing += inPlace;
      ++gestures;
    }
  }
  // Some brisk styles wave with a step; nearly every bow and wave stands.
  EXPECT_GE(gestures, 40);
  EXPECT_GE(standing, gestures - 2);
  EXPECT_GE(travels, 40);
}

TEST(PastBackwards, ReadsTheFramesOfThePastLastFirstAsAClipOfTheirOwn) {
  auto bvh = motion::loadClip(sharedData() + "/bvh/bandai-dataset-1/dataset-1_bye_normal_001.bvh");
  auto h36m = motion::loadClip(sharedData() + "/h36m/S5/walking_1.txt");
  ASSERT_TRUE(bvh.ok() && h36m.ok());
  app::ClipBenchmarkOptions past;
  past.endFrame = 55;
  past.minWindows = 10;
  const app::ClipBenchmarkOptions fromBvh = app::playedBackwards(past, *bvh);
  EXPECT_EQ(fromBvh.load.reversedFirstFrames, 55);
  EXPECT_EQ(fromBvh.endFrame, -1);
  EXPECT_EQ(fromBvh.minWindows, 10);
  // H3.6M's 25 Hz session frames are every second 50 Hz row.
  EXPECT_EQ(app::playedBackwards(past, *h36m).load.reversedFirstFrames, 110);
}

app::ClipModelScore row(const std::string& source, double mean, double zero, double constant,
                        int windows) {
  app::ClipModelScore m;
  m.source = source;
  m.meanMm = mean, m.lastMm = 2 * mean, m.zeroVelocityMm = zero, m.constantVelocityMm = constant;
  m.windows = windows;
  return m;
}

TEST(PastBackwards, PoolsTwoPastsRowByRowWeightedByTheirWindows) {
  app::ClipScore forward, backward;
  forward.models = {row("a", 10, 30, 40, 4), row("b", 12, 30, 40, 4)};
  backward.models = {row("a", 20, 10, 15, 6), row("b", 5, 10, 15, 6)};
  backward.models[1].skipped = "observes more frames than the clip holds";
  const app::ClipScore pooled = app::withWindowsOf(forward, backward);
  ASSERT_EQ(pooled.models.size(), 2u);
  EXPECT_DOUBLE_EQ(pooled.models[0].meanMm, (4 * 10 + 6 * 20) / 10.0);
  EXPECT_DOUBLE_EQ(pooled.models[0].lastMm, (4 * 20 + 6 * 40) / 10.0);
  EXPECT_DOUBLE_EQ(pooled.models[0].zeroVelocityMm, (4 * 30 + 6 * 10) / 10.0);
  EXPECT_DOUBLE_EQ(pooled.models[0].constantVelocityMm, (4 * 40 + 6 * 15) / 10.0);
  EXPECT_EQ(pooled.models[0].windows, 10);
  // A row the backward past could not score keeps its own.
  EXPECT_DOUBLE_EQ(pooled.models[1].meanMm, 12);
  EXPECT_EQ(pooled.models[1].windows, 4);
  // Rows of other models, or a backward past that was skipped, leave the forward score as it was.
  backward.models[0].source = "c";
  EXPECT_DOUBLE_EQ(app::withWindowsOf(forward, backward).models[0].meanMm, 10);
}

}  // namespace
}  // namespace mocast::testing
