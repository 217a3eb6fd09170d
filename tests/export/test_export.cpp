// `mocast export` on real clips with the zero-velocity model (deterministic; no checkpoints),
// checked by tools that share no code with the writers: giflib decoding and ImageMagick
// `identify` for GIF, the Khronos glTF-Validator and three.js (node) for glTF/GLB, and the
// expected positions from `mocast predict --json` / `mocast positions --json`.
#include <gif_lib.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "cli/view_options.h"
#include "cli_run.h"
#include "export/gif_writer.h"
#include "export/job.h"
#include "motion/fk.h"
#include "motion/load.h"
#include "render/image.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kH36m = "h36m/S5/walking_1.txt";
const std::string kCmu = "cmu/test/walking/walking_1.txt";

// Runs a shell command, returning its stdout and exit status.
std::pair<int, std::string> shell(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, ""};
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

// The colour bytes of "#rrggbb".
std::array<int, 3> hexBytes(const std::string& hex) {
  return {std::stoi(hex.substr(1, 2), nullptr, 16), std::stoi(hex.substr(3, 2), nullptr, 16),
          std::stoi(hex.substr(5, 2), nullptr, 16)};
}

json paletteJson() {
  return json::parse(slurp(sourceDir() + "/configs/palette.json"));
}

// Decoded GIF: frames composited onto the canvas as a viewer shows them.
struct DecodedGif {
  int width = 0, height = 0, frames = 0, loopCount = -1;
  bool localMaps = false;
  std::vector<int> delays;
  std::vector<std::array<int, 3>> palette;
  std::vector<std::vector<std::uint8_t>> rgb;  // per frame, width × height × 3
};

DecodedGif decodeGif(const std::string& path) {
  DecodedGif d;
  int err = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &err);
  EXPECT_NE(gif, nullptr) << GifErrorString(err);
  if (!gif) return d;
  EXPECT_EQ(DGifSlurp(gif), GIF_OK) << GifErrorString(gif->Error);
  d.width = gif->SWidth, d.height = gif->SHeight, d.frames = gif->ImageCount;
  if (gif->SColorMap)
    for (int i = 0; i < gif->SColorMap->ColorCount; ++i)
      d.palette.push_back({gif->SColorMap->Colors[i].Red, gif->SColorMap->Colors[i].Green,
                           gif->SColorMap->Colors[i].Blue});
  std::vector<std::uint8_t> canvas(size_t(d.width) * d.height * 3, 0);
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& img = gif->SavedImages[i];
    GraphicsControlBlock gcb{};
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    DGifSavedExtensionToGCB(gif, i, &gcb);
    d.delays.push_back(gcb.DelayTime);
    d.localMaps = d.localMaps || img.ImageDesc.ColorMap != nullptr;
    for (int k = 0; k < img.ExtensionBlockCount; ++k) {
      const ExtensionBlock& e = img.ExtensionBlocks[k];
      if (e.Function == APPLICATION_EXT_FUNC_CODE && e.ByteCount == 11 &&
          std::string((char*)e.Bytes, 11) == "NETSCAPE2.0" && k + 1 < img.ExtensionBlockCount &&
          img.ExtensionBlocks[k + 1].ByteCount == 3)
        d.loopCount = img.ExtensionBlocks[k + 1].Bytes[1] | img.ExtensionBlocks[k + 1].Bytes[2]
                                                                << 8;
    }
    const ColorMapObject* map = img.ImageDesc.ColorMap ? img.ImageDesc.ColorMap : gif->SColorMap;
    for (int y = 0; y < img.ImageDesc.Height; ++y)
      for (int x = 0; x < img.ImageDesc.Width; ++x) {
        int idx = img.RasterBits[y * img.ImageDesc.Width + x];
        if (idx == gcb.TransparentColor) continue;
        size_t o = (size_t(y + img.ImageDesc.Top) * d.width + x + img.ImageDesc.Left) * 3;
        canvas[o] = map->Colors[idx].Red, canvas[o + 1] = map->Colors[idx].Green,
        canvas[o + 2] = map->Colors[idx].Blue;
      }
    d.rgb.push_back(canvas);
  }
  DGifCloseFile(gif, &err);
  return d;
}

// Ground truth (mocast positions) and zero-velocity forecast (mocast predict) of one window, mm:
// [frame][joint][xyz] for the observed frames then the predicted ones.
struct Window {
  json truth, predicted;  // both inputN + outputN frames; predicted = truth while observed
  int inputN = 0;
};

Window expectedWindow(const std::string& clip, int start) {
  Window w;
  json pred = parseJson(mocast("predict --zero-velocity --json --clip " + q(data(clip)) +
                               " --start " + std::to_string(start)));
  w.inputN = pred["input_n"];
  int outN = int(pred["predicted_mm"].size());
  json pos = parseJson(
      mocast("positions " + q(data(clip)) + " --fps 25 --zero-root --y-up --json --frames " +
             std::to_string(start) + ":" + std::to_string(start + w.inputN + outN)));
  w.truth = pos["positions_mm"];
  EXPECT_EQ(w.truth.size(), size_t(w.inputN + outN)) << pos.dump().substr(0, 300);
  w.predicted = json::array();
  for (int k = 0; k < w.inputN; ++k) w.predicted.push_back(w.truth[size_t(k)]);
  for (const auto& f : pred["predicted_mm"]) w.predicted.push_back(f);
  // The forecast's ground truth must be the positions' ground truth (same frames, same axes).
  for (int k = 0; k < outN; ++k)
    for (size_t j = 0; j < pred["ground_truth_mm"][size_t(k)].size(); ++j)
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(double(pred["ground_truth_mm"][size_t(k)][j][size_t(a)]),
                    double(w.truth[size_t(w.inputN + k)][j][size_t(a)]), 0.01);
  return w;
}

// --- GIF ---------------------------------------------------------------------------------------

TEST(ExportGif, H36mWindowDecodesWithGiflibAndIdentify) {
  const std::string dir = scratchDir("export-gif");
  const std::string gif = dir + "/walk.gif", pngs = dir + "/frames";
  const std::string common =
      "--clip " + q(data(kH36m)) + " --zero-velocity --start 100 --size 480x360 ";
  CliRun r = mocast("export " + common + "--format gif --out " + q(gif));
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(mocast("export " + common + "--format png-seq --out " + q(pngs)).status, 0);
  DecodedGif d = decodeGif(gif);
  // 10 observed + 10 predicted frames at 25 fps: 4 cs each, looping forever, 480×360.
  EXPECT_EQ(d.frames, 20);
  EXPECT_EQ(d.width, 480);
  EXPECT_EQ(d.height, 360);
  EXPECT_EQ(d.loopCount, 0);
  EXPECT_FALSE(d.localMaps);
  for (int delay : d.delays) EXPECT_EQ(delay, 4);
  EXPECT_LE(fs::file_size(gif), 2u << 20);
  auto [st, ident] = shell("identify -format '%T %W %H\\n' '" + gif + "'");
  ASSERT_EQ(st, 0) << "ImageMagick identify is needed (scripts/setup installs imagemagick)";
  std::stringstream lines(ident);
  int count = 0;
  for (std::string line; std::getline(lines, line); ++count)
    EXPECT_EQ(line, "4 480 360") << "frame " << count;
  EXPECT_EQ(count, 20);
  // The reserved colours, from configs/palette.json, are in the global palette exactly.
  json pal = paletteJson();
  std::vector<std::string> reserved;
  for (const json& c : {pal["background"], pal["floor"][0], pal["floor"][1], pal["ground_truth"],
                        pal["models"]["zero-velocity"]})
    reserved.push_back(c.get<std::string>());
  for (const std::string& hex : reserved)
    EXPECT_NE(std::find(d.palette.begin(), d.palette.end(), hexBytes(hex)), d.palette.end()) << hex;
  // Every frame against the PNG render of the same frame: reserved colours kept exactly, the
  // rest close (no dithering: flat areas stay flat).
  for (int k = 0; k < d.frames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%03d.png", k);
    auto png = render::loadPng(pngs + name);
    ASSERT_TRUE(png.ok()) << name;
    double sum = 0;
    long exactMiss = 0, reservedPixels = 0;
    for (int i = 0; i < png->width * png->height; ++i) {
      const std::uint8_t* p = &png->rgba[size_t(i) * 4];
      const std::uint8_t* g = &d.rgb[size_t(k)][size_t(i) * 3];
      for (int a = 0; a < 3; ++a) sum += std::abs(int(p[a]) - int(g[a]));
      for (const std::string& hex : reserved) {
        auto c = hexBytes(hex);
        if (p[0] == c[0] && p[1] == c[1] && p[2] == c[2]) {
          ++reservedPixels;
          exactMiss += g[0] != c[0] || g[1] != c[1] || g[2] != c[2];
        }
      }
    }
    EXPECT_GT(reservedPixels, png->width * png->height / 2) << "frame " << k;
    EXPECT_EQ(exactMiss, 0) << "frame " << k;
    EXPECT_LT(sum / (3.0 * png->width * png->height), 1.5) << "frame " << k;
  }
  // The figures move: the predicted half differs from the observed half.
  EXPECT_NE(d.rgb[0], d.rgb[9]);
}

TEST(ExportGif, DelaysCarryTheRoundingAt30Fps) {
  const std::string gif = scratchDir("export-gif30") + "/walk30.gif";
  CliRun r =
      mocast("export --clip " + q(data(kH36m)) +
             " --zero-velocity --start 50 --size 160x120 --fps 30 --format gif --out " + q(gif));
  ASSERT_EQ(r.status, 0) << r.err;
  // 20 frames at 25 Hz shown at 30 fps: output frame k shows source frame floor(k·25/30).
  int expectedFrames = 0;
  while (expectedFrames * 25 / 30 < 20) ++expectedFrames;
  auto [st, ident] = shell("identify -format '%T\\n' '" + gif + "'");
  ASSERT_EQ(st, 0);
  std::vector<int> delays;
  std::stringstream lines(ident);
  for (std::string line; std::getline(lines, line);) delays.push_back(std::stoi(line));
  ASSERT_EQ(int(delays.size()), expectedFrames);
  int total = 0;
  for (size_t k = 0; k < delays.size(); ++k) {
    EXPECT_EQ(delays[k], k % 3 == 2 ? 4 : 3) << "frame " << k;  // 3 3 4: 10 cs every 3 frames
    total += delays[k];
  }
  EXPECT_EQ(total, int(std::floor(100.0 * expectedFrames / 30.0)));
}

// --- glTF --------------------------------------------------------------------------------------

// node + the pinned validator and three.js; installed here when missing. Fails, never skips.
std::string nodeChecker() {
  const std::string dir = sourceDir() + "/tests/node";
  if (shell("command -v node && command -v npm").first != 0) {
    ADD_FAILURE() << "node and npm are needed for the glTF tests (scripts/setup installs nodejs)";
    return "";
  }
  if (!fs::exists(dir + "/node_modules/gltf-validator") ||
      !fs::exists(dir + "/node_modules/three")) {
    auto [st, out] = shell("cd '" + dir + "' && flock '" + buildDir() +
                           "/npm-tests-node.lock' npm install --no-package-lock --no-audit "
                           "--no-fund --loglevel=error 2>&1");
    EXPECT_EQ(st, 0) << out;
  }
  return dir + "/check_gltf.mjs";
}

// Blender makes an armature of the parent of a skin's joints: each skin's root joints hang from a
// node of their own, a scene root, and the skinned mesh nodes are scene roots too.
void expectAnArmatureNodePerSkin(const json& doc) {
  std::map<int, int> parentOf;
  for (size_t n = 0; n < doc["nodes"].size(); ++n)
    for (int c : doc["nodes"][n].value("children", std::vector<int>())) parentOf[c] = int(n);
  std::set<int> armatures;
  for (const json& skin : doc["skins"]) {
    std::set<int> joints(skin["joints"].begin(), skin["joints"].end()), tops;
    for (int j : joints)
      if (!joints.count(parentOf.count(j) ? parentOf[j] : -1)) tops.insert(parentOf.at(j));
    ASSERT_EQ(tops.size(), 1u) << skin.dump();
    EXPECT_TRUE(armatures.insert(*tops.begin()).second) << "two skins share an armature node";
    EXPECT_EQ(parentOf.count(*tops.begin()), 0u) << "the armature node is a scene root";
  }
  for (size_t n = 0; n < doc["nodes"].size(); ++n)
    if (doc["nodes"][n].contains("skin")) EXPECT_EQ(parentOf.count(int(n)), 0u);
}

// The JSON chunk of a GLB file (glTF 2.0 §4.4: a 12-byte header, then the chunk's length and type).
json glbJson(const std::string& path) {
  std::string glb = slurp(path);
  std::uint32_t len = 0;
  if (glb.size() < 20) return json();
  std::memcpy(&len, glb.data() + 12, 4);
  return json::parse(glb.substr(20, len));
}

// The mean of predict's per-frame MPJPE.
double meanError(const json& predicted) {
  double mean = 0;
  for (double e : predicted["mpjpe_mm"]) mean += e / double(predicted["mpjpe_mm"].size());
  return mean;
}

void checkGltf(const std::string& clip, int start, const std::string& format) {
  const std::string checker = nodeChecker();
  ASSERT_FALSE(checker.empty());
  const std::string dir =
      scratchDir("export-" + format + "-" + fs::path(clip).parent_path().filename().string());
  const std::string out = dir + "/forecast." + format;
  CliRun r = mocast("export --clip " + q(data(clip)) + " --zero-velocity --start " +
                    std::to_string(start) + " --format " + format + " --out " + q(out));
  ASSERT_EQ(r.status, 0) << r.err;
  if (format == "gltf") EXPECT_TRUE(fs::exists(dir + "/forecast.bin"));
  Window w = expectedWindow(clip, start);
  json expected{{"times", json::array()},
                {"sequences", {{"ground truth", w.truth}, {"zero-velocity", w.predicted}}}};
  for (size_t k = 0; k < w.truth.size(); ++k) expected["times"].push_back(double(k) / 25.0);
  fs::path expectedPath = fs::path(dir) / "expected.json";
  std::ofstream(expectedPath) << expected.dump();
  auto [st, out2] =
      shell("node '" + checker + "' '" + out + "' '" + expectedPath.string() + "' 2>&1");
  ASSERT_EQ(st, 0) << out2;
  json rep = json::parse(out2);
  EXPECT_EQ(rep["errors"], 0) << rep["messages"].dump(1);
  EXPECT_EQ(rep["warnings"], 0) << rep["messages"].dump(1);
  EXPECT_EQ(rep["animations"], 1);
  EXPECT_EQ(rep["missing"].size(), 0u) << rep.dump();
  EXPECT_EQ(rep["compared"], 2 * w.truth.size() * w.truth[0].size());
  EXPECT_LT(double(rep["maxErrorMm"]), 1.0) << rep.dump();
  EXPECT_NEAR(double(rep["duration"]), double(w.truth.size() - 1) / 25.0, 1e-4);
  EXPECT_EQ(rep["names"], 2 * w.truth[0].size());  // every joint node kept a unique name
  // Metadata: source, model, start and the MPJPE summary, as `mocast predict` scores it.
  json doc = format == "gltf" ? json::parse(slurp(out)) : glbJson(out);
  json extras = doc["scenes"][0]["extras"];
  EXPECT_EQ(extras["source"], data(clip));
  EXPECT_EQ(extras["windowStart"], start);
  EXPECT_EQ(extras["predictionStart"], start + w.inputN);
  EXPECT_EQ(extras["sequences"][1]["name"], "zero-velocity");
  json pred = parseJson(mocast("predict --zero-velocity --json --clip " + q(data(clip)) +
                               " --start " + std::to_string(start)));
  EXPECT_NEAR(double(extras["sequences"][1]["mpjpeMm"]["mean"]), meanError(pred), 0.01);
  EXPECT_EQ(doc["materials"][1]["extras"]["legendColor"], paletteJson()["models"]["zero-velocity"]);
  EXPECT_EQ(doc["skins"].size(), 2u);
  expectAnArmatureNodePerSkin(doc);
}

TEST(ExportGltf, H36mGltfValidatesAndThreeJsMatchesTheForecast) {
  checkGltf(kH36m, 100, "gltf");
}
TEST(ExportGltf, CmuGlbValidatesAndThreeJsMatchesTheForecast) {
  checkGltf(kCmu, 40, "glb");
}

// With no model named, export shows what predict picks on the same frames before --start,
// blended with the baselines, and says why; --no-pick exports the clip alone.
TEST(ExportGltf, WithNoModelNamedItExportsPredictsPick) {
  const std::string dir = scratchDir("export-picked");
  const std::string args = "--clip " + q(data("bvh/bandai1_walk_normal_001.bvh")) + " --start 80";
  CliRun r = mocast("export " + args + " --format glb --out " + q(dir + "/picked.glb"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("picked "), std::string::npos) << r.out;
  json pred = parseJson(mocast("predict --json " + args));
  ASSERT_TRUE(pred["picked"].is_object()) << pred.dump();
  json sequences = glbJson(dir + "/picked.glb")["scenes"][0]["extras"]["sequences"];
  ASSERT_EQ(sequences.size(), 2u) << sequences.dump();
  EXPECT_EQ(sequences[1]["name"], pred["model"]);
  EXPECT_NE(pred["model"].get<std::string>().find(" (blended)"), std::string::npos);
  EXPECT_NEAR(double(sequences[1]["mpjpeMm"]["mean"]), meanError(pred), 0.01);
  CliRun alone = mocast("export " + args + " --no-pick --format glb --out " + q(dir + "/clip.glb"));
  ASSERT_EQ(alone.status, 0) << alone.err;
  EXPECT_EQ(glbJson(dir + "/clip.glb")["scenes"][0]["extras"]["sequences"].size(), 1u);
}

// Blender 3.4 (Debian's `blender`, when installed) imports each figure as an armature of its own,
// with its own action and its mesh in the legend colour under it (docs/viewer.md §4.2).
TEST(ExportGltf, BlenderGivesEachFigureItsOwnArmatureAndAction) {
  if (shell("command -v blender").first != 0) GTEST_SKIP() << "Debian's blender is not installed";
  const std::string dir = scratchDir("export-blender");
  const std::string out = dir + "/forecast.glb";
  CliRun r = mocast("export --clip " + q(data(kCmu)) + " --zero-velocity --start 40 --format glb " +
                    "--out " + q(out));
  ASSERT_EQ(r.status, 0) << r.err;
  auto [st, log] = shell("cd '" + dir + "' && timeout 300 blender -b --python '" + sourceDir() +
                         "/tests/blender/import_gltf.py' -- '" + out + "' 2>&1");
  ASSERT_EQ(st, 0) << log;
  const auto at = log.find("BLENDER-REPORT ");
  ASSERT_NE(at, std::string::npos) << log;
  json rep = json::parse(log.substr(at + 15, log.find('\n', at) - at - 15));
  ASSERT_EQ(rep["armatures"].size(), 2u) << rep.dump(1);
  std::set<std::string> actions;
  for (const json& a : rep["armatures"]) {
    EXPECT_EQ(a["bones"], 38) << a.dump();
    ASSERT_TRUE(a["action"].is_string()) << a.dump();
    actions.insert(a["action"].get<std::string>());
    EXPECT_GT(a["fcurves"].get<int>(), 38) << a.dump();
    EXPECT_EQ(a["meshes"].size(), 1u) << a.dump();
  }
  EXPECT_EQ(actions.size(), 2u) << rep.dump(1);
  EXPECT_NE(rep["armatures"][0]["colors"], rep["armatures"][1]["colors"]);
}

// --onion: `render` draws the whole horizon's ghosts into the still, `export` into GIF frames;
// glTF carries the motion itself, so it refuses the flag before writing anything.
TEST(ExportOnion, RenderAndGifDrawGhostsAndGlbRefusesTheFlag) {
  const std::string dir = scratchDir("export-onion");
  const std::string args = "--clip " + q(data(kCmu)) + " --zero-velocity --start 40 --size 320x240";
  ASSERT_EQ(mocast("render " + args + " --out " + q(dir + "/plain.png")).status, 0);
  CliRun on = mocast("render " + args + " --onion --trails --out " + q(dir + "/onion.png"));
  ASSERT_EQ(on.status, 0) << on.err;
  auto plain = render::loadPng(dir + "/plain.png"), onion = render::loadPng(dir + "/onion.png");
  ASSERT_TRUE(plain.ok() && onion.ok());
  EXPECT_GT(render::differingPixelShare(*plain, *onion, 8), 0.002);
  CliRun gif = mocast("export " + args + " --onion --format gif --out " + q(dir + "/onion.gif"));
  EXPECT_EQ(gif.status, 0) << gif.err;
  EXPECT_TRUE(fs::exists(dir + "/onion.gif"));
  CliRun glb = mocast("export " + args + " --onion --format glb --out " + q(dir + "/onion.glb"));
  EXPECT_EQ(glb.status, 2);
  EXPECT_NE(glb.err.find("error: --onion"), std::string::npos) << glb.err;
  EXPECT_NE(glb.err.find("hint:"), std::string::npos) << glb.err;
  EXPECT_FALSE(fs::exists(dir + "/onion.glb"));
  EXPECT_EQ(mocast("render " + args + " --trails --out " + q(dir + "/t.png")).status, 2);
}

// --- BVH ---------------------------------------------------------------------------------------

void checkBvh(const std::string& clip, int start) {
  const std::string out =
      scratchDir("export-bvh-" + fs::path(clip).parent_path().filename().string()) +
      "/forecast.bvh";
  CliRun r = mocast("export --clip " + q(data(clip)) + " --zero-velocity --start " +
                    std::to_string(start) + " --format bvh --out " + q(out));
  ASSERT_EQ(r.status, 0) << r.err;
  double maxDev = -1;
  auto at = r.out.find("bone-length deviation of the prediction: max ");
  ASSERT_NE(at, std::string::npos) << r.out;
  maxDev = std::stod(r.out.substr(at + 45));
  Window w = expectedWindow(clip, start);
  auto back = motion::loadClip(out);
  ASSERT_TRUE(back.ok()) << back.error().format();
  EXPECT_EQ(back->frameCount, int(w.predicted.size()));
  EXPECT_NEAR(back->frameTime, 0.04, 1e-9);
  motion::Positions p = motion::forwardKinematics(*back);
  int joints = int(w.predicted[0].size());
  ASSERT_EQ(p.joints, joints);
  double worst = 0;
  for (int f = 0; f < p.frames; ++f)
    for (int j = 0; j < joints; ++j) {
      const float* x = p.at(f, j);
      double e = std::hypot(x[0] - double(w.predicted[size_t(f)][size_t(j)][0]),
                            x[1] - double(w.predicted[size_t(f)][size_t(j)][1]),
                            x[2] - double(w.predicted[size_t(f)][size_t(j)][2]));
      worst = std::max(worst, e);
    }
  // Down a chain of at most `joints` bones, each joint is off by at most the summed deviations;
  // the printed positions are rounded to 0.001 mm.
  EXPECT_LE(worst, maxDev * joints + 0.01) << "reported deviation " << maxDev;
  EXPECT_LT(worst, 0.05) << "zero-velocity keeps the skeleton's own bone lengths";
}

TEST(ExportBvh, H36mForecastReadsBackToThePredictedPositions) {
  checkBvh(kH36m, 100);
}
TEST(ExportBvh, CmuForecastReadsBackToThePredictedPositions) {
  checkBvh(kCmu, 40);
}

// --- errors and cancelling -----------------------------------------------------------------------

TEST(ExportErrors, BadArgumentsWriteNothing) {
  const std::string c = "export --clip " + q(data(kH36m)) + " --zero-velocity ";
  expectUserError(mocast(c + "--start 10 --format webm --out a.webm"),
                  "command-line:1:0: error: unknown --format 'webm'");
  expectUserError(mocast(c + "--start 10 --format gif --out a.png"),
                  "command-line:1:0: error: --format gif writes a .gif file; --out is 'a.png'");
  expectUserError(mocast(c + "--format gif --out a.gif"),
                  "command-line:1:0: error: --range window needs --start S");
  expectUserError(mocast(c + "--start 10 --format glb --fps 30 --out a.glb"),
                  "command-line:1:0: error: --fps applies to gif and png-seq only");
  expectUserError(mocast(c + "--start 10 --format glb --dither --out a.glb"),
                  "command-line:1:0: error: --dither applies to gif only");
  expectUserError(mocast(c + "--start 10 --format gif --fps 0.5e3 --out a.gif"),
                  "command-line:1:0: error: --fps must lie in (0, 100]");
  expectUserError(mocast(c + "--start 10 --format gif --range all --out a.gif"),
                  "command-line:1:0: error: unknown --range 'all'");
  expectUserError(
      mocast(c + "--start 10 --format gif --size 10x10 --out a.gif"),
      "command-line:1:0: error: --size '10x10' is not WIDTHxHEIGHT between 16 and 8192");
  expectUserError(mocast(c + "--start 10 --format gif --out no/such/dir/a.gif"),
                  "no/such/dir/a.gif:0:0: error: the folder no/such/dir does not exist");
  CliRun past = mocast(c + "--start 99999 --format glb --out a.glb");
  EXPECT_EQ(past.status, 2);
  EXPECT_NE(past.err.find("is past the last window start"), std::string::npos) << past.err;
  EXPECT_TRUE(past.leftInCwd.empty());
  expectUserError(
      mocast("export --clip " + q(data(kH36m)) + " --no-pick --start 10 --format bvh --out a.bvh"),
      "command-line:1:0: error: a BVH holds one prediction; this export has 0 models");
}

// --dither: a grey ramp quantised to black and white. Nearest colour alone turns each column
// all black or all white, so the mean brightness of a column jumps; Floyd–Steinberg keeps each
// column's mean near its grey. The flat white border (a palette colour) stays exact either way.
TEST(ExportGif, DitherKeepsTheMeanOfAGreyRamp) {
  const std::string dir = scratchDir("export-dither");
  render::Image ramp;
  ramp.width = 64, ramp.height = 48;
  ramp.rgba.assign(size_t(ramp.width) * ramp.height * 4, 255);
  for (int y = 4; y < ramp.height - 4; ++y)
    for (int x = 0; x < ramp.width; ++x) {
      std::uint8_t* p = ramp.pixel(x, y);
      p[0] = p[1] = p[2] = std::uint8_t(x * 4);
    }
  auto write = [&](bool dither) {
    const std::string path = dir + (dither ? "/dithered.gif" : "/plain.gif");
    app::GifWriter gif(path, ramp.width, ramp.height, {{0, 0, 0}, {255, 255, 255}}, dither);
    EXPECT_TRUE(gif.add(ramp, 4).ok());
    EXPECT_TRUE(gif.finish().ok());
    return decodeGif(path);
  };
  DecodedGif plain = write(false), dithered = write(true);
  ASSERT_EQ(plain.frames, 1);
  ASSERT_EQ(dithered.frames, 1);
  double plainWorst = 0, ditheredWorst = 0;
  for (int x = 0; x < ramp.width; ++x) {
    double plainMean = 0, ditheredMean = 0;
    for (int y = 4; y < ramp.height - 4; ++y) {
      plainMean += plain.rgb[0][(size_t(y) * ramp.width + x) * 3];
      ditheredMean += dithered.rgb[0][(size_t(y) * ramp.width + x) * 3];
    }
    plainMean /= ramp.height - 8, ditheredMean /= ramp.height - 8;
    plainWorst = std::max(plainWorst, std::fabs(plainMean - x * 4));
    ditheredWorst = std::max(ditheredWorst, std::fabs(ditheredMean - x * 4));
  }
  EXPECT_GT(plainWorst, 100.0);  // a 128 grey becomes white: the test can tell them apart
  EXPECT_LT(ditheredWorst, 40.0);
  for (int x = 0; x < ramp.width; ++x)
    for (int y : {0, 1, ramp.height - 1})
      EXPECT_EQ(dithered.rgb[0][(size_t(y) * ramp.width + x) * 3 + 1], 255) << x << "," << y;
}

TEST(ExportJob, CancelledGifLeavesNothingBehind) {
  app::ViewOptions view;
  view.clip = data(kH36m);
  view.zeroVelocity = true;
  view.start = 30;
  app::Session session;
  ASSERT_TRUE(view.openSession(session).ok());
  const std::string dir = scratchDir("export-cancel");
  for (const char* format : {"gif", "png-seq"}) {
    app::ExportRequest r;
    r.format = *app::parseExportFormat(format);
    r.out = dir + (r.format == app::ExportFormat::Gif ? "/x.gif" : "/frames");
    r.width = 64, r.height = 48;
    r.view = view.viewSettings(session);
    int calls = 0;
    auto result = app::runExport(session, r, [&](int done, int total) { return ++calls < 5; });
    ASSERT_FALSE(result.ok()) << format;
    EXPECT_EQ(result.error().what, "export cancelled");
    EXPECT_TRUE(fs::is_empty(dir)) << format << ": " << fs::directory_iterator(dir)->path();
  }
}

}  // namespace
}  // namespace mocast::testing
