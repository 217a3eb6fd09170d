// `mocast info` and `mocast positions`, run as the user runs them: the built binary as a
// subprocess. Real files are checked against the README's numbers, the library's FK and the
// numpy reference (tests/reference/fk_h36m.py); bad flags and bad files must exit 2 with the
// `FILE:LINE:COL: error: WHAT` and `hint:` lines, print nothing on stdout and write no file.
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "bvh_fixtures.h"
#include "cli_run.h"
#include "motion/bvh_reader.h"
#include "motion/expmap_reader.h"
#include "motion/fk.h"
#include "motion/load.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// docs/data.md §5.4 and §5.5, typed in: the parents of the dataset skeletons.
const std::vector<int> kH36mParents = {-1, 0,  1,  2,  3,  4,  0,  6,  7,  8,  9,
                                       0,  11, 12, 13, 14, 12, 16, 17, 18, 19, 20,
                                       19, 22, 12, 24, 25, 26, 27, 28, 27, 30};
const std::vector<int> kCmuParents = {-1, 0,  1,  2,  3,  4,  5,  0,  7,  8,  9,  10, 11,
                                      0,  13, 14, 15, 16, 17, 18, 15, 20, 21, 22, 23, 24,
                                      25, 23, 27, 15, 29, 30, 31, 32, 33, 34, 32, 36};

// --- mocast info -------------------------------------------------------------------------------

void expectJointsMatchLibrary(const json& info, const std::string& path) {
  motion::Clip clip = motion::loadClip(path).value();
  ASSERT_EQ(info["joints"].size(), size_t(clip.skeleton.jointCount()));
  for (int j = 0; j < clip.skeleton.jointCount(); ++j) {
    const motion::Joint& joint = clip.skeleton.joints[j];
    EXPECT_EQ(info["joints"][j]["name"], joint.name);
    EXPECT_EQ(info["joints"][j]["parent"], joint.parent);
    std::vector<std::string> channels;
    for (motion::Channel c : joint.channels) channels.emplace_back(motion::channelName(c));
    EXPECT_EQ(info["joints"][j]["channels"], json(channels));
  }
}

TEST(CliInfo, BvhAsTheReadmeSays) {
  const std::string path = data("bvh/cmu_01_01_playground_forward_jumps.bvh");
  json info = parseJson(mocast("info " + q(path) + " --json"));
  EXPECT_EQ(info["format"], "bvh");
  EXPECT_EQ(info["frames"], 2752);
  EXPECT_EQ(info["fps"], 120.0);
  EXPECT_EQ(info["channels"], 96);
  EXPECT_EQ(info["joints"][0]["name"], "Hips");
  EXPECT_EQ(info["joints"][0]["parent"], -1);
  EXPECT_EQ(info["joints"][0]["channels"],
            json({"Xposition", "Yposition", "Zposition", "Zrotation", "Yrotation", "Xrotation"}));
  int withChannels = 0;
  for (auto& j : info["joints"]) withChannels += !j["channels"].empty();
  EXPECT_EQ(withChannels, 31);
  EXPECT_EQ(info["units"]["guess"], "cmu");
  expectJointsMatchLibrary(info, path);
}

TEST(CliInfo, BandaiWarnsAboutNonRootPositions) {
  json info = parseJson(mocast("info " + q(data("bvh/bandai1_dash_active_001.bvh")) + " --json"));
  EXPECT_EQ(info["frames"], 85);
  EXPECT_EQ(info["fps"], 30.0);
  EXPECT_EQ(info["channels"], 132);
  ASSERT_EQ(info["warnings"].size(), 1u);
  EXPECT_NE(info["warnings"][0]["message"].get<std::string>().find("non-root joints"),
            std::string::npos);
}

TEST(CliInfo, H36m) {
  const std::string path = data("h36m/S5/walking_1.txt");
  json info = parseJson(mocast("info " + q(path) + " --json"));
  EXPECT_EQ(info["format"], "h36m");
  EXPECT_EQ(info["frames"], 3000);  // data README
  EXPECT_EQ(info["fps"], 50.0);
  EXPECT_EQ(info["channels"], 99);
  ASSERT_EQ(info["joints"].size(), 32u);
  for (int j = 0; j < 32; ++j) EXPECT_EQ(info["joints"][j]["parent"], kH36mParents[j]) << j;
  EXPECT_EQ(info["joints"][0]["channels"],
            json({"Xposition", "Yposition", "Zposition", "Xexpmap", "Yexpmap", "Zexpmap"}));
  EXPECT_EQ(info["joints"][2]["name"], "RightLeg");
  EXPECT_EQ(info["units"]["guess"], "mm");
  expectJointsMatchLibrary(info, path);
}

TEST(CliInfo, Cmu) {
  const std::string path = data("cmu/test/walking/walking_1.txt");
  json info = parseJson(mocast("info " + q(path) + " --json"));
  EXPECT_EQ(info["format"], "cmu");
  EXPECT_EQ(info["channels"], 117);
  EXPECT_EQ(info["fps"], 120.0);
  EXPECT_EQ(info["fps_estimated"], true);
  ASSERT_EQ(info["joints"].size(), 38u);
  for (int j = 0; j < 38; ++j) EXPECT_EQ(info["joints"][j]["parent"], kCmuParents[j]) << j;
  expectJointsMatchLibrary(info, path);
}

TEST(CliInfo, TextOutput) {
  CliRun r = mocast("info " + q(data("bvh/bandai1_dash_active_001.bvh")));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("  format    bvh\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  frames    85 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("joint_Root"), std::string::npos);
  EXPECT_TRUE(r.leftInCwd.empty());
}

// A checkpoint folder: the model, and the true rate of its frames, which a BVH clip is resampled
// to (60 Hz for LTD's every second CMU frame, 24 Hz for every fifth), its padding, beside its
// test average.
TEST(CliInfo, ACheckpointFolderSaysWhatItIsAndTheRateOfItsFrames) {
  const std::string dir = sourceDir() + "/assets/checkpoints/";
  json ltd = parseJson(mocast("info " + q(dir + "ltd-cmu-3d-10-25") + " --json"));
  EXPECT_EQ(ltd["name"], "ltd-cmu-3d-10-25");
  EXPECT_EQ(ltd["frame_step"], 2);
  EXPECT_DOUBLE_EQ(ltd["frames_hz"].get<double>(), 60.0);
  json at24 = parseJson(mocast("info " + q(dir + "extra/ltd-cmu-24hz-3d-10-25") + " --json"));
  EXPECT_EQ(at24["frame_step"], 5);
  EXPECT_DOUBLE_EQ(at24["frames_hz"].get<double>(), 24.0);
  CliRun text = mocast("info " + q(dir + "extra/ltd-cmu-24hz-3d-10-25"));
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("resampled to 24 Hz"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("test average (ltd8): 83 ms "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("padding: last-frame"), std::string::npos) << text.out;
  // The shipped CMU Dense-GCN is padded at constant velocity (its meta.json's hyper.padding).
  CliRun dense = mocast("info " + q(dir + "dense-cmu-3d-10-25"));
  EXPECT_NE(dense.out.find("padding: constant-velocity"), std::string::npos) << dense.out;
}

TEST(CliInfo, HelpAndVersion) {
  EXPECT_EQ(mocast("info --help").status, 0);
  CliRun v = mocast("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("mocast"), std::string::npos);
}

// --- mocast positions ------------------------------------------------------------------------

// Largest gap between CLI JSON positions and a library Positions (frames as listed by the CLI).
double gapToLibrary(const json& out, const motion::Positions& p) {
  double worst = 0;
  EXPECT_EQ(out["frames"].size(), size_t(p.frames));
  for (size_t k = 0; k < out["frames"].size() && int(k) < p.frames; ++k) {
    EXPECT_EQ(out["frames"][k].get<int>(), p.frameIndex[k]);
    for (int j = 0; j < p.joints; ++j)
      for (int a = 0; a < 3; ++a)
        worst = std::max(
            worst, std::fabs(out["positions_mm"][k][j][a].get<double>() - p.at(int(k), j)[a]));
  }
  return worst;
}

TEST(CliPositions, BvhEveryFrameMatchesTheLibrary) {
  const std::string path = data("bvh/bandai1_dash_active_001.bvh");
  json out = parseJson(mocast("positions " + q(path) + " --json"));
  motion::Clip clip = motion::loadClip(path).value();
  motion::Positions p = motion::forwardKinematics(clip);
  EXPECT_EQ(out["fps"], 30.0);
  EXPECT_EQ(out["joint_names"], json(clip.skeleton.names()));
  ASSERT_EQ(out["positions_mm"].size(), 85u);
  ASSERT_EQ(out["positions_mm"][0].size(), size_t(clip.skeleton.jointCount()));
  ASSERT_EQ(out["positions_mm"][0][0].size(), 3u);
  EXPECT_LT(gapToLibrary(out, p), 1e-3);  // printed to 1e-4 mm; positions up to a few metres
}

TEST(CliPositions, BvhAddPolicyAndSkippedFrames) {
  const std::string path = data("bvh/bandai1_walk_normal_001.bvh");
  json out = parseJson(mocast("positions " + q(path) +
                              " --json --non-root-positions add --skip-frames 5 --frames 0:3"));
  motion::LoadOptions o;
  o.nonRootPositions = motion::NonRootPositions::Add;
  o.skipFrames = 5;
  motion::FkOptions fk;
  fk.nonRootPositions = motion::NonRootPositions::Add;
  fk.frames = {0, 3, 1};
  motion::Positions p = motion::forwardKinematics(motion::loadClip(path, o).value(), fk);
  EXPECT_LT(gapToLibrary(out, p), 1e-3);
}

json referencePositions(const std::string& file, const std::string& dataset,
                        const std::string& frames) {
  std::string cmd = "/usr/bin/python3 '" + sourceDir() + "/tests/reference/fk_h36m.py' '" + file +
                    "' --dataset " + dataset + " --frames " + frames;
  std::FILE* p = ::popen(cmd.c_str(), "r");
  std::string text;
  char buf[65536];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  EXPECT_EQ(::pclose(p), 0) << cmd;
  return json::parse(text);
}

double gapToReference(const json& out, const json& ref) {
  double worst = 0;
  EXPECT_EQ(out["frames"], ref["frames"]);
  for (size_t k = 0; k < ref["frames"].size() && k < out["positions_mm"].size(); ++k)
    for (size_t j = 0; j < ref["positions_mm"][k].size(); ++j)
      for (int a = 0; a < 3; ++a)
        worst = std::max(worst, std::fabs(out["positions_mm"][k][j][a].get<double>() -
                                          ref["positions_mm"][k][j][a].get<double>()));
  return worst;
}

TEST(CliPositions, H36mAt25HzAgainstTheNumpyReference) {
  const std::string path = data("h36m/S5/walking_1.txt");
  json out =
      parseJson(mocast("positions " + q(path) + " --fps 25 --zero-root --frames 10:20:3 --json"));
  EXPECT_EQ(out["fps"], 25.0);
  EXPECT_EQ(out["frames"], json({10, 13, 16, 19}));  // END exclusive, at 25 Hz
  ASSERT_EQ(out["positions_mm"].size(), 4u);
  ASSERT_EQ(out["positions_mm"][0].size(), 32u);
  // 1e-3 mm (the FK agreement) + 5e-5 mm (the CLI prints 4 decimals).
  EXPECT_LT(gapToReference(out, referencePositions(path, "h36m", "10,13,16,19")), 1.05e-3);
}

TEST(CliPositions, H36mAtItsOwnRate) {
  // Without --fps, frames are the file's 50 Hz rows; 25 Hz frame k is 50 Hz frame 2k.
  const std::string path = data("h36m/S5/walking_1.txt");
  json native = parseJson(mocast("positions " + q(path) + " --zero-root --frames 20:21 --json"));
  json at25 =
      parseJson(mocast("positions " + q(path) + " --fps 25 --zero-root --frames 10:11 --json"));
  EXPECT_EQ(native["fps"], 50.0);
  EXPECT_EQ(native["frames"], json({20}));
  EXPECT_EQ(native["positions_mm"], at25["positions_mm"]);
  json fifty = parseJson(mocast("positions " + q(path) + " --fps 50 --frames 0:3 --json"));
  EXPECT_EQ(fifty["frames"], json({0, 1, 2}));
  motion::FkOptions fk;
  fk.frames = {0, 3, 1};
  EXPECT_LT(gapToLibrary(fifty, motion::forwardKinematics(motion::loadClip(path).value(), fk)),
            1e-3);
}

TEST(CliPositions, CmuAt25HzAgainstTheNumpyReference) {
  const std::string path = data("cmu/test/running/running_1.txt");
  // running_1 has 163 rows: 82 frames at 25 Hz (rows 0, 2, ..., 162), so END 100 is clipped.
  json out =
      parseJson(mocast("positions " + q(path) + " --fps 25 --zero-root --frames 0:100:27 --json"));
  EXPECT_EQ(out["fps"], 25.0);
  EXPECT_EQ(out["frames"], json({0, 27, 54, 81}));
  ASSERT_EQ(out["positions_mm"][0].size(), 38u);
  EXPECT_LT(gapToReference(out, referencePositions(path, "cmu", "0,27,54,81")), 1.05e-3);
}

TEST(CliPositions, FrameRangeEdges) {
  const std::string path = q(data("bvh/bandai1_dash_active_001.bvh"));  // 85 frames
  auto frames = [&](const std::string& range) {
    return parseJson(mocast("positions " + path + " --json --frames " + range))["frames"];
  };
  EXPECT_EQ(frames("5:8"), json({5, 6, 7}));
  EXPECT_EQ(frames("80:1000"), json({80, 81, 82, 83, 84}));  // END past the clip is clipped
  EXPECT_EQ(frames("::40"), json({0, 40, 80}));
  EXPECT_EQ(frames("83:"), json({83, 84}));
  EXPECT_EQ(frames("90:"), json::array());
  EXPECT_EQ(frames("7:7"), json::array());
}

TEST(CliPositions, CsvOutput) {
  CliRun r = mocast("positions " + q(data("h36m/S5/walking_1.txt")) + " --fps 25 --frames 0:2");
  ASSERT_EQ(r.status, 0) << r.err;
  std::stringstream s(r.out);
  std::vector<std::string> lines;
  for (std::string l; std::getline(s, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("frame,Hips.x,Hips.y,Hips.z,RightUpLeg.x", 0), 0u);
  EXPECT_EQ(std::count(lines[1].begin(), lines[1].end(), ','), 96);
  EXPECT_EQ(lines[2].rfind("1,", 0), 0u);
}

// --- user errors -------------------------------------------------------------------------------

TEST(CliErrors, BadFlags) {
  const std::string h36m = q(data("h36m/S5/walking_1.txt"));
  const std::string bvh = q(data("bvh/bandai1_dash_active_001.bvh"));
  const std::pair<std::string, std::string> cases[] = {
      {"info", "FILE is required"},
      {"positions", "FILE is required"},
      {"info " + bvh + " --bogus", "The following argument was not expected: --bogus"},
      {"frobnicate", "The following argument was not expected: frobnicate"},
      {"positions " + h36m + " --fps 33",
       "--fps 33 is not this clip's rate (50.000000 or the dataset's 25)"},
      {"positions " + bvh + " --fps 25", "--fps 25 is not this clip's rate (30.000000)"},
      {"positions " + h36m + " --fps abc", "Could not convert: --fps = abc"},
      {"positions " + h36m + " --frames 1:2:0", "--frames STEP must be at least 1"},
      {"positions " + h36m + " --frames a:b", "--frames 'a:b' is not START:END:STEP"},
      {"positions " + h36m + " --frames 1:2:3:4", "--frames '1:2:3:4' is not START:END:STEP"},
      {"positions " + h36m + " --frames -1:5", "--frames '-1:5' is not START:END:STEP"},
      {"positions " + h36m + " --units parsec", "unknown unit 'parsec'"},
      {"info " + bvh + " --up w", "unknown up axis 'w'"},
      {"info " + bvh + " --non-root-positions sideways",
       "--non-root-positions must be replace or add"},
      {"info " + bvh + " --skip-frames -1", "--skip-frames must be 0 or more"},
      {"info " + bvh + " --source-fps -5", "--source-fps must be between 0 and 10000"},
  };
  for (const auto& [args, what] : cases) {
    SCOPED_TRACE(args);
    expectUserError(mocast(args), "command-line:1:0: error: " + what);
  }
}

TEST(CliErrors, FilesThatCannotBeRead) {
  const std::string dir = scratchDir("cli-unreadable");
  expectUserError(mocast("info " + q(dir + "/missing.bvh")),
                  dir + "/missing.bvh:0:0: error: cannot open file: No such file or directory");
  expectUserError(mocast("positions " + q(dir)), dir + ":0:0: error: is a directory, not a file");
  std::ofstream(dir + "/notes.dat") << "just words\n";
  expectUserError(mocast("info " + q(dir + "/notes.dat")),
                  dir + "/notes.dat:1:1: error: unknown clip format");
}

// Every malformed case of the motion tests, through the CLI: the printed error is exactly the
// library's (file, line, column, text and hint).
TEST(CliErrors, EveryMalformedFile) {
  const std::string dir = scratchDir("cli-malformed");
  for (const MalformedCase& c : malformedCases()) {
    SCOPED_TRACE(c.name);
    const std::string path = dir + "/" + c.name + "." + c.ext;
    std::ofstream(path, std::ios::binary) << c.text;
    auto t0 = std::chrono::steady_clock::now();
    CliRun r = mocast("info " + q(path));
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
    auto clip = c.ext == "bvh" ? motion::parseBvh(path, c.text) : motion::parseExpmap(path, c.text);
    ASSERT_FALSE(clip.ok());
    expectUserError(r, path + ":" + std::to_string(c.line) + ":" + std::to_string(c.col) +
                           ": error: " + c.what);
    EXPECT_EQ(r.err, clip.error().format() + "\n");
  }
  // positions and --json report the same way.
  const std::string path = dir + "/row_short.bvh";
  expectUserError(mocast("positions " + q(path) + " --json"),
                  path + ":19:16: error: motion row has 8 values, expected 9");
}

TEST(CliErrors, HugeFramesClaimStaysSmall) {
  // Under a 512 MB address-space limit a 2e9-frame claim on a 2-row file must still work.
  const std::string dir = scratchDir("cli-claim");
  const std::string path = dir + "/claim.bvh";
  std::ofstream(path, std::ios::binary) << baseWith("Frames: 2", "Frames: 2000000000");
  CliRun info = mocast("info " + q(path) + " --json", "ulimit -v 524288;");
  json j = parseJson(info);
  EXPECT_EQ(j["frames"], 2);
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_EQ(j["warnings"][0]["message"], "Frames: says 2000000000 but the file has 2 rows");
  json p = parseJson(mocast("positions " + q(path) + " --json", "ulimit -v 524288;"));
  EXPECT_EQ(p["frames"], json({0, 1}));
}

// --- joint maps: info --map, predict on BVH clips
// -------------------------------------------------

namespace mapped {

TEST(CliJointMaps, InfoMapNamesTheDetectedMapOfEachSet) {
  json j =
      parseJson(mocast("info " + q(data("bvh/bandai1_walk_normal_001.bvh")) + " --map --json"));
  ASSERT_TRUE(j.contains("joint_maps"));
  EXPECT_EQ(j["joint_maps"]["h36m-22"]["map"], "bandai-h36m-22");
  EXPECT_EQ(j["joint_maps"]["cmu-25"]["map"], "bandai-cmu-25");
  for (const char* set : {"h36m-22", "cmu-25"}) {
    EXPECT_EQ(j["joint_maps"][set]["covered"], j["joint_maps"][set]["required"]);
    EXPECT_EQ(j["joint_maps"][set]["targets"]["LeftLeg"], "LowerLeg_L");
  }
  // One map by name: only its joint set is shown.
  json one = parseJson(
      mocast("info " + q(data("bvh/bandai1_walk_normal_001.bvh")) + " --map bandai-cmu-25 --json"));
  EXPECT_EQ(one["joint_maps"].size(), 1u);
  CliRun text =
      mocast("info " + q(data("bvh/cmu_102_01_basketball_right_wide_turn.bvh")) + " --map");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("joint map for h36m-22: asf-h36m-22"), std::string::npos) << text.out;
}

// --map structure asks for the binding by structure even where a shipped map covers the clip: it
// finds the same leg joints the shipped map names, and marks the finger tips it synthesized.
TEST(CliJointMaps, InfoMapStructureBindsEverySetByStructure) {
  json j = parseJson(
      mocast("info " + q(data("bvh/bandai1_walk_normal_001.bvh")) + " --map structure --json"));
  ASSERT_TRUE(j.contains("joint_maps")) << j.dump();
  for (const char* set : {"h36m-22", "cmu-25"}) {
    EXPECT_EQ(j["joint_maps"][set]["map"], std::string("structure-") + set);
    EXPECT_TRUE(j["joint_maps"][set]["by_structure"].get<bool>());
    EXPECT_EQ(j["joint_maps"][set]["targets"]["LeftLeg"], "LowerLeg_L");
    EXPECT_FALSE(j["joint_maps"][set]["synthesized"].empty());
  }
}

// A skeleton no shipped map covers is bound by its structure (docs/viewer.md §3.6) and predicted;
// a map forced with --map still names the joints it cannot find.
TEST(CliJointMaps, ClipNoShippedMapCoversIsBoundByStructure) {
  std::string renamed = slurp(data("bvh/cmu_131_01_mj_style_start_walk_stop.bvh"));
  size_t at = renamed.find("JOINT LeftKnee");
  ASSERT_NE(at, std::string::npos);
  renamed.replace(at, 14, "JOINT LeftShin");
  const std::string path = scratchDir("cli-unmapped") + "/renamed.bvh";
  std::ofstream(path, std::ios::binary) << renamed;
  json j = parseJson(mocast("predict --zero-velocity --clip " + q(path) + " --start 0 --json"));
  EXPECT_EQ(j["map"], "structure-cmu-25");
  ASSERT_TRUE(j.contains("mpjpe_mm"));
  // info --map says how: found by structure, with the joints it synthesized.
  json info = parseJson(mocast("info " + q(path) + " --map --json"));
  EXPECT_TRUE(info["joint_maps"]["cmu-25"]["by_structure"].get<bool>());
  EXPECT_EQ(info["joint_maps"]["cmu-25"]["targets"]["LeftLeg"], "LeftShin");
  EXPECT_EQ(j["mpjpe_mm"].size(), j["frames"].size());
  CliRun forced =
      mocast("predict --zero-velocity --clip " + q(path) + " --start 0 --map cgspeed-cmu-25");
  EXPECT_EQ(forced.status, 2);
  EXPECT_TRUE(forced.out.empty());
  EXPECT_EQ(forced.err.rfind(path + ":0:0: error: no joint map covers this skeleton", 0), 0u)
      << forced.err;
  EXPECT_NE(forced.err.find("missing LeftLeg"), std::string::npos) << forced.err;
  EXPECT_NE(forced.err.find("\nhint: "), std::string::npos) << forced.err;
  // A map name that does not exist.
  CliRun bad = mocast("predict --zero-velocity --clip " +
                      q(data("bvh/bandai1_walk_normal_001.bvh")) + " --start 0 --map nosuchmap");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("no joint map 'nosuchmap' for cmu-25"), std::string::npos) << bad.err;
}

// Zero-velocity on a BVH clip through its map: the ground truth is the clip's own FK (mm, Y up) at
// its own rate, and a still figure's error grows over the horizon from near zero.
TEST(CliJointMaps, PredictOnABvhClip) {
  const std::string path = data("bvh/bandai1_walk_normal_001.bvh");
  json j = parseJson(mocast("predict --zero-velocity --clip " + q(path) + " --start 20 --json"));
  ASSERT_TRUE(j.contains("mpjpe_mm"));
  EXPECT_EQ(j["map"], "bandai-cmu-25");
  EXPECT_EQ(j["fps"], 30.0);
  EXPECT_EQ(j["model_fps"], 60.0);
  motion::Clip clip = motion::loadClip(path).value();
  motion::FkOptions fk;
  fk.yUp = true;
  motion::Positions truth = motion::forwardKinematics(clip, fk);
  const auto& frames = j["frames"];
  ASSERT_GT(frames.size(), 5u);
  EXPECT_EQ(frames[0], 20 + j["input_n"].get<int>());
  for (size_t t = 0; t < frames.size(); ++t)
    for (int k = 0; k < truth.joints; ++k)
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(j["ground_truth_mm"][t][k][a].get<double>(),
                    truth.at(frames[t].get<int>(), k)[a], 2e-3);
  const auto& e = j["mpjpe_mm"];
  EXPECT_LT(e[0].get<double>(), e[e.size() - 1].get<double>());
  EXPECT_GT(e[e.size() - 1].get<double>(), 10.0);  // a walking figure moves within the horizon
}

// eval --clips scores clips side by side, one per thread: the scores and their order are those
// of one clip at a time.
TEST(CliEvalClips, ClipsScoredSideBySideGiveTheScoresOfOneAtATimeInTheirOrder) {
  const std::vector<std::string> clips = {data("bvh/bandai1_dash_active_001.bvh"),
                                          data("bvh/cmu_02_03_run_jog_daz165.bvh"),
                                          data("bvh/bandai-dataset-1/dataset-1_bow_old_001.bvh")};
  const std::string checkpoint =
      envOr("MOCAST_HOME", sourceDir()) + "/assets/checkpoints/ltd-h36m-3d-10-10";
  std::string args = "eval --json --checkpoint " + q(checkpoint) + " --clips";
  for (const std::string& c : clips) args += " " + q(c);
  json alone = parseJson(mocast(args + " --threads 1"));
  json together = parseJson(mocast(args + " --threads 3"));
  ASSERT_EQ(alone["clips"].size(), clips.size());
  for (size_t i = 0; i < clips.size(); ++i) EXPECT_EQ(together["clips"][i]["clip"], clips[i]);
  EXPECT_EQ(alone, together);
}

// --pick blends the pick with the baselines and says so; --no-blend shows the same model alone,
// whose score is the blended report's model_alone_mm.
TEST(CliEvalClips, ThePickIsBlendedWithTheBaselinesUnlessAskedNotTo) {
  const std::string clip = q(data("bvh/bandai-dataset-1/dataset-1_guide_sad_001.bvh"));
  json blended = parseJson(mocast("eval --json --pick --clips " + clip))["picked"][0];
  json alone = parseJson(mocast("eval --json --pick --no-blend --clips " + clip))["picked"][0];
  EXPECT_EQ(blended["picked"], alone["picked"]);
  ASSERT_TRUE(blended["blend"].is_string()) << blended.dump();
  EXPECT_NE(blended["why"].get<std::string>().find("blended with the baselines"), std::string::npos)
      << blended["why"];
  EXPECT_TRUE(alone["blend"].is_null()) << alone.dump();
  EXPECT_EQ(alone["why"].get<std::string>().find("blended"), std::string::npos) << alone["why"];
  EXPECT_DOUBLE_EQ(alone["mean_mm"].get<double>(), alone["model_alone_mm"].get<double>());
  EXPECT_DOUBLE_EQ(blended["model_alone_mm"].get<double>(), alone["mean_mm"].get<double>());
  EXPECT_NE(blended["mean_mm"].get<double>(), alone["mean_mm"].get<double>());
  EXPECT_DOUBLE_EQ(blended["zero_velocity_mm"].get<double>(),
                   alone["zero_velocity_mm"].get<double>());
}

// `predict` with no model named picks on the frames before --start: at the clip's half, the same
// past as `eval --pick`, so the same model and blend. The forecast shown is the blend, and
// --no-blend shows the same model alone.
TEST(CliPredict, ThePickIsTheEvalPickOnTheSamePastAndIsBlended) {
  const std::string path = data("bvh/bandai-dataset-1/dataset-1_guide_sad_001.bvh");
  std::ifstream in(path);
  int frames = 0;
  for (std::string word; in >> word;)
    if (word == "Frames:" && (in >> frames)) break;
  ASSERT_GT(frames, 40);
  const std::string start = std::to_string(frames / 2);
  json eval = parseJson(mocast("eval --json --pick --clips " + q(path)))["picked"][0];
  json blended = parseJson(mocast("predict --json --clip " + q(path) + " --start " + start));
  json alone =
      parseJson(mocast("predict --json --no-blend --clip " + q(path) + " --start " + start));
  const std::string name = eval["picked"];
  // The checkpoint folder, or the folders of an averaged pick joined by " + " (§3.9).
  std::string folders = blended["picked"]["checkpoint"], names;
  for (size_t at = 0, join; at < folders.size(); at = join + 3) {
    join = std::min(folders.find(" + ", at), folders.size());
    names += (names.empty() ? "" : " + ") +
             std::filesystem::path(folders.substr(at, join - at)).filename().string();
  }
  EXPECT_EQ(names, name) << blended["picked"];
  EXPECT_EQ(blended["model"], name + " (blended)");
  EXPECT_EQ(blended["picked"]["blend"], eval["blend"]);
  EXPECT_EQ(alone["model"], eval["picked"]);
  EXPECT_TRUE(alone["picked"]["blend"].is_null()) << alone["picked"];
  EXPECT_EQ(alone["picked"]["checkpoint"], blended["picked"]["checkpoint"]);
  EXPECT_NE(alone["predicted_mm"], blended["predicted_mm"]);
  EXPECT_EQ(alone["ground_truth_mm"], blended["ground_truth_mm"]);
}

// A joint above the hips that no model joint stands for (joint_Root, which walks under the hips
// in four short bandai-dataset-1 clips) is not predicted: in the forecast it stands where the file
// puts it, as `positions` (the file's own forward kinematics) gives it, not where it was last seen.
TEST(CliPredict, AJointAboveTheHipsMovesWithTheTrueRoot) {
  const std::string path = data("bvh/bandai-dataset-1/dataset-1_walk_normal_002.bvh");
  const std::string checkpoint = sourceDir() + "/assets/checkpoints/ltd-h36m-3d-10-10";
  json p = parseJson(
      mocast("predict --json --checkpoint " + q(checkpoint) + " --clip " + q(path) + " --start 0"));
  json truth = parseJson(mocast("positions --y-up --json " + q(path)));
  ASSERT_EQ(truth["joint_names"][0], "joint_Root");
  const auto& frames = p["frames"];
  ASSERT_GE(frames.size(), 10u);
  auto rootAt = [&](const json& pose) {
    return glm::dvec3(pose[0][0].get<double>(), pose[0][1].get<double>(), pose[0][2].get<double>());
  };
  const json& rows = truth["positions_mm"];
  const int first = frames[0], last = frames[frames.size() - 1];
  // The test means something only if the root walks within the horizon.
  ASSERT_GT(glm::length(rootAt(rows[size_t(last)]) - rootAt(rows[size_t(first - 1)])), 100.0);
  for (size_t t = 0; t < frames.size(); ++t) {
    const glm::dvec3 want = rootAt(rows[frames[t].get<size_t>()]);
    EXPECT_LT(glm::length(rootAt(p["predicted_mm"][t]) - want), 0.01) << "frame " << frames[t];
  }
}

// A CMU text clip opens at the step of the model that sees it: the 24 Hz LearnTraj (every fifth
// row of the 120 Hz file) forecasts rows 5f, checked against `positions` at the file's own rate,
// and beats holding the last observed row. Scored beside a model of another step, the second is
// left out with the reason.
TEST(CliPredict, ACmuClipIsSeenAtTheStepOfItsModel) {
  const std::string clip = data("cmu/test/walking/walking_1.txt");
  const std::string model = sourceDir() + "/assets/checkpoints/extra/ltd-cmu-24hz-3d-10-25";
  json p = parseJson(
      mocast("predict --json --checkpoint " + q(model) + " --clip " + q(clip) + " --start 3"));
  json rows = parseJson(mocast("positions --zero-root --json " + q(clip)))["positions_mm"];
  const int lastObserved = 3 + p["input_n"].get<int>() - 1;
  double modelError = 0, holdError = 0;
  const auto& frames = p["frames"];
  ASSERT_GE(frames.size(), 10u);
  for (size_t t = 0; t < frames.size(); ++t) {
    const int f = frames[t];
    EXPECT_EQ(f, lastObserved + 1 + int(t));
    const json& truth = rows[size_t(5 * f)];
    const json& held = rows[size_t(5 * lastObserved)];
    double hold = 0;
    for (size_t j = 0; j < truth.size(); ++j) {
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(p["ground_truth_mm"][t][j][a].get<double>(), truth[j][a].get<double>(), 0.01);
        const double d = held[j][a].get<double>() - truth[j][a].get<double>();
        d2 += d * d;
      }
      hold += std::sqrt(d2);
    }
    holdError += hold / double(truth.size());
    modelError += p["mpjpe_mm"][t].get<double>();
  }
  EXPECT_LT(modelError, holdError);
  const std::string other = sourceDir() + "/assets/checkpoints/ltd-cmu-3d-10-25";
  json both = parseJson(mocast("eval --json --clips " + q(clip) + " --checkpoint " + q(model) +
                               " --checkpoint " + q(other)))["clips"][0];
  EXPECT_DOUBLE_EQ(both["fps"].get<double>(), 24.0);
  EXPECT_NE(both["models"][1]["skipped"].get<std::string>().find("every second frame"),
            std::string::npos)
      << both["models"][1];
}

// A clip too short to judge the models on is still picked for, by rate: the model whose frames
// are nearest the clip's rate (read here from the file's own Frame Time), among those that can
// forecast it. Having seen none of the clip, it is scored on all its windows: the same error and
// windows as scoring that model on the clip alone.
TEST(CliEvalClips, AClipTooShortToJudgeOnIsPickedByRateAndScoredWhole) {
  const std::string path = data("bvh/bandai-dataset-1/dataset-1_walk_normal_002.bvh");
  std::ifstream in(path);
  double frameTime = 0;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("Frame Time:", 0) == 0) frameTime = std::stod(line.substr(11));
  ASSERT_GT(frameTime, 0.0);
  const double clipFps = 1.0 / frameTime;
  json picked = parseJson(mocast("eval --json --pick --clips " + q(path)))["picked"][0];
  ASSERT_FALSE(picked.contains("skipped")) << picked.dump();
  EXPECT_EQ(picked["picked_on"], "rate") << picked.dump();
  EXPECT_TRUE(picked["blend"].is_null()) << picked.dump();
  json all = parseJson(mocast("eval --json --clips " + q(path)))["clips"][0];
  const json* chosen = nullptr;
  double nearest = 1e9;
  for (const json& m : all["models"]) {
    if (m["baseline"].get<bool>() || !m["skipped"].get<std::string>().empty()) continue;
    const double off = std::fabs(std::log(m["model_fps"].get<double>() / clipFps));
    nearest = std::min(nearest, off);
    if (m["model"] == picked["picked"]) chosen = &m;
  }
  ASSERT_NE(chosen, nullptr) << picked.dump();
  EXPECT_DOUBLE_EQ(std::fabs(std::log((*chosen)["model_fps"].get<double>() / clipFps)), nearest);
  json alone = parseJson(mocast("eval --json --clips " + q(path) + " --checkpoint " +
                                q((*chosen)["source"].get<std::string>())))["clips"][0];
  EXPECT_EQ(picked["windows"], alone["windows"]);
  EXPECT_NEAR(picked["mean_mm"].get<double>(), alone["models"][0]["mean_mm"].get<double>(), 1e-9);
  // Where no candidate can forecast the clip at all (siMLPe observes 2 s), the clip is skipped
  // with the reason, and the run goes on.
  const std::string simlpe = sourceDir() + "/assets/checkpoints/simlpe-h36m-3d-50-25";
  CliRun none = mocast("eval --json --pick --clips " + q(path) + " --checkpoint " + q(simlpe));
  ASSERT_EQ(none.status, 0) << none.err;
  const json skipped = parseJson(none)["picked"][0];
  EXPECT_NE(skipped.value("skipped", "").find("too short"), std::string::npos) << skipped.dump();
}

// A dataset model is not scored on its own training data: an H3.6M file of a subject its meta.json
// says it trained on (siMLPe's source names the authors' subjects), or a file of CMU's train
// folder. The test subject's and test folder's files are scored.
TEST(CliEvalClips, ADatasetModelIsLeftOutOfItsOwnTrainingClips) {
  const std::string dir = sourceDir() + "/assets/checkpoints/";
  const json ltd = json::parse(slurp(dir + "ltd-h36m-3d-10-10/meta.json"));
  const int subject = ltd["training"]["config"]["train_subjects"][0];
  const std::string trained = data("h36m/S" + std::to_string(subject) + "/walking_1.txt");
  auto models = [&](const std::string& clip, const std::string& checkpoints) {
    return parseJson(mocast("eval --json --clips " + q(clip) + checkpoints))["clips"][0]["models"];
  };
  const std::string h36m = " --checkpoint " + q(dir + "ltd-h36m-3d-10-10") + " --checkpoint " +
                           q(dir + "simlpe-h36m-3d-50-25");
  json seen = models(trained, h36m);
  for (int m = 0; m < 2; ++m)
    EXPECT_NE(seen[m]["skipped"].get<std::string>().find("trained on subject S" +
                                                         std::to_string(subject)),
              std::string::npos)
        << seen[m].dump();
  json unseen = models(data("h36m/S5/walking_1.txt"), h36m);
  for (int m = 0; m < 2; ++m) EXPECT_EQ(unseen[m]["skipped"], "") << unseen[m].dump();
  const std::string cmu = " --checkpoint " + q(dir + "ltd-cmu-3d-10-25");
  EXPECT_NE(
      models(data("cmu/train/walking/walking_1.txt"), cmu)[0]["skipped"].get<std::string>().find(
          "trained on CMU's training clips"),
      std::string::npos);
  EXPECT_EQ(models(data("cmu/test/walking/walking_1.txt"), cmu)[0]["skipped"], "");
}

// A dataset clip is picked on the first half of the frames the models see (every second frame of
// the file), not of the file's rows: S5 walking_1 has 3,000 rows, so 1,500 frames, judged before
// frame 750 and scored after it. Counted here from the file itself.
TEST(CliEvalClips, ADatasetClipIsPickedOnTheFirstHalfOfItsModelFrames) {
  const std::string clip = data("h36m/S5/walking_1.txt");
  std::ifstream in(clip);
  int rows = 0;
  for (std::string line; std::getline(in, line);) rows += !line.empty();
  const int half = (rows + 1) / 2 / 2;
  json picked = parseJson(mocast("eval --json --pick --clips " + q(clip)))["picked"][0];
  ASSERT_FALSE(picked.contains("skipped")) << picked.dump();
  EXPECT_NE(picked["why"].get<std::string>().find("before frame " + std::to_string(half) + " "),
            std::string::npos)
      << picked["why"];
  EXPECT_TRUE(picked["beats_both"].get<bool>()) << picked.dump();
}

}  // namespace mapped

}  // namespace
}  // namespace mocast::testing
