// The real viewer window under Xvfb, driven by tests/gui/viewer_tour.json: the script loads,
// scrubs, toggles, switches layout and takes screenshots through the same paths as a user's
// input; this test checks the script's report (no GL error, every expectation met) and the
// screenshots themselves.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render/image.h"
#include "test_support.h"

namespace mocast {
namespace {

namespace fs = std::filesystem;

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

TEST(ViewerWindow, ScriptedTourRunsCleanAndDrawsWhatItShould) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display)
      << "the viewer test needs a display: run it under xvfb-run -a (scripts/test does)";
  std::string scratch = testing::scratchDir("gui-tour");
  std::string source = testing::sourceDir();
  std::ifstream in(source + "/tests/gui/viewer_tour.json");
  std::stringstream text;
  text << in.rdbuf();
  std::string script = std::regex_replace(text.str(), std::regex("\\$\\{SCRATCH\\}"), scratch);
  std::string scriptPath = scratch + "/tour.json";
  std::ofstream(scriptPath) << script;
  std::string report = scratch + "/report.json";
  std::string command = "cd '" + source + "' && MOCAST_CONFIG_DIR='" + scratch + "' '" +
                        testing::buildDir() + "/mocast' view --hidden --no-save --script '" +
                        scriptPath + "' --script-report '" + report + "' > '" + scratch +
                        "/log.txt' 2>&1";
  int status = std::system(command.c_str());
  std::ifstream logIn(scratch + "/log.txt");
  std::stringstream log;
  log << logIn.rdbuf();
  ASSERT_EQ(status, 0) << log.str();

  std::ifstream reportIn(report);
  nlohmann::json r = nlohmann::json::parse(reportIn);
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
  ASSERT_TRUE(overlay.ok() && heat.ok() && side.ok() && orbited.ok() && help.ok());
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
}

}  // namespace
}  // namespace mocast
