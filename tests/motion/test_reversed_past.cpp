// The past played backwards (LoadOptions::reversedFirstFrames, docs/viewer.md §3.10), read from
// real files: the first N frames, last first, each row the file's own, with the units and up axis
// decided on the whole clip.
#include <string>

#include <gtest/gtest.h>

#include "motion/load.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

void expectFirstFramesReversed(const std::string& path, int count) {
  SCOPED_TRACE(path);
  auto forward = motion::loadClip(path);
  ASSERT_TRUE(forward.ok()) << forward.error().format();
  motion::LoadOptions o;
  o.reversedFirstFrames = count;
  auto backward = motion::loadClip(path, o);
  ASSERT_TRUE(backward.ok()) << backward.error().format();
  ASSERT_GT(forward->frameCount, count);
  ASSERT_EQ(backward->frameCount, count);
  const int channels = forward->skeleton.channelCount;
  ASSERT_EQ(backward->skeleton.channelCount, channels);
  for (int f = 0; f < count; ++f)
    for (int c = 0; c < channels; ++c)
      ASSERT_EQ(backward->row(f)[c], forward->row(count - 1 - f)[c]) << "frame " << f;
  EXPECT_EQ(backward->units.units, forward->units.units);
  EXPECT_EQ(backward->up, forward->up);
  EXPECT_EQ(backward->fps, forward->fps);
}

TEST(ReversedPast, ABvhClipsFirstFramesLastFirst) {
  expectFirstFramesReversed(sharedData() + "/bvh/bandai-dataset-1/dataset-1_bye_normal_001.bvh",
                            55);
}

TEST(ReversedPast, ADatasetClipsFirstRowsLastFirst) {
  expectFirstFramesReversed(sharedData() + "/h36m/S5/walking_1.txt", 300);
}

TEST(ReversedPast, AfterTheSkippedFramesAndNoMoreThanTheClipHolds) {
  const std::string path = sharedData() + "/bvh/bandai-dataset-1/dataset-1_bye_normal_001.bvh";
  auto forward = motion::loadClip(path);
  ASSERT_TRUE(forward.ok());
  motion::LoadOptions o;
  o.skipFrames = 5;
  o.reversedFirstFrames = 100000;
  auto backward = motion::loadClip(path, o);
  ASSERT_TRUE(backward.ok());
  ASSERT_EQ(backward->frameCount, forward->frameCount - 5);
  EXPECT_EQ(backward->row(0)[7], forward->row(forward->frameCount - 1)[7]);
  EXPECT_EQ(backward->row(backward->frameCount - 1)[7], forward->row(5)[7]);
}

}  // namespace
}  // namespace mocast::testing
