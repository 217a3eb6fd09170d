// Every file in the shared data folder (docs/data.md §7) parses, with the frame, joint and channel
// counts that docs/data.md §7 gives, and forward kinematics keeps every bone at its rest length on
// every frame of every clip. A missing data folder fails (sharedData() adds a failure), it never
// skips.
#include <fstream>
#include <set>
#include <sstream>

#include "motion/units.h"
#include "motion_test_util.h"

namespace mocast::testing {
namespace {

using motion::Format;
using motion::NonRootPositions;

// Lines holding something other than whitespace: counted here from the raw bytes, apart from
// the reader, as the number of frames an exp-map file must give.
int nonEmptyLines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int n = 0;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) ++n;
  return n;
}

std::set<std::string> stems(const std::vector<std::string>& paths) {
  std::set<std::string> out;
  for (auto& p : paths) out.insert(stem(p));
  return out;
}

TEST(RealData, FolderHoldsWhatTheReadmeLists) {
  const std::string data = sharedData();
  EXPECT_EQ(readmeTableBvhFiles().size(), 11u);
  EXPECT_EQ(filesUnder(data + "/bvh/bandai-dataset-1", ".bvh").size(), 167u);
  EXPECT_EQ(filesUnder(data + "/h36m/S5", ".txt").size(), 24u);
  EXPECT_EQ(filesUnder(data + "/h36m/S1", ".txt").size(), 30u);
  EXPECT_EQ(filesUnder(data + "/h36m/S6", ".txt").size(), 30u);
  EXPECT_EQ(filesUnder(data + "/h36m/S8", ".txt").size(), 30u);
  EXPECT_EQ(filesUnder(data + "/h36m/S9", ".txt").size(), 26u);
  EXPECT_EQ(filesUnder(data + "/cmu/train", ".txt").size(), 32u);
  EXPECT_EQ(filesUnder(data + "/cmu/test", ".txt").size(), 6u);
  std::set<std::string> s5 = stems(filesUnder(data + "/h36m/S5", ".txt"));
  for (auto& [name, frames] : readmeS5Frames()) EXPECT_TRUE(s5.count(name)) << name;
  std::set<std::string> bvh;
  for (auto& p : readmeTableBvhFiles()) bvh.insert(fileName(p));
  for (auto& [name, row] : readmeBvh()) EXPECT_TRUE(bvh.count(name)) << name;
}

TEST(RealData, BandaiCollectionAsTheReadmeSays) {
  // README §3: 167 clips named dataset-1_<content>_<style>_<n>.bvh, "same skeleton, rate and
  // channel layout as the bandai1_* files" (22 joints, 132 channels, 30 Hz), with these contents.
  const std::map<std::string, int> contents = {
      {"walk", 28},      {"bow", 15},       {"bye", 15},        {"byebye", 15}, {"guide", 15},
      {"walk-back", 15}, {"walk-left", 15}, {"walk-right", 15}, {"dash", 14},   {"run", 14},
      {"call", 2},       {"slash", 2},      {"punch", 1},       {"respond", 1}};
  std::map<std::string, int> seen;
  for (const std::string& path : filesUnder(sharedData() + "/bvh/bandai-dataset-1", ".bvh")) {
    SCOPED_TRACE(path);
    const std::string name = stem(path);
    ASSERT_EQ(name.rfind("dataset-1_", 0), 0u);
    const size_t contentEnd = name.find('_', 10);
    ASSERT_NE(contentEnd, std::string::npos);
    ++seen[name.substr(10, contentEnd - 10)];
    motion::Clip clip = loadOrFail(path);
    EXPECT_EQ(clip.fps, 30.0);
    EXPECT_EQ(clip.skeleton.channelCount, 132);
    int joints = 0;
    for (const motion::Joint& j : clip.skeleton.joints) joints += !j.endSite;
    EXPECT_EQ(joints, 22);
    ASSERT_EQ(clip.warnings.size(), 1u);
    EXPECT_NE(clip.warnings[0].what.find("non-root joints have position channels"),
              std::string::npos);
  }
  EXPECT_EQ(seen, contents);
}

void expectExpmapClip(const std::string& path, Format format, int channels, double fps) {
  motion::Clip clip = loadOrFail(path);
  EXPECT_EQ(clip.format, format) << path;
  EXPECT_EQ(clip.skeleton.channelCount, channels) << path;
  EXPECT_EQ(clip.skeleton.jointCount(), (channels - 3) / 3) << path;
  EXPECT_EQ(clip.frameCount, nonEmptyLines(path)) << path;
  EXPECT_GT(clip.frameCount, 0) << path;
  EXPECT_EQ(clip.values.size(), size_t(clip.frameCount) * channels) << path;
  EXPECT_EQ(clip.fps, fps) << path;
  EXPECT_EQ(clip.datasetStep, 2) << path;
  EXPECT_EQ(clip.datasetFps, 25.0) << path;
  EXPECT_TRUE(clip.warnings.empty()) << path << ": " << clip.warnings[0].what;
}

TEST(RealData, H36mS5FramesAsTheReadmeSays) {
  for (const std::string& path : filesUnder(sharedData() + "/h36m/S5", ".txt")) {
    expectExpmapClip(path, Format::H36m, 99, 50.0);
    auto it = readmeS5Frames().find(stem(path));
    ASSERT_NE(it, readmeS5Frames().end()) << path << " is not in the README's S5 list";
    EXPECT_EQ(loadOrFail(path).frameCount, it->second) << path;
  }
}

TEST(RealData, H36mS1EveryFileParses) {
  for (const std::string& path : filesUnder(sharedData() + "/h36m/S1", ".txt"))
    expectExpmapClip(path, Format::H36m, 99, 50.0);
}

TEST(RealData, CmuEveryFileParses) {
  for (const std::string& path : filesUnder(sharedData() + "/cmu", ".txt")) {
    expectExpmapClip(path, Format::Cmu, 117, 120.0);
    EXPECT_TRUE(loadOrFail(path).fpsEstimated) << path;  // README: no file states its rate
  }
}

TEST(RealData, BvhCountsAsTheReadmeSays) {
  for (const std::string& path : readmeTableBvhFiles()) {
    SCOPED_TRACE(path);
    auto it = readmeBvh().find(fileName(path));
    ASSERT_NE(it, readmeBvh().end()) << "not in the README's BVH table";
    const ReadmeBvh& want = it->second;
    motion::Clip clip = loadOrFail(path);
    EXPECT_EQ(clip.format, Format::Bvh);
    EXPECT_EQ(clip.frameCount, want.frames);
    EXPECT_EQ(clip.fps, want.fps);
    EXPECT_EQ(clip.skeleton.channelCount, want.channels);
    EXPECT_EQ(clip.values.size(), size_t(want.frames) * want.channels);
    int joints = 0;
    for (const motion::Joint& j : clip.skeleton.joints) {
      joints += !j.endSite;
      if (j.endSite) EXPECT_TRUE(j.channels.empty()) << j.name;
    }
    EXPECT_EQ(joints, want.joints);
    EXPECT_EQ(clip.skeleton.roots().size(), 1u);
    // README: "the frame count in each header matches the number of motion lines, and every
    // line has as many values as the header declares channels": no other warning than the
    // non-root position notice on the Bandai files (6 channels on every joint).
    bool bandai = isBandaiClip(path);
    ASSERT_EQ(clip.warnings.size(), bandai ? 1u : 0u);
    if (bandai)
      EXPECT_NE(clip.warnings[0].what.find("non-root joints have position channels"),
                std::string::npos);
  }
}

TEST(RealData, BvhChannelOrdersAsTheReadmeSays) {
  // README: cgspeed is ZYX, Bandai ZXY, the DAZ files ZYX at the root and ZXY elsewhere;
  // 102_01 has lower-case names; CRLF in the bvh11 files.
  using motion::Channel;
  const std::vector<Channel> zyx = {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
  const std::vector<Channel> zxy = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  auto rotations = [](const motion::Joint& j) {
    std::vector<Channel> r;
    for (Channel c : j.channels)
      if (c >= Channel::Xrotation) r.push_back(c);
    return r;
  };
  const std::string dir = sharedData() + "/bvh/";
  motion::Clip cgspeed = loadOrFail(dir + "cmu_01_01_playground_forward_jumps.bvh");
  for (const motion::Joint& j : cgspeed.skeleton.joints)
    if (!j.endSite) EXPECT_EQ(rotations(j), zyx) << j.name;
  // The 3dsMax-friendly 131_01 mixes orders inside one file (docs/viewer.md §2.1): as many joints
  // of each order as the raw text has CHANNELS lines ending in that order.
  const std::string mixedPath = dir + "cmu_131_01_mj_style_start_walk_stop.bvh";
  std::ifstream in(mixedPath, std::ios::binary);
  std::stringstream raw;
  raw << in.rdbuf();
  auto occurrences = [&](const std::string& needle) {
    int n = 0;
    for (size_t at = raw.str().find(needle); at != std::string::npos;
         at = raw.str().find(needle, at + 1))
      ++n;
    return n;
  };
  motion::Clip mixed = loadOrFail(mixedPath);
  int zyxJoints = 0, zxyJoints = 0;
  for (const motion::Joint& j : mixed.skeleton.joints)
    zyxJoints += rotations(j) == zyx, zxyJoints += rotations(j) == zxy;
  EXPECT_EQ(zyxJoints, occurrences("Zrotation Yrotation Xrotation"));
  EXPECT_EQ(zxyJoints, occurrences("Zrotation Xrotation Yrotation"));
  EXPECT_GT(zxyJoints, 0);
  EXPECT_GT(zyxJoints, 0);
  EXPECT_EQ(zyxJoints + zxyJoints, 31);
  motion::Clip bandai = loadOrFail(dir + "bandai1_walk_normal_001.bvh");
  for (const motion::Joint& j : bandai.skeleton.joints)
    if (!j.endSite) EXPECT_EQ(rotations(j), zxy) << j.name;
  motion::Clip daz = loadOrFail(dir + "cmu_49_04_run_leap_daz165.bvh");
  for (const motion::Joint& j : daz.skeleton.joints)
    if (!j.endSite) EXPECT_EQ(rotations(j), j.parent < 0 ? zyx : zxy) << j.name;
  motion::Clip lower = loadOrFail(dir + "cmu_102_01_basketball_right_wide_turn.bvh");
  EXPECT_EQ(lower.skeleton.joints[0].name, "hip");
  EXPECT_GE(lower.skeleton.find("lhipjoint"), 0);
}

// --- forward kinematics on every frame -------------------------------------------------------

TEST(RealDataFk, H36mBonesKeepTheirLengthOnEveryFrame) {
  for (const std::string& path : filesUnder(sharedData() + "/h36m", ".txt")) {
    motion::Clip clip = loadOrFail(path);
    EXPECT_LT(checkBoneLengths(clip, NonRootPositions::Replace, path), 1e-3);
  }
}

TEST(RealDataFk, H36mPositionsAreInMillimetres) {
  // Bone lengths typed in from docs/data.md §5.4 (LTD's `_some_variables`, in mm): right thigh
  // (joint 2 from joint 1) 442.894612, right shin 454.206447, left upper arm 278.882773.
  motion::Clip clip = loadOrFail(sharedData() + "/h36m/S5/walking_1.txt");
  EXPECT_EQ(clip.units.units, motion::Units::Millimetre);
  motion::Positions p = motion::forwardKinematics(clip);
  ASSERT_EQ(p.joints, 32);
  auto bone = [&](int f, int j, int parent) {
    const float *a = p.at(f, j), *b = p.at(f, parent);
    return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) +
                     std::pow(a[2] - b[2], 2));
  };
  for (int f = 0; f < p.frames; ++f) {
    ASSERT_NEAR(bone(f, 2, 1), 442.894612, 2e-3) << f;
    ASSERT_NEAR(bone(f, 3, 2), 454.206447, 2e-3) << f;
    ASSERT_NEAR(bone(f, 18, 17), 278.882773, 2e-3) << f;
  }
}

TEST(RealDataFk, CmuBonesKeepTheirLengthOnEveryFrame) {
  for (const std::string& path : filesUnder(sharedData() + "/cmu", ".txt")) {
    motion::Clip clip = loadOrFail(path);
    EXPECT_LT(checkBoneLengths(clip, NonRootPositions::Replace, path), 1e-3);
  }
  // docs/data.md §5.5: offsets are 70 × the table; joint 3 (LeftLeg) is (2.59720, −7.13576, 0).
  motion::Clip clip = loadOrFail(sharedData() + "/cmu/test/walking/walking_1.txt");
  motion::Positions p = motion::forwardKinematics(clip);
  const double thigh = 70.0 * std::sqrt(2.59720 * 2.59720 + 7.13576 * 7.13576);  // 531.56 mm
  for (int f = 0; f < p.frames; f += 7) {
    const float *a = p.at(f, 3), *b = p.at(f, 2);
    double len =
        std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
    ASSERT_NEAR(len, thigh, 2e-3) << f;
  }
}

TEST(RealDataFk, BvhBonesKeepTheirLengthOnEveryFrame) {
  for (const std::string& path : filesUnder(sharedData() + "/bvh", ".bvh")) {
    motion::Clip clip = loadOrFail(path);
    EXPECT_LT(checkBoneLengths(clip, NonRootPositions::Replace, path), 1e-3) << path;
  }
}

TEST(RealDataFk, BandaiBonesUnderTheAddPolicy) {
  // Bandai has position channels on every joint: with Add, each bone is OFFSET + channel value.
  for (const std::string& path : filesUnder(sharedData() + "/bvh", ".bvh")) {
    if (!isBandaiClip(path)) continue;
    motion::LoadOptions o;
    o.nonRootPositions = NonRootPositions::Add;
    motion::Clip clip = loadOrFail(path, o);
    EXPECT_NE(clip.warnings.at(0).what.find("add to the OFFSET"), std::string::npos);
    EXPECT_LT(checkBoneLengths(clip, NonRootPositions::Add, path), 1e-3) << path;
  }
}

// --- units -------------------------------------------------------------------------------------

TEST(RealDataUnits, SharedBvhClips) {
  // cgspeed files are in CMU units (README: "about 5.6 cm, hip height around 17"), Bandai and
  // DAZ in cm. 102_01 (ASF names, not cgspeed) has bones about 9× cgspeed's in its own numbers:
  // its figure reads 2.6 m tall in cm, 0.26 m in mm and 6.6 m in inches, so cm is the only
  // near-human reading.
  for (const std::string& path : readmeTableBvhFiles()) {
    motion::Clip clip = loadOrFail(path);
    const ReadmeBvh& want = readmeBvh().at(fileName(path));
    EXPECT_EQ(motion::unitsName(clip.units.units), want.units) << path << ": " << clip.units.reason;
    EXPECT_FALSE(clip.units.overridden);
    EXPECT_EQ(clip.up, motion::UpAxis::Y) << path;
  }
  for (const std::string& path : filesUnder(sharedData() + "/bvh/bandai-dataset-1", ".bvh"))
    EXPECT_EQ(motion::unitsName(loadOrFail(path).units.units), "cm") << path;
  // cgspeed: hip height around 17 CMU units in the first frame.
  motion::Clip cmu = loadOrFail(sharedData() + "/bvh/cmu_131_01_mj_style_start_walk_stop.bvh");
  EXPECT_NEAR(cmu.row(0)[1], 17.0, 2.0);
  EXPECT_DOUBLE_EQ(cmu.units.mmPerUnit(), 25.4 / 0.45);
}

TEST(RealDataUnits, ExpmapClipsAreMillimetres) {
  for (const std::string& path : {sharedData() + "/h36m/S1/walking_1.txt",
                                  sharedData() + "/cmu/train/running/running_1.txt"}) {
    motion::Clip clip = loadOrFail(path);
    EXPECT_EQ(clip.units.units, motion::Units::Millimetre) << path;
  }
}

TEST(RealDataUnits, OverrideWins) {
  motion::LoadOptions o;
  o.units = motion::Units::Inch;
  motion::Clip clip = loadOrFail(sharedData() + "/bvh/bandai1_dash_active_001.bvh", o);
  EXPECT_EQ(clip.units.units, motion::Units::Inch);
  EXPECT_TRUE(clip.units.overridden);
  EXPECT_DOUBLE_EQ(clip.units.mmPerUnit(), 25.4);
}

}  // namespace
}  // namespace mocast::testing
