// The real viewer window under Xvfb, driven by tests/gui/viewer_tour.json: the script loads,
// scrubs, toggles, switches layout and takes screenshots through the same paths as a user's
// input; this test checks the script's report (no GL error, every expectation met) and the
// screenshots themselves.
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render/image.h"
#include "test_support.h"
#include "viewer_run.h"

namespace mocast {
namespace {

// The share of pixels in a rectangle whose colour is close to `rgb`.
double shareNear(const render::Image& img, int x0, int y0, int x1, int y1, int r, int g, int b,
                 int tol) {
  size_t hit = 0, all = 0;
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x, ++all) {
      const std::uint8_t* p = img.pixel(x, y);
      hit += std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol;
    }
  return all ? double(hit) / double(all) : 0.0;
}

// The per-joint panel at the end of the tour: a value per model (zero-velocity and LearnTraj) on
// every row, end sites named after their parent, sorted by LearnTraj − zero-velocity.
void expectJointTableSortedByTheDifference(const nlohmann::json& t) {
  ASSERT_EQ(t["tracks"].size(), 2u) << t.dump();
  EXPECT_TRUE(t["difference"].get<bool>());
  ASSERT_GE(t["rows"].size(), 20u);
  int ends = 0;
  for (size_t i = 0; i < t["rows"].size(); ++i) {
    const nlohmann::json& row = t["rows"][i];
    EXPECT_EQ(row["errors"].size(), 2u);
    const std::string name = row["name"];
    EXPECT_NE(name, "Site");
    ends += name.size() > 4 && name.compare(name.size() - 4, 4, " end") == 0;
    if (i) EXPECT_LE(row["difference"].get<double>(), t["rows"][i - 1]["difference"].get<double>());
  }
  EXPECT_GE(ends, 4);
}

TEST(ViewerWindow, ScriptedTourRunsCleanAndDrawsWhatItShould) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display)
      << "the viewer test needs a display: run it under xvfb-run -a (scripts/test does)";
  std::string scratch = testing::scratchDir("gui-tour");
  nlohmann::json r = testing::runViewerScript(
      testing::slurp(testing::sourceDir() + "/tests/gui/viewer_tour.json"), scratch);
  ASSERT_TRUE(r.is_object());
  EXPECT_EQ(r["gl_errors"], 0);
  EXPECT_TRUE(r["failures"].empty()) << r["failures"].dump(1);
  EXPECT_EQ(r["steps_run"], r["steps"]);
  EXPECT_EQ(r["state"]["tracks"], 2);
  EXPECT_NE(r["state"]["camera_yaw"].get<double>(), 30.0)
      << "the drag should have orbited the camera";

  auto overlay = render::loadPng(scratch + "/overlay.png");
  auto heat = render::loadPng(scratch + "/heat.png");
  auto side = render::loadPng(scratch + "/side_by_side.png");
  auto orbited = render::loadPng(scratch + "/orbited.png");
  auto help = render::loadPng(scratch + "/help.png");
  auto onion = render::loadPng(scratch + "/onion.png");
  auto front = render::loadPng(scratch + "/front.png");
  ASSERT_TRUE(overlay.ok() && heat.ok() && side.ok() && orbited.ok() && help.ok() && onion.ok() &&
              front.ok());
  EXPECT_GT(render::differingPixelShare(*heat, *onion, 8), 0.002) << "the onion skin shows";
  EXPECT_GT(render::differingPixelShare(*onion, *front, 8), 0.002) << "the front preset turned";
  EXPECT_GE(overlay->width, 800);
  // Every step of the tour changes the picture.
  EXPECT_GT(render::differingPixelShare(*overlay, *heat, 8), 0.001);
  EXPECT_GT(render::differingPixelShare(*heat, *side, 8), 0.001);
  EXPECT_GT(render::differingPixelShare(*side, *orbited, 8), 0.001);
  EXPECT_GT(render::differingPixelShare(*orbited, *help, 8), 0.01);
  // The zero-velocity colour (#cc79a7) is on screen without heat colours, the bright end of the
  // heat ramp (#fde737) with them (in the legend at least).
  int w = overlay->width, h = overlay->height;
  EXPECT_GT(shareNear(*overlay, 0, 0, w, h, 0xcc, 0x79, 0xa7, 40), 0.0005);
  EXPECT_GT(shareNear(*heat, 0, 0, w / 3, h / 4, 0xfd, 0xe7, 0x37, 30), 0.0005);
  expectJointTableSortedByTheDifference(r["state"]["joint_table"]);
  // The comparison list (LearnTraj - zero-velocity) runs from the largest difference down.
  const nlohmann::json& windows = r["state"]["compare"]["windows"];
  ASSERT_GE(windows.size(), 3u);  // a 3 s clip: rows a horizon apart
  for (size_t i = 1; i < windows.size(); ++i)
    EXPECT_LE(windows[i]["value"].get<double>(), windows[i - 1]["value"].get<double>());
}

// cmu_102_01 is a CMU clip in a unit of its own (about 6 mm): the best standard guess, cm, reads a
// 2.6 m figure, so the viewer says to check it. A unit picked in the window is used at once,
// kept for that file only, and the command line's --units still wins over it.
TEST(ViewerWindow, UnitsPickedInTheWindowAreKeptForThatFile) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "the viewer test needs a display: run it under xvfb-run -a";
  const std::string scratch = testing::scratchDir("gui-units");
  const std::string odd = testing::sharedData() + "/bvh/cmu_102_01_basketball_right_wide_turn.bvh";
  const std::string other = testing::sharedData() + "/bvh/cmu_01_01_playground_forward_jumps.bvh";

  testing::ViewerRun first{"'" + odd + "'", true, "first.txt"};
  // Each run waits for the model the viewer picks for the clip (docs/viewer.md §3.7): its window
  // length moves the start, and the camera frames the window.
  nlohmann::json r = testing::runViewerScript(R"([
      {"wait_models": true}, {"frames": 2}, {"expect": {"units": "cm", "up": "y"}},
      {"set_start": 150}, {"set_units": {"units": "mm", "up": ""}}, {"frames": 3},
      {"expect": {"units": "mm", "up": "y", "start": 150}}])",
                                              scratch, first);
  ASSERT_TRUE(r.is_object());
  EXPECT_TRUE(r["failures"].empty()) << r["failures"].dump(1);
  EXPECT_EQ(r["steps_run"], r["steps"]);
  EXPECT_EQ(r["gl_errors"], 0);
  // The camera framed the figure again: a tenth of the size, so much closer.
  const double mmDistance = r["state"]["camera_distance"].get<double>();

  testing::ViewerRun again{"'" + odd + "'", false, "again.txt"};
  // The camera frames the window, so the later runs look at the same start.
  r = testing::runViewerScript(
      R"([{"wait_models": true}, {"set_start": 150}, {"frames": 3}, {"expect": {"units": "mm"}}])",
      scratch, again);
  ASSERT_TRUE(r.is_object());
  EXPECT_TRUE(r["failures"].empty()) << "not remembered: " << r["failures"].dump(1);
  EXPECT_NEAR(r["state"]["camera_distance"].get<double>(), mmDistance, 1e-6 * mmDistance);

  testing::ViewerRun cli{"--units cm '" + odd + "'", false, "cli.txt"};
  r = testing::runViewerScript(
      R"([{"wait_models": true}, {"set_start": 150}, {"frames": 3}, {"expect": {"units": "cm"}}])",
      scratch, cli);
  ASSERT_TRUE(r.is_object());
  EXPECT_TRUE(r["failures"].empty()) << "--units should win: " << r["failures"].dump(1);
  EXPECT_GT(r["state"]["camera_distance"].get<double>(), 3.0 * mmDistance);

  testing::ViewerRun otherFile{"'" + other + "'", false, "other.txt"};
  r = testing::runViewerScript(R"([{"frames": 3}, {"expect": {"units": "cmu"}}])", scratch,
                               otherFile);
  ASSERT_TRUE(r.is_object());
  EXPECT_TRUE(r["failures"].empty()) << "another file kept its guess: " << r["failures"].dump(1);
}

// A script step of the wrong shape is the author's error: refused with its number before a
// window opens, exit 2, not a crash half-way through the run.
TEST(ViewerScript, RefusesAStepOfTheWrongShapeBeforeOpening) {
  const std::string scratch = testing::scratchDir("gui-bad-script");
  struct Case {
    const char* steps;
    const char* error;
  };
  const Case cases[] = {
      {R"([{"frames": 2}, {"drag": {"from": [1, 2]}}])",
       "step 2: drag is [DX, DY], not {\"from\":[1,2]}"},
      {R"([{"wait_models": true}, {"expect": {"tracks": "2"}}])",
       "step 2 expect: tracks is a track count, not \"2\""},
      {R"([{"export": {"tracks": [0, -1]}}])", "step 1 export: tracks is [I, ...], not [0,-1]"},
      {R"([{"frames": 1}, {"fly": true}])", "step 2: unknown key fly"},
      {R"([3])", "step 1 is not an object"},
  };
  for (const Case& c : cases) {
    const std::string path = scratch + "/script.json";
    std::ofstream(path) << c.steps;
    testing::CliRun r = testing::mocast("view --hidden --no-save --script " + testing::q(path));
    testing::expectUserError(r, path + ":0:0: error: " + c.error);
  }
}

}  // namespace
}  // namespace mocast
