// Golden images: the offscreen renderer (the same code path as the viewer and `mocast render`)
// draws real clips, and each picture is compared with tests/golden/NAME.png, made by mocast and
// looked at once by eye. Tolerance: at most 0.5% of pixels differing by more than 8/255.
// MOCAST_UPDATE_GOLDEN=1 rewrites the goldens (then look at them before committing).
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "render/gl_check.h"
#include "scene/offscreen_frames.h"
#include "scene/palette.h"
#include "session/predictors.h"
#include "session/session.h"
#include "test_support.h"

namespace mocast::app {
namespace {

namespace fs = std::filesystem;

struct GoldenCase {
  const char* name;
  const char* clip;  // under the shared data folder
  int zeroVelocityTracks;
  int predictionStart;
  int step;
  bool heat;
  Layout layout;
  float yaw;
  bool onion = false;  // with its trails
};

std::ostream& operator<<(std::ostream& os, const GoldenCase& c) {
  return os << c.name;
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesTheCommittedImage) {
  const GoldenCase& c = GetParam();
  Session session;
  ASSERT_TRUE(session.openClip(testing::sharedData() + "/" + c.clip).ok());
  for (int i = 0; i < c.zeroVelocityTracks; ++i) {
    model::Dataset hint =
        session.clip().format == motion::Format::Cmu ? model::Dataset::Cmu : model::Dataset::H36m;
    auto p = openPredictor(kZeroVelocity, hint);
    ASSERT_TRUE(p.ok());
    ASSERT_TRUE(session.addTrack(std::move(*p), kZeroVelocity).ok());
    session.tracks().back().color = i == 0 ? palette().zeroVelocity : palette().ltd;
  }
  session.setPredictionStart(c.predictionStart);
  ViewSettings settings;
  settings.layout = c.layout;
  settings.heat = c.heat;
  settings.onion = settings.trails = c.onion;
  settings.camera.yawDegrees = c.yaw;
  auto frames = OffscreenFrames::create(480, 360);
  ASSERT_TRUE(frames.ok()) << frames.error().format();
  render::Image image = (*frames)->render(session, settings, c.step);
  EXPECT_EQ(render::glErrorCount(), 0);

  std::string golden = testing::sourceDir() + "/tests/golden/" + c.name + ".png";
  std::string actual = testing::scratchDir(std::string("golden-") + c.name) + "/actual.png";
  ASSERT_TRUE(render::savePng(image, actual).ok());
  if (std::getenv("MOCAST_UPDATE_GOLDEN")) {
    ASSERT_TRUE(render::savePng(image, golden).ok());
    GTEST_SKIP() << "rewrote " << golden << ": look at it before committing";
  }
  auto expected = render::loadPng(golden);
  ASSERT_TRUE(expected.ok()) << "missing golden " << golden
                             << " (make it with MOCAST_UPDATE_GOLDEN=1)";
  double share = render::differingPixelShare(image, *expected, 8);
  EXPECT_LE(share, 0.005) << c.name << ": " << share * 100 << "% of pixels differ; see " << actual;
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, Golden,
    ::testing::Values(GoldenCase{"h36m_walking_zero_velocity", "h36m/S5/walking_1.txt", 1, 400, 10,
                                 false, Layout::Overlay, 30},
                      GoldenCase{"cmu_running_heat", "cmu/test/running/running_1.txt", 1, 60, 25,
                                 true, Layout::Overlay, 60},
                      GoldenCase{"cmu_side_by_side", "cmu/test/jumping/jumping_1.txt", 2, 120, 12,
                                 true, Layout::SideBySide, 20},
                      GoldenCase{"bvh_cgspeed", "bvh/cmu_01_01_playground_forward_jumps.bvh", 0,
                                 300, 1, false, Layout::Overlay, 45},
                      GoldenCase{"bvh_bandai", "bvh/bandai1_kick_normal_001.bvh", 0, 100, 1, false,
                                 Layout::Overlay, 90},
                      // Heat colours on H3.6M too: the light ramp keeps the forecast visible.
                      GoldenCase{"h36m_walking_heat", "h36m/S5/walking_1.txt", 1, 400, 10, true,
                                 Layout::Overlay, 30},
                      // The onion skin with trails on a captured jump, ground truth and two
                      // forecasts, at the last step.
                      GoldenCase{"cmu_jumping_onion", "cmu/test/jumping/jumping_1.txt", 2, 340, 25,
                                 false, Layout::Overlay, 40, true}),
    [](const ::testing::TestParamInfo<GoldenCase>& info) { return std::string(info.param.name); });

TEST(Golden, TheSameSceneGivesTheSamePixels) {
  Session session;
  ASSERT_TRUE(session.openClip(testing::sharedData() + "/h36m/S5/eating_1.txt").ok());
  session.setPredictionStart(200);
  ViewSettings settings;
  auto frames = OffscreenFrames::create(320, 240);
  ASSERT_TRUE(frames.ok());
  render::Image a = (*frames)->render(session, settings, 1);
  render::Image b = (*frames)->render(session, settings, 1);
  EXPECT_EQ(a.rgba, b.rgba);
  // A different frame must differ: the test above cannot pass on a blank image.
  session.setPredictionStart(600);
  render::Image c = (*frames)->render(session, settings, 1);
  EXPECT_GT(render::differingPixelShare(a, c, 8), 0.001);
}

}  // namespace
}  // namespace mocast::app
