// Round trips: read → formatBvh / saveBvh → read gives back every channel value (to 1e-6
// relative) and the same FK positions (to 1e-4 of the clip's units) on every shared BVH file;
// exp-map clips go through toEulerClip and keep their FK positions to 1e-3 mm.
#include "bvh_fixtures.h"
#include "motion/bvh_reader.h"
#include "motion/bvh_writer.h"
#include "motion/expmap_reader.h"
#include "motion_test_util.h"

namespace mocast::testing {
namespace {

motion::Positions fileUnitPositions(const motion::Clip& clip, bool zeroRoot = false) {
  motion::FkOptions o;
  o.toMillimetres = false;
  o.zeroRoot = zeroRoot;
  return motion::forwardKinematics(clip, o);
}

double worstGap(const motion::Positions& a, const motion::Positions& b) {
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.joints, b.joints);
  if (a.xyz.size() != b.xyz.size()) return 1e30;
  double worst = 0;
  for (size_t i = 0; i < a.xyz.size(); ++i)
    worst = std::max(worst, std::fabs(double(a.xyz[i]) - double(b.xyz[i])));
  return worst;
}

void expectSameSkeleton(const motion::Skeleton& a, const motion::Skeleton& b) {
  ASSERT_EQ(a.jointCount(), b.jointCount());
  EXPECT_EQ(a.channelCount, b.channelCount);
  for (int j = 0; j < a.jointCount(); ++j) {
    EXPECT_EQ(a.joints[j].name, b.joints[j].name) << j;
    EXPECT_EQ(a.joints[j].parent, b.joints[j].parent) << j;
    EXPECT_EQ(a.joints[j].endSite, b.joints[j].endSite) << j;
    EXPECT_EQ(a.joints[j].channels, b.joints[j].channels) << j;
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(a.joints[j].offset[k], b.joints[j].offset[k],
                  1e-9 * (1 + std::fabs(a.joints[j].offset[k])))
          << j;
  }
}

// Channel values per joint (columns may move, values may not).
void expectSameValues(const motion::Clip& a, const motion::Clip& b) {
  ASSERT_EQ(a.frameCount, b.frameCount);
  int bad = 0;
  for (int f = 0; f < a.frameCount; ++f)
    for (int j = 0; j < a.skeleton.jointCount(); ++j) {
      const motion::Joint& ja = a.skeleton.joints[j];
      const motion::Joint& jb = b.skeleton.joints[j];
      for (size_t k = 0; k < ja.channels.size(); ++k) {
        float va = a.row(f)[ja.firstChannel + int(k)], vb = b.row(f)[jb.firstChannel + int(k)];
        if (std::fabs(va - vb) > 1e-6 * std::max(1.0f, std::fabs(va)) && bad++ < 5)
          ADD_FAILURE() << "frame " << f << " joint " << ja.name << " channel " << k << ": " << va
                        << " became " << vb;
      }
    }
}

TEST(RoundTrip, EverySharedBvhThroughFormatBvh) {
  for (const std::string& path : filesUnder(sharedData() + "/bvh", ".bvh")) {
    SCOPED_TRACE(path);
    motion::Clip clip = loadOrFail(path);
    auto text = motion::formatBvh(clip);
    ASSERT_TRUE(text.ok()) << text.error().format();
    auto back = motion::parseBvh(path + " (rewritten)", *text);
    ASSERT_TRUE(back.ok()) << back.error().format();
    expectSameSkeleton(clip.skeleton, back->skeleton);
    expectSameValues(clip, *back);
    EXPECT_EQ(back->fps, clip.fps);
    EXPECT_NEAR(back->frameTime, clip.frameTime, 1e-9 * clip.frameTime);
    EXPECT_EQ(back->units.units, clip.units.units);
    EXPECT_LT(worstGap(fileUnitPositions(clip), fileUnitPositions(*back)), 1e-4);
    EXPECT_EQ(back->warnings.size(), clip.warnings.size());  // no new complaints
  }
}

TEST(RoundTrip, SaveBvhAndLoadAgain) {
  const std::string dir = scratchDir("round-trip-save");
  for (const char* name : {"bandai1_kick_normal_001.bvh", "cmu_131_03_mj_style_start_hop_stop.bvh",
                           "cmu_02_03_run_jog_daz165.bvh"}) {
    motion::Clip clip = loadOrFail(sharedData() + "/bvh/" + name);
    std::string out = dir + "/" + name;
    ASSERT_TRUE(motion::saveBvh(clip, out).ok());
    motion::Clip back = loadOrFail(out);
    expectSameSkeleton(clip.skeleton, back.skeleton);
    expectSameValues(clip, back);
    EXPECT_LT(worstGap(fileUnitPositions(clip), fileUnitPositions(back)), 1e-4) << name;
    // Writing the re-read clip gives the same bytes: the writer is a fixed point.
    EXPECT_EQ(motion::formatBvh(back).value(), motion::formatBvh(clip).value()) << name;
  }
}

TEST(RoundTrip, PolicyFixturesThatParse) {
  for (auto& [name, text] : policyFixtures()) {
    auto clip = motion::parseBvh(name, text);
    if (!clip.ok()) continue;  // row_short, wrapped_rows
    SCOPED_TRACE(name);
    auto back = motion::parseBvh(name, motion::formatBvh(*clip).value());
    ASSERT_TRUE(back.ok()) << back.error().format();
    expectSameSkeleton(clip->skeleton, back->skeleton);
    expectSameValues(*clip, *back);
    EXPECT_LT(worstGap(fileUnitPositions(*clip), fileUnitPositions(*back)), 1e-4);
  }
}

TEST(RoundTrip, NamesEndingInABrace) {
  // "JOINT A{{" names the joint "A{" (the reader takes the last '{' as the block's); the writer
  // must write it so that it reads back as "A{", and "{" as "{".
  const std::string text =
      "HIERARCHY\nROOT A{{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\nJOINT {{\nOFFSET 0 1 0\n}\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n45\n";
  motion::Clip clip = motion::parseBvh("brace.bvh", text).value();
  EXPECT_EQ(clip.skeleton.names(), (std::vector<std::string>{"A{", "{"}));
  auto back = motion::parseBvh("again.bvh", motion::formatBvh(clip).value());
  ASSERT_TRUE(back.ok()) << back.error().format();
  EXPECT_EQ(back->skeleton.names(), clip.skeleton.names());
  EXPECT_EQ(back->row(0)[0], 45.0f);
}

TEST(RoundTrip, TinyValuesAreWrittenAsZero) {
  // The reader reads values below float's normal range as 0; the writer writes them as 0, so
  // a clip holding one (here put in by hand) reads back with 0 there.
  motion::Clip clip = motion::parseBvh("b.bvh", baseBvh()).value();
  clip.row(0)[4] = 6.8e-39f;
  std::string text = motion::formatBvh(clip).value();
  EXPECT_EQ(text.find("e-39"), std::string::npos);
  EXPECT_EQ(motion::parseBvh("again.bvh", text)->row(0)[4], 0.0f);
}

void expectExpmapRoundTrip(const std::string& path) {
  SCOPED_TRACE(path);
  motion::Clip clip = loadOrFail(path);
  motion::Clip euler = motion::toEulerClip(clip);
  EXPECT_EQ(euler.format, motion::Format::Bvh);
  for (const motion::Joint& j : euler.skeleton.joints)
    for (motion::Channel c : j.channels) EXPECT_FALSE(motion::isExpmap(c));
  auto back = motion::parseBvh(path + ".bvh", motion::formatBvh(euler).value());
  ASSERT_TRUE(back.ok()) << back.error().format();
  EXPECT_EQ(back->frameCount, clip.frameCount);
  EXPECT_EQ(back->fps, clip.fps);
  // The exp-map tables are in mm: file units are mm on both sides.
  EXPECT_LT(worstGap(fileUnitPositions(clip), fileUnitPositions(*back)), 1e-3);
  EXPECT_LT(worstGap(fileUnitPositions(clip, true), fileUnitPositions(*back, true)), 1e-3);
}

// Every S1 clip: S1/sittingdown_1 frame 2065 has LeftUpLeg 0.1° from gimbal lock (ZXY middle
// angle −89.9°), which once cost 0.37 mm.
TEST(RoundTrip, H36mThroughEulerBvh) {
  for (const std::string& path : filesUnder(sharedData() + "/h36m/S1", ".txt"))
    expectExpmapRoundTrip(path);
}

TEST(RoundTrip, CmuThroughEulerBvh) {
  for (const std::string& path : filesUnder(sharedData() + "/cmu/test", ".txt"))
    expectExpmapRoundTrip(path);
}

TEST(RoundTrip, EulerConversionNearGimbalLock) {
  // Exp-maps that put the ZXY middle angle at ±90°: a quarter turn about X, alone and combined.
  for (const char* at : {"1.5707963", "-1.5707963", "1.5707", "1.5708"}) {
    std::string row = expmapRow(99);
    // Joint 2's exp-map x (column 9) carries the quarter turn.
    std::vector<std::string> v;
    size_t start = 0;
    for (size_t i = 0; i <= row.size(); ++i)
      if (i == row.size() || row[i] == ',' || row[i] == '\n')
        v.push_back(row.substr(start, i - start)), start = i + 1;
    v.resize(99);
    v[9] = at;
    v[10] = "0.3";
    std::string text;
    for (size_t i = 0; i < v.size(); ++i) text += (i ? "," : "") + v[i];
    motion::Clip clip = motion::parseExpmap("lock.txt", text + "\n").value();
    auto back = motion::parseBvh("lock.bvh", motion::formatBvh(motion::toEulerClip(clip)).value());
    ASSERT_TRUE(back.ok());
    EXPECT_LT(worstGap(fileUnitPositions(clip), fileUnitPositions(*back)), 1e-3) << at;
  }
}

}  // namespace
}  // namespace mocast::testing
