// `mocast view CLIP` with no model named, under Xvfb: the viewer picks the committed model that
// forecast the clip's first half best (the same choice as `mocast predict` makes, computed here in
// process with the picker on the clip's first half), shows it, and says why.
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
}

}  // namespace
}  // namespace mocast
