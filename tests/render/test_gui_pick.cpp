// Which model fits a clip, in the window under Xvfb. `mocast view CLIP` with no model named picks
// the committed model that forecast the clip's first half best (the same choice as `mocast
// predict` makes, computed here in process), shows it, and says why. A model that loses to a
// baseline over the clip is flagged, with the numbers `mocast eval --clips` gives. The pick is
// shown blended with the baselines.
#include <cstdlib>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "session/clip_benchmark.h"
#include "session/model_picker.h"
#include "test_support.h"
#include "viewer_run.h"

namespace mocast {
namespace {

TEST(ViewerPick, AClipWithNoModelGetsThePickedModelAndTheReason) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "the viewer test needs a display: run it under xvfb-run -a";
  const std::string scratch = testing::scratchDir("gui-pick");
  const std::string clip = testing::sharedData() + "/bvh/bandai1_walk_normal_001.bvh";
  testing::ViewerRun run;
  run.extraArgs = "'" + clip + "'";
  nlohmann::json r = testing::runViewerScript(
      R"({"steps": [{"wait_models": true}, {"frames": 2}, {"expect": {"tracks": 1}}]})", scratch,
      run);
  ASSERT_TRUE(r.is_object());
  EXPECT_TRUE(r["failures"].empty()) << r["failures"].dump(1);
  EXPECT_TRUE(r["messages"].empty()) << r["messages"].dump(1);

  testing::useBuiltModelPlugin();
  auto expected = app::pickModel(clip, app::committedCheckpoints(), -1);
  ASSERT_TRUE(expected.ok()) << expected.error().format();
  ASSERT_EQ(r["state"]["track_sources"].size(), 1u) << r.dump(1);
  EXPECT_EQ(r["state"]["track_sources"][0], expected->checkpoint);
  const std::string picked = r["state"]["picked"];
  EXPECT_EQ(picked.rfind("picked " + expected->name + ": ", 0), 0u) << picked;
  EXPECT_NE(picked.find("windows of the clip before frame"), std::string::npos) << picked;
  // The pick is shown blended with the baselines (docs/viewer.md §3.8), and says so.
  EXPECT_NE(picked.find("blended with the baselines"), std::string::npos) << picked;
  ASSERT_EQ(r["state"]["track_blends"].size(), 1u) << r.dump(1);
  EXPECT_NE(r["state"]["track_blends"][0].get<std::string>().find("% the model"), std::string::npos)
      << r["state"]["track_blends"];
}

// The picked model blended, and the same checkpoint opened again alone: two tracks, told apart by
// name, each with its own verdict from the clip check.
TEST(ViewerPick, ThePickBlendedAndTheSameModelAloneAreTwoTracks) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "the viewer test needs a display: run it under xvfb-run -a";
  const std::string scratch = testing::scratchDir("gui-pick-alone");
  const std::string clip =
      testing::sharedData() + "/bvh/bandai-dataset-1/dataset-1_guide_normal_001.bvh";
  testing::useBuiltModelPlugin();
  auto expected = app::pickModel(clip, app::committedCheckpoints(), -1);
  ASSERT_TRUE(expected.ok()) << expected.error().format();
  testing::ViewerRun run;
  // The arithmetic of the pick above: where the CPU has bfloat16, the viewer's default would
  // judge on other numbers, and close runners-up can then fall the other way.
  run.extraArgs = "--precision float32 '" + clip + "'";
  nlohmann::json steps = {{"steps",
                           {{{"wait_models", true}},
                            {{"frames", 2}},
                            {{"open", expected->checkpoint}},
                            {{"wait_models", true}},
                            {{"wait_clip_check", true}},
                            {{"frames", 2}},
                            {{"expect", {{"tracks", 2}}}}}}};
  nlohmann::json r = testing::runViewerScript(steps.dump(), scratch, run);
  ASSERT_TRUE(r.is_object());
  EXPECT_TRUE(r["failures"].empty()) << r["failures"].dump(1);
  const nlohmann::json& state = r["state"];
  ASSERT_EQ(state["track_sources"].size(), 2u) << state.dump(1);
  EXPECT_EQ(state["track_sources"][0], state["track_sources"][1]);
  EXPECT_NE(state["track_blends"][0], "");
  EXPECT_EQ(state["track_blends"][1], "");
  const nlohmann::json& rows = state["clip_check"];
  ASSERT_EQ(rows.size(), 2u) << state.dump(1);
  EXPECT_EQ(rows[0]["model"], expected->name + " (blended)");
  EXPECT_EQ(rows[1]["model"], expected->name);
  EXPECT_NE(rows[0]["mean_mm"], rows[1]["mean_mm"]);
  EXPECT_EQ(rows[0]["zero_velocity_mm"], rows[1]["zero_velocity_mm"]);
}

// The CMU LearnTraj on a 25 Hz DAZ running clip: resampled 2.4x up, and far behind constant
// velocity over the clip.
TEST(ViewerPick, FlagsAModelThatLosesToABaseline) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "the viewer test needs a display: run it under xvfb-run -a";
  const std::string scratch = testing::scratchDir("gui-verdict");
  const std::string clip = testing::sharedData() + "/bvh/cmu_49_04_run_leap_daz165.bvh";
  const std::string ltd =
      testing::envOr("MOCAST_HOME", testing::sourceDir()) + "/assets/checkpoints/ltd-cmu-3d-10-25";
  testing::ViewerRun run;
  run.extraArgs = "'" + clip + "' '" + ltd + "'";
  nlohmann::json r = testing::runViewerScript(
      R"({"steps": [{"wait_models": true}, {"frames": 2}, {"wait_clip_check": true},
                    {"frames": 2}, {"expect": {"tracks": 1}}]})",
      scratch, run);
  ASSERT_TRUE(r.is_object());
  EXPECT_TRUE(r["failures"].empty()) << r["failures"].dump(1);
  EXPECT_EQ(r["state"]["picked"], "") << "a model was named: nothing is picked";

  testing::useBuiltModelPlugin();
  // The panel scores the viewer's own models, so at the viewer's default precision.
  app::ClipBenchmarkOptions options;
  options.precision = model::Precision::Auto;
  auto expected = app::scoreClip(clip, std::vector<std::string>{ltd}, options);
  ASSERT_TRUE(expected.ok()) << expected.error().format();
  const nlohmann::json& rows = r["state"]["clip_check"];
  ASSERT_EQ(rows.size(), 1u) << r.dump(1);
  EXPECT_NEAR(rows[0]["mean_mm"].get<double>(), expected->models[0].meanMm, 1e-6);
  EXPECT_NEAR(rows[0]["constant_velocity_mm"].get<double>(), expected->models[0].constantVelocityMm,
              1e-6);
  EXPECT_LT(rows[0]["constant_velocity_mm"].get<double>(), 0.75 * rows[0]["mean_mm"].get<double>());
  const std::string warning = rows[0]["warning"];
  EXPECT_EQ(warning.rfind("no better than constant velocity on this clip", 0), 0u) << warning;
  ASSERT_FALSE(rows[0]["fit_warnings"].empty());
  EXPECT_NE(rows[0]["fit_warnings"][0].get<std::string>().find("resampled 2.4x up from 25 Hz"),
            std::string::npos)
      << rows[0]["fit_warnings"].dump();
}

}  // namespace
}  // namespace mocast
