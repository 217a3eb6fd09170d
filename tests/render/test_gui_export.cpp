// The viewer's Export dialog under Xvfb, driven by tests/gui/viewer_export.json: a GIF and a GLB
// of the current window exported in the background, a whole-clip GIF cancelled part-way and an
// output folder that does not exist. The files are read back with giflib and as glTF JSON.
#include <gif_lib.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"
#include "viewer_run.h"

namespace mocast {
namespace {

namespace fs = std::filesystem;

nlohmann::json runScript(const std::string& name, const std::string& scratch) {
  return testing::runViewerScript(testing::slurp(testing::sourceDir() + "/tests/gui/" + name),
                                  scratch);
}

TEST(ViewerExport, DialogWritesGifAndGlbAndACancelLeavesNothing) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "the viewer test needs a display: run it under xvfb-run -a";
  const std::string scratch = testing::scratchDir("gui-export");
  nlohmann::json r = runScript("viewer_export.json", scratch);
  ASSERT_TRUE(r.is_object());
  EXPECT_EQ(r["gl_errors"], 0);
  EXPECT_TRUE(r["failures"].empty()) << r["failures"].dump(1);
  EXPECT_EQ(r["steps_run"], r["steps"]);

  // The outcomes as each wait saw them: GIF done, GLB done, the clip GIF cancelled; the viewer
  // drew frames while each ran (the export is not on its thread).
  const nlohmann::json& e = r["exports"];
  ASSERT_EQ(e.size(), 3u) << e.dump(1);
  EXPECT_EQ(e[0]["state"], "done");
  EXPECT_EQ(e[1]["state"], "done");
  EXPECT_EQ(e[2]["state"], "cancelled");
  EXPECT_GE(e[2]["frames_drawn"].get<int>(), 3) << "the viewer should keep drawing";
  // The missing folder is reported in the Problems panel, and nothing else is.
  EXPECT_EQ(r["export"]["state"], "failed");
  ASSERT_EQ(r["messages"].size(), 1u) << r["messages"].dump(1);
  EXPECT_NE(r["messages"][0].get<std::string>().find("does not exist"), std::string::npos);

  // GIF: the window (10 observed + 25 predicted frames at 25 Hz = 1.4 s) at 30 fps is 42 frames
  // with delays 3 3 4 ... whose running sum is floor(100 n / 30), looping forever.
  int err = 0;
  GifFileType* gif = DGifOpenFileName((scratch + "/window.gif").c_str(), &err);
  ASSERT_NE(gif, nullptr) << GifErrorString(err);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK) << GifErrorString(gif->Error);
  EXPECT_EQ(gif->SWidth, 240);
  EXPECT_EQ(gif->SHeight, 180);
  EXPECT_EQ(gif->ImageCount, 42);
  int sum = 0;
  for (int i = 0; i < gif->ImageCount; ++i) {
    GraphicsControlBlock gcb;
    ASSERT_EQ(DGifSavedExtensionToGCB(gif, i, &gcb), GIF_OK);
    sum += gcb.DelayTime;
    EXPECT_EQ(sum, 100 * (i + 1) / 30) << "frame " << i;
  }
  bool loops = false;
  for (int k = 0; k < gif->SavedImages[0].ExtensionBlockCount; ++k) {
    const ExtensionBlock& b = gif->SavedImages[0].ExtensionBlocks[k];
    loops |= b.Function == APPLICATION_EXT_FUNC_CODE && b.ByteCount == 11 &&
             std::memcmp(b.Bytes, "NETSCAPE2.0", 11) == 0;
  }
  EXPECT_TRUE(loops);
  DGifCloseFile(gif, &err);

  // GLB: a glTF 2.0 container whose JSON has one node tree per sequence (ground truth and
  // zero-velocity: 38 CMU joints, an armature node and a figure node each), two skins, one
  // animation, and the viewer's window (prediction start 120, set by the script).
  const std::string glb = testing::slurp(scratch + "/window.glb");
  ASSERT_GE(glb.size(), 20u);
  std::uint32_t header[5];
  std::memcpy(header, glb.data(), sizeof header);
  EXPECT_EQ(std::memcmp(glb.data(), "glTF", 4), 0);
  EXPECT_EQ(header[1], 2u);
  EXPECT_EQ(header[2], glb.size());
  EXPECT_EQ(std::memcmp(glb.data() + 16, "JSON", 4), 0);
  ASSERT_LE(20 + size_t(header[3]), glb.size());
  nlohmann::json doc = nlohmann::json::parse(glb.substr(20, header[3]), nullptr, false);
  ASSERT_FALSE(doc.is_discarded());
  EXPECT_EQ(doc["asset"]["version"], "2.0");
  EXPECT_EQ(doc["nodes"].size(), 2u * (38 + 2));
  EXPECT_EQ(doc["skins"].size(), 2u);
  EXPECT_EQ(doc["animations"].size(), 1u);
  EXPECT_EQ(doc["scenes"][0]["extras"]["predictionStart"], 120);
  EXPECT_EQ(doc["scenes"][0]["extras"]["sequences"][1]["name"], "zero-velocity");

  // The cancelled export and the failed one left nothing: no file, no temporary.
  for (const auto& entry : fs::directory_iterator(scratch)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find("cancelled"), std::string::npos) << name;
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
  }
  EXPECT_FALSE(fs::exists(scratch + "/no"));
}

}  // namespace
}  // namespace mocast
