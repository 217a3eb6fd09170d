// What a viewport frames and shows, on real clips: the camera fit on every preset (each projected
// joint inside the viewport with the margin), the onion skin's ghosts and trails, end sites named
// after their parent, and the comparison list and per-joint table over real forecasts.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include <gtest/gtest.h>

#include "scene/framing.h"
#include "scene/onion.h"
#include "scene/palette.h"
#include "scene/scene_builder.h"
#include "session/landmarks.h"
#include "session/predictors.h"
#include "session/session.h"
#include "test_support.h"
#include "viewer/comparison.h"
#include "viewer/joint_table.h"

namespace mocast::app {
namespace {

using testing::sharedData;

const char* const kJump = "/cmu/test/jumping/jumping_1.txt";

void addZeroVelocity(Session& s) {
  auto zero = openPredictor(kZeroVelocity, datasetHint(s.clip().format));
  ASSERT_TRUE(zero.ok());
  ASSERT_TRUE(s.addTrack(std::move(*zero), kZeroVelocity).ok());
}

// The least free share of the viewport around `points` and the centre of their projected box.
struct Fit {
  float margin = 1.0f;
  float cx = 0.0f, cy = 0.0f;
};
Fit projectedFit(const render::OrbitCamera& camera, const std::vector<glm::vec3>& points,
                 float aspect) {
  Fit f;
  float x0 = 1, x1 = -1, y0 = 1, y1 = -1;
  for (const glm::vec3& p : camera.project(points, aspect)) {
    f.margin = std::min(f.margin, 0.5f * (1.0f - std::max(std::fabs(p.x), std::fabs(p.y))));
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  f.cx = 0.5f * (x0 + x1), f.cy = 0.5f * (y0 + y1);
  return f;
}

TEST(Framing, EveryPresetFitsTheWholeWindowWithTheMarginAndCentresIt) {
  for (const char* clip : {kJump, "/h36m/S5/walking_1.txt"}) {
    Session s;
    ASSERT_TRUE(s.openClip(sharedData() + clip).ok());
    addZeroVelocity(s);
    for (int start : {s.inputN(), s.lastStart() / 2, s.lastStart()}) {
      s.setWindowStart(start);
      const std::vector<glm::vec3> points = windowPoints(s);
      ASSERT_GT(points.size(), size_t(s.truth().joints) * size_t(s.outputN()));
      for (CameraPreset preset :
           {CameraPreset::Front, CameraPreset::Side, CameraPreset::Top, CameraPreset::ThreeQuarter})
        for (float aspect : {16.0f / 9.0f, 0.6f}) {
          render::OrbitCamera camera;
          applyCameraPreset(s, preset, camera);
          frameCamera(s, camera, aspect);
          const Fit f = projectedFit(camera, points, aspect);
          SCOPED_TRACE(std::string(clip) + " start " + std::to_string(start) + " " +
                       std::string(kCameraPresetNames[preset]) + " aspect " +
                       std::to_string(aspect));
          // Joints are grown by their radius, so the centres lie a little inside the margin.
          EXPECT_GE(f.margin, kFrameMargin);
          // From the top the footprint is small beside the joints' radius, so it leaves more.
          EXPECT_LE(f.margin, preset == CameraPreset::Top ? 0.2f : kFrameMargin + 0.05f)
              << "the figures should fill the view";
          EXPECT_LT(std::max(std::fabs(f.cx), std::fabs(f.cy)), 0.1f) << "off-centre";
        }
    }
  }
}

TEST(Framing, FollowModeFramesEveryStepOfAScene) {
  Session s;
  ASSERT_TRUE(s.openClip(sharedData() + kJump).ok());
  addZeroVelocity(s);
  s.setWindowStart(s.lastStart() / 3);
  for (Layout layout : {Layout::Overlay, Layout::SideBySide}) {
    ViewSettings v;
    v.layout = layout;
    applyCameraPreset(s, CameraPreset::ThreeQuarter, v.camera);
    for (int step : {1 - s.inputN(), 1, s.outputN() / 2, s.outputN()})
      EXPECT_GE(sceneMargin(buildScene(s, v, step, 960, 540)), kFrameMargin) << step;
  }
}

TEST(Framing, TheFrontPresetLooksAtTheFiguresFront) {
  Session s;
  ASSERT_TRUE(s.openClip(sharedData() + "/h36m/S5/walking_1.txt").ok());
  ASSERT_TRUE(s.landmarks().found());
  s.setWindowStart(100);
  render::OrbitCamera camera;
  applyCameraPreset(s, CameraPreset::Front, camera);
  // From the front, the figure's left hip is on the picture's right.
  const float* left = s.truth().at(s.predictionStart(), s.landmarks().hips[0]);
  const float* right = s.truth().at(s.predictionStart(), s.landmarks().hips[1]);
  auto p = camera.project(
      {glm::vec3(left[0], left[1], left[2]), glm::vec3(right[0], right[1], right[2])}, 1.0f);
  EXPECT_GT(p[0].x, p[1].x);
}

TEST(Onion, GhostsSpanTheHorizonAndFadeAndTrailsFollowFiveJoints) {
  EXPECT_EQ(onionSteps(25).size(), size_t(kOnionGhosts));
  EXPECT_EQ(onionSteps(25).back(), 25);
  EXPECT_EQ(onionSteps(25).front(), 1);
  EXPECT_EQ(onionSteps(4), (std::vector<int>{1, 2, 3, 4}));
  Session s;
  ASSERT_TRUE(s.openClip(sharedData() + kJump).ok());
  addZeroVelocity(s);
  s.setWindowStart(200);
  ViewSettings v;
  const size_t plain = buildScene(s, v, 5, 640, 480).views[0].figures.size();
  v.onion = true;
  // Ground truth and zero-velocity: a ghost for every onion step but the current one (3 is one,
  // 5 is not).
  EXPECT_EQ(buildScene(s, v, 3, 640, 480).views[0].figures.size(),
            plain + 2 * size_t(kOnionGhosts - 1));
  const render::Scene onion = buildScene(s, v, 5, 640, 480);
  ASSERT_EQ(onion.views[0].figures.size(), plain + 2 * size_t(kOnionGhosts));
  float lastAlpha = 1.0f;
  for (size_t g = 0; g < size_t(kOnionGhosts); ++g) {  // the ground truth's, first to last step
    const render::Figure& f = onion.views[0].figures[g];
    EXPECT_LT(f.color.a, 1.0f);
    EXPECT_LT(f.color.a, lastAlpha) << "later ghosts are fainter";
    EXPECT_FALSE(f.drawJoints);
    lastAlpha = f.color.a;
  }
  v.trails = true;
  EXPECT_EQ(buildScene(s, v, 5, 640, 480).views[0].figures.size(),
            onion.views[0].figures.size() + 2 * s.landmarks().trailJoints().size());
  EXPECT_EQ(s.landmarks().trailJoints().size(), 5u);
}

TEST(JointNames, EndSitesAreNamedAfterTheirParentAndNoTwoRowsRepeat) {
  for (const char* clip : {"/h36m/S5/walking_1.txt", kJump}) {
    Session s;
    ASSERT_TRUE(s.openClip(sharedData() + clip).ok());
    std::set<std::string> names;
    int ends = 0;
    for (int j = 0; j < s.truth().joints; ++j) {
      const std::string n = displayJointName(s.clip().skeleton, j);
      EXPECT_NE(n, "Site");
      EXPECT_TRUE(names.insert(n).second) << clip << ": " << n << " twice";
      ends += n.size() > 4 && n.compare(n.size() - 4, 4, " end") == 0;
    }
    EXPECT_GE(ends, 5) << clip << ": toes, hands and the head end in end sites";
  }
  Session s;
  ASSERT_TRUE(s.openClip(sharedData() + "/h36m/S5/walking_1.txt").ok());
  bool toe = false;
  for (int j = 0; j < s.truth().joints; ++j)
    toe = toe || displayJointName(s.clip().skeleton, j) == "RightToeBase end";
  EXPECT_TRUE(toe);
}

// Zero-velocity and the committed LearnTraj checkpoint over a whole real clip.
class Compared : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("MOCAST_MODEL_PLUGIN", (testing::buildDir() + "/libmocast_model.so").c_str(), 0);
    ASSERT_TRUE(s.openClip(sharedData() + kJump).ok());
    addZeroVelocity(s);
    auto ltd = openPredictor(testing::sourceDir() + "/assets/checkpoints/ltd-cmu-3d-10-25",
                             model::Dataset::Cmu);
    ASSERT_TRUE(ltd.ok()) << ltd.error().format();
    ASSERT_TRUE(s.addTrack(std::move(*ltd), "ltd").ok());
    s.computeAll();
  }
  Session s;
};

TEST_F(Compared, TheListRanksWindowsByTheDifferenceAndStepsToWorseAndBetter) {
  const std::vector<RankedWindow> ranked = rankWindows(s, 1, 0);  // LearnTraj − zero-velocity
  ASSERT_GT(ranked.size(), 10u);
  const std::vector<float> a = s.rollingError(1), b = s.rollingError(0);
  float best = 1e30f, worst = -1e30f;
  for (size_t w = 0; w < a.size(); ++w)
    best = std::min(best, a[w] - b[w]), worst = std::max(worst, a[w] - b[w]);
  EXPECT_FLOAT_EQ(ranked.front().value, worst) << "the first row is where they differ most";
  EXPECT_LT(ranked.back().value, 0.0f) << "somewhere LearnTraj beats zero-velocity";
  for (size_t i = 0; i < ranked.size(); ++i) {
    EXPECT_FLOAT_EQ(ranked[i].value, a[size_t(ranked[i].start)] - b[size_t(ranked[i].start)]);
    if (i) EXPECT_LE(ranked[i].value, ranked[i - 1].value);
    for (size_t k = 0; k < i; ++k)
      EXPECT_GE(std::abs(ranked[i].start - ranked[k].start), s.outputN()) << "rows are moments";
  }
  // From the middle row, "next worse" is the row above it and "next better" the row below.
  const size_t mid = ranked.size() / 2;
  EXPECT_EQ(nextRankedWindow(ranked, ranked[mid].value, true), ranked[mid - 1].start);
  EXPECT_EQ(nextRankedWindow(ranked, ranked[mid].value, false), ranked[mid + 1].start);
  EXPECT_EQ(nextRankedWindow(ranked, ranked.front().value, true), -1);
  EXPECT_EQ(nextRankedWindow(ranked, ranked.back().value, false), -1);
  // One model alone: ranked by its own error, all positive.
  const std::vector<RankedWindow> alone = rankWindows(s, 1, -1);
  ASSERT_FALSE(alone.empty());
  EXPECT_FLOAT_EQ(alone.front().value, *std::max_element(a.begin(), a.end()));
}

TEST_F(Compared, TheJointTableHasAValuePerModelAndSortsByAnyColumn) {
  s.setWindowStart(300);
  s.setHorizon(s.outputN());
  JointTable t = jointTable(s, 1, 0, -1);
  ASSERT_EQ(t.tracks.size(), 2u);
  ASSERT_GE(t.rows.size(), 20u);
  for (size_t r = 1; r < t.rows.size(); ++r) EXPECT_LT(t.rows[r - 1].joint, t.rows[r].joint);
  bool differ = false;
  for (const JointRow& r : t.rows) {
    ASSERT_EQ(r.errors.size(), 2u);
    EXPECT_FLOAT_EQ(r.difference, r.errors[1] - r.errors[0]);
    differ = differ || std::fabs(r.difference) > 1.0f;
  }
  EXPECT_TRUE(differ);
  for (int column : {0, 1, 2}) {
    JointTable sorted = jointTable(s, 1, 0, column);
    ASSERT_EQ(sorted.rows.size(), t.rows.size());
    for (size_t r = 1; r < sorted.rows.size(); ++r) {
      auto key = [&](const JointRow& row) {
        return column == 2 ? row.difference : row.errors[size_t(column)];
      };
      EXPECT_GE(key(sorted.rows[r - 1]), key(sorted.rows[r])) << column;
    }
  }
}

// Tracks of one family (here three zero-velocity tracks, then a constant-velocity one) each get a
// colour no other track shows, the first its family's: the legend tells every one apart.
TEST(Palette, EveryTrackOfOneFamilyGetsAColourOfItsOwn) {
  Session s;
  ASSERT_TRUE(s.openClip(sharedData() + kJump).ok());
  for (const char* name : {kZeroVelocity, kZeroVelocity, kZeroVelocity, kConstantVelocity}) {
    auto p = openPredictor(name, datasetHint(s.clip().format));
    ASSERT_TRUE(p.ok()) << p.error().format();
    ASSERT_TRUE(s.addTrack(std::move(*p), name).ok());
    s.tracks().back().color = newTrackColor(s);
  }
  EXPECT_EQ(s.tracks()[0].color, palette().zeroVelocity);
  for (size_t a = 0; a < s.tracks().size(); ++a)
    for (size_t b = a + 1; b < s.tracks().size(); ++b)
      EXPECT_NE(s.tracks()[a].color, s.tracks()[b].color) << a << " and " << b;
}

// The per-joint table's headers tell tracks of one family apart: by the part of the checkpoint
// name the others lack, or by a number where two tracks have one name.
TEST(JointTableHeaders, TellTracksOfOneFamilyApart) {
  setenv("MOCAST_MODEL_PLUGIN", (testing::buildDir() + "/libmocast_model.so").c_str(), 0);
  setenv("MOCAST_JOINTMAPS", (testing::sourceDir() + "/configs/jointmaps").c_str(), 0);
  Session s;
  ASSERT_TRUE(s.openClip(sharedData() + "/bvh/bandai-dataset-1/dataset-1_bye_normal_001.bvh").ok());
  const std::string dir = testing::sourceDir() + "/assets/checkpoints/";
  for (const char* name : {"ltd-h36m-3d-10-10", "ltd-h36m-bandai-a-3d-10-10",
                           "ltd-h36m-bandai-b-3d-10-10", "dense-h36m-3d-10-10"}) {
    auto p = openPredictor(dir + name, model::Dataset::H36m);
    ASSERT_TRUE(p.ok()) << p.error().format();
    ASSERT_TRUE(s.addTrack(std::move(*p), dir + name).ok());
  }
  for (int k = 0; k < 2; ++k) {
    auto p = openPredictor(kZeroVelocity, model::Dataset::H36m, s.tracks()[0].predictor.get());
    ASSERT_TRUE(p.ok() && s.addTrack(std::move(*p), kZeroVelocity).ok());
  }
  std::vector<std::string> headers;
  for (size_t t = 0; t < s.tracks().size(); ++t) headers.push_back(shortTrackName(s, t));
  EXPECT_EQ(headers,
            (std::vector<std::string>{"LearnTraj", "LearnTraj bandai-a", "LearnTraj bandai-b",
                                      "Dense-GCN", "zero-velocity", "zero-velocity 2"}));
}

}  // namespace
}  // namespace mocast::app
