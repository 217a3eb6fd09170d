// Units and up-axis detection on one synthetic skeleton written in metres, centimetres,
// millimetres and inches (and Z-up), and on the H3.6M skeleton written out as BVH.
#include <cstdio>
#include <filesystem>

#include "motion/bvh_reader.h"
#include "motion/bvh_writer.h"
#include "motion/load.h"
#include "motion/units.h"
#include "motion_test_util.h"

namespace mocast::testing {
namespace {

// A stick figure with bone lengths in metres: legs 0.45 + 0.45 + 0.10 below a hip 0.10 to the
// side, spine 0.50, neck 0.10, head 0.20, shoulder 0.20, arm 0.30 + 0.25 + 0.10. Longest bone
// path (hand tip to toe) = 0.10+0.25+0.30+0.20+0.50+0.10+0.45+0.45+0.10 = 2.45 m, i.e. a figure of
// 2.45 / 1.5 = 1.63 m: a person. `scale` converts metres to the file's unit; `zUp` swaps Y and Z.
std::string stickFigure(double scale, bool zUp) {
  struct Bone {
    const char* name;
    int depth;
    double x, y, z;
    bool end;
  };
  const Bone bones[] = {
      {"LeftUpLeg", 1, 0.10, 0, 0, false}, {"LeftLeg", 2, 0, -0.45, 0, false},
      {"LeftFoot", 3, 0, -0.45, 0, false}, {"", 4, 0, 0, 0.10, true},
      {"Spine", 1, 0, 0.50, 0, false},     {"Neck", 2, 0, 0.10, 0, false},
      {"Head", 3, 0, 0.20, 0, false},      {"", 4, 0, 0.20, 0, true},
  };
  auto offset = [&](double x, double y, double z) {
    char buf[128];
    if (zUp)
      std::snprintf(buf, sizeof buf, "OFFSET %.9g %.9g %.9g\n", x * scale, -z * scale, y * scale);
    else
      std::snprintf(buf, sizeof buf, "OFFSET %.9g %.9g %.9g\n", x * scale, y * scale, z * scale);
    return std::string(buf);
  };
  std::string s = "HIERARCHY\nROOT Hips\n{\n" + offset(0, 0, 0) +
                  "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  int depth = 0, channels = 6;
  auto close = [&](int to) {
    for (; depth >= to; --depth) s += "}\n";
  };
  for (const Bone& b : bones) {
    close(b.depth);
    depth = b.depth;
    s += b.end ? std::string("End Site\n{\n") : "JOINT " + std::string(b.name) + "\n{\n";
    s += offset(b.x, b.y, b.z);
    if (!b.end) s += "CHANNELS 3 Zrotation Xrotation Yrotation\n", channels += 3;
  }
  // The arm hangs off Neck's parent (Spine), sideways.
  close(2);
  const Bone arm[] = {{"LeftShoulder", 2, 0.20, 0, 0, false},
                      {"LeftArm", 3, 0.30, 0, 0, false},
                      {"LeftHand", 4, 0.25, 0, 0, false},
                      {"", 5, 0.10, 0, 0, true}};
  for (const Bone& b : arm) {
    depth = b.depth;
    s += b.end ? std::string("End Site\n{\n") : "JOINT " + std::string(b.name) + "\n{\n";
    s += offset(b.x, b.y, b.z);
    if (!b.end) s += "CHANNELS 3 Zrotation Xrotation Yrotation\n", channels += 3;
  }
  close(0);
  s += "MOTION\nFrames: 1\nFrame Time: 0.0333333\n";
  for (int c = 0; c < channels; ++c) s += c ? " 0" : "0";
  return s + "\n";
}

motion::Clip parsed(const std::string& text) {
  auto clip = motion::parseBvh("figure.bvh", text);
  EXPECT_TRUE(clip.ok()) << (clip.ok() ? "" : clip.error().format());
  return clip.ok() ? std::move(clip).value() : motion::Clip{};
}

TEST(Units, SameFigureInFourUnits) {
  const struct {
    double perMetre;
    motion::Units want;
  } cases[] = {
      {1.0, motion::Units::Metre},
      {100.0, motion::Units::Centimetre},
      {1000.0, motion::Units::Millimetre},
      {1.0 / 0.0254, motion::Units::Inch},
  };
  for (const auto& c : cases) {
    motion::Clip clip = parsed(stickFigure(c.perMetre, false));
    SCOPED_TRACE(clip.units.reason);
    EXPECT_EQ(clip.units.units, c.want) << c.perMetre;
    EXPECT_NEAR(clip.units.figureHeight, 2.45 / 1.5 * c.perMetre, 1e-6 * c.perMetre);
    EXPECT_EQ(clip.up, motion::UpAxis::Y);
    // Whatever the unit, FK in mm sees the same 1.63 m figure: hand tip to toe 2450 mm of bone.
    motion::Positions p = motion::forwardKinematics(clip);
    int foot = clip.skeleton.find("LeftFoot");
    EXPECT_NEAR(p.at(0, foot)[1], -900.0, 1e-3);
  }
}

TEST(Units, ZUpFigure) {
  motion::Clip clip = parsed(stickFigure(100.0, true));
  EXPECT_EQ(clip.up, motion::UpAxis::Z);
  EXPECT_EQ(clip.units.units, motion::Units::Centimetre);
  // --y-up turns it back: the foot 90 cm below the hips, on −Y.
  motion::FkOptions o;
  o.yUp = true;
  motion::Positions p = motion::forwardKinematics(clip, o);
  const float* foot = p.at(0, clip.skeleton.find("LeftFoot"));
  EXPECT_NEAR(foot[1], -900.0, 1e-3);
  EXPECT_NEAR(foot[2], 0.0, 1e-3);
}

TEST(Units, H36mSkeletonAsBvhReadsAsMillimetres) {
  motion::Clip h36m = loadOrFail(sharedData() + "/h36m/S5/walking_2.txt");
  auto bvh = motion::parseBvh("h36m.bvh", motion::formatBvh(motion::toEulerClip(h36m)).value());
  ASSERT_TRUE(bvh.ok());
  EXPECT_EQ(bvh->units.units, motion::Units::Millimetre) << bvh->units.reason;
}

TEST(Units, NamesAndFactors) {
  for (auto [name, mm] : std::vector<std::pair<std::string, double>>{
           {"mm", 1}, {"cm", 10}, {"m", 1000}, {"in", 25.4}, {"ft", 304.8}, {"cmu", 25.4 / 0.45}}) {
    auto u = motion::parseUnits(name);
    ASSERT_TRUE(u.has_value()) << name;
    EXPECT_EQ(motion::unitsName(*u), name);
    EXPECT_DOUBLE_EQ(motion::millimetresPer(*u), mm);
  }
  EXPECT_FALSE(motion::parseUnits("parsec").has_value());
  EXPECT_EQ(motion::parseUpAxis("Z"), motion::UpAxis::Z);
  EXPECT_FALSE(motion::parseUpAxis("x").has_value());
}

// Every shared BVH file reads as a person in its guessed unit, except cmu_102_01, which is in a
// unit of its own (its rest pose stands 239 units tall, 9.3 times cmu_01_01's 25.7 CMU units):
// even the nearest standard unit, cm, gives 2.6 m, so the reason tells the user to check.
TEST(Units, OnlyTheNonStandardClipIsFlagged) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(sharedData() + "/bvh")) {
    if (entry.path().extension() != ".bvh") continue;
    motion::Clip clip = loadOrFail(entry.path().string());
    const bool odd = entry.path().filename().string().rfind("cmu_102_01", 0) == 0;
    SCOPED_TRACE(entry.path().filename().string() + ": " + clip.units.reason);
    EXPECT_EQ(clip.units.unusualHeight, odd);
    EXPECT_EQ(clip.units.reason.find("pick the units") != std::string::npos, odd);
    ++files;
  }
  EXPECT_GE(files, 10);
  // Overriding keeps the guess and says it was overridden.
  motion::LoadOptions o;
  o.units = motion::Units::Millimetre;
  o.up = motion::UpAxis::Z;
  auto clip = motion::loadClip(sharedData() + "/bvh/cmu_102_01_basketball_right_wide_turn.bvh", o);
  ASSERT_TRUE(clip.ok());
  EXPECT_EQ(clip->units.units, motion::Units::Millimetre);
  EXPECT_EQ(clip->units.detected, motion::Units::Centimetre);
  EXPECT_TRUE(clip->units.overridden);
  EXPECT_EQ(clip->up, motion::UpAxis::Z);
  EXPECT_EQ(clip->detectedUp, motion::UpAxis::Y);
  EXPECT_TRUE(clip->upOverridden);
}

}  // namespace
}  // namespace mocast::testing
