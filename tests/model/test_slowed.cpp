// "slowed" training (docs/models.md §4.1): every training part, mirrored ones too, again at a
// fraction of its speed. On a real H3.6M subject: the slowed copy holds the same poses (frame k at
// time k · speed of the original, linearly between frames), moves at that fraction of the
// original's speed, ends where the held-out part begins, and adds every window over itself to
// training only. A speed outside (0.1, 1) is refused with the key named.
#include <cmath>

#include <gtest/gtest.h>

#include "model/train_config.h"
#include "model/training_data.h"
#include "model_test_util.h"
#include "motion/joint_map.h"

namespace mocast::model {
namespace {

using namespace mocast::testing;

nlohmann::json configJson(nlohmann::json slowed) {
  nlohmann::json j = {{"name", "slowed-test"},
                      {"arch", "ltd"},
                      {"dataset", "h36m"},
                      {"data_dir", sharedData() + "/h36m"},
                      {"preset", "h36m-3d-10-10"},
                      {"train_subjects", {5}},
                      {"validation_subjects", nlohmann::json::array()},
                      {"mirror", true}};
  if (!slowed.is_null()) j["slowed"] = slowed;
  return j;
}

TrainData load(nlohmann::json slowed) {
  auto config = trainConfigFromJson(configJson(slowed), "slowed-test.json", ".");
  EXPECT_TRUE(config.ok()) << config.error().format();
  auto data = loadTrainData(*config, {}, motion::h36m22());
  EXPECT_TRUE(data.ok()) << data.error().format();
  return std::move(*data);
}

// The mean distance a node moves per frame over the first `frames` frames of `s`.
double meanStep(const NodeSequence& s, int frames, int n) {
  double sum = 0;
  for (int f = 1; f < frames; ++f)
    for (int k = 0; k < n; ++k)
      sum += std::fabs(s.nodes[size_t(f) * n + k] - s.nodes[size_t(f - 1) * n + k]);
  return sum / (double(frames - 1) * n);
}

TEST(Slowed, RealFilesAgainAtHalfAndThreeQuarterSpeedWithTheSamePoses) {
  const TrainData plain = load(nullptr), slowed = load({0.5, 0.75});
  const int n = motion::h36m22().nodeCount(), T = 20;
  const size_t parts = plain.sequences.size();  // training, then mirrored (no validation files)
  ASSERT_EQ(parts, size_t(2 * plain.trainFiles));
  ASSERT_EQ(slowed.sequences.size(), 3 * parts);
  EXPECT_EQ(slowed.validation.size(), plain.validation.size());
  size_t windows = plain.train.size();
  for (int s = 0; s < 2; ++s) {
    const double speed = s == 0 ? 0.5 : 0.75;
    for (size_t i = 0; i < parts; ++i) {
      const NodeSequence& original = plain.sequences[i];
      const NodeSequence& slow = slowed.sequences[parts * (1 + s) + i];
      // The training part ends where the last 10% held out for validation begins.
      const int trained = int(original.frames * 0.9);
      ASSERT_EQ(slow.frames, int((trained - 1) / speed) + 1) << i;
      windows += size_t(slow.frames - T + 1);
      for (int k = 0; k < slow.frames; k += 7) {
        const double t = k * speed;
        const int lo = int(t), hi = std::min(lo + 1, trained - 1);
        for (int q = 0; q < n; q += 5) {
          const float a = original.nodes[size_t(lo) * n + q],
                      b = original.nodes[size_t(hi) * n + q];
          ASSERT_NEAR(slow.nodes[size_t(k) * n + q], a + (t - lo) * (b - a), 1e-3)
              << "speed " << speed << " part " << i << " frame " << k;
        }
      }
      if (i % 10 == 0)
        EXPECT_NEAR(meanStep(slow, slow.frames, n) / meanStep(original, trained, n), speed,
                    0.03 * speed)
            << "speed " << speed << " part " << i;
    }
  }
  EXPECT_EQ(slowed.train.size(), windows);
}

TEST(Slowed, ASpeedOutsideTheRangeIsRefusedWithTheKey) {
  for (double speed : {0.0, 1.0, 1.5, 0.05}) {
    auto config = trainConfigFromJson(configJson({speed}), "slowed-test.json", ".");
    ASSERT_FALSE(config.ok()) << speed;
    EXPECT_NE(config.error().what.find("slowed"), std::string::npos) << config.error().what;
    EXPECT_FALSE(config.error().hint.empty());
  }
}

}  // namespace
}  // namespace mocast::model
