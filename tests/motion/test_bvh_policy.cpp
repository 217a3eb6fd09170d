// One test per row of the docs/viewer.md §2 policy table, on the fixtures of bvh_fixtures.h. Where
// a policy is about geometry the expected positions are derived by hand in the fixture's comment.
#include <cmath>

#include "bvh_fixtures.h"
#include "motion/bvh_reader.h"
#include "motion/bvh_writer.h"
#include "motion/fk.h"
#include "motion_test_util.h"

namespace mocast::testing {
namespace {

using motion::Channel;
using motion::NonRootPositions;
constexpr double kPi = 3.14159265358979323846;

motion::Clip parseFixture(const std::string& name, const motion::LoadOptions& o = {}) {
  std::string text = policyFixture(name);
  EXPECT_FALSE(text.empty()) << "no fixture " << name;
  auto clip = motion::parseBvh(name + ".bvh", text, o);
  if (!clip) {
    ADD_FAILURE() << clip.error().format();
    return motion::Clip{};
  }
  return std::move(clip).value();
}

mocast::Error parseError(const std::string& text) {
  auto clip = motion::parseBvh("bad.bvh", text);
  EXPECT_FALSE(clip.ok());
  return clip.ok() ? Error{} : clip.error();
}

// Positions in the file's own units (no mm scaling), every frame.
motion::Positions fileUnits(const motion::Clip& clip,
                            NonRootPositions mode = NonRootPositions::Replace) {
  motion::FkOptions o;
  o.toMillimetres = false;
  o.nonRootPositions = mode;
  return motion::forwardKinematics(clip, o);
}

#define EXPECT_POSITION(p, frame, joint, x, y, z)         \
  do {                                                    \
    const float* q_ = (p).at((frame), (joint));           \
    EXPECT_NEAR(q_[0], (x), 1e-4) << "joint " << (joint); \
    EXPECT_NEAR(q_[1], (y), 1e-4) << "joint " << (joint); \
    EXPECT_NEAR(q_[2], (z), 1e-4) << "joint " << (joint); \
  } while (0)

// baseBvh()'s clip, hand-derived in bvh_fixtures.h.
void expectBaseClip(const motion::Clip& clip) {
  ASSERT_EQ(clip.skeleton.jointCount(), 3);
  EXPECT_EQ(clip.skeleton.names(), (std::vector<std::string>{"Hips", "Chest", "Chest_End"}));
  EXPECT_EQ(clip.skeleton.parents(), (std::vector<int>{-1, 0, 1}));
  EXPECT_TRUE(clip.skeleton.joints[2].endSite);
  EXPECT_EQ(clip.skeleton.channelCount, 9);
  EXPECT_EQ(clip.skeleton.joints[1].channels,
            (std::vector<Channel>{Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}));
  EXPECT_EQ(clip.skeleton.joints[1].firstChannel, 6);
  ASSERT_EQ(clip.frameCount, 2);
  EXPECT_DOUBLE_EQ(clip.frameTime, 0.0333333);
  EXPECT_EQ(clip.fps, 30.0);  // 1/0.0333333 = 30.00003, within 0.1% of 30
  motion::Positions p = fileUnits(clip);
  EXPECT_POSITION(p, 0, 0, 1, 2, 3);
  EXPECT_POSITION(p, 0, 1, 1, 12, 3);
  EXPECT_POSITION(p, 0, 2, 1, 17, 3);
  EXPECT_POSITION(p, 1, 0, 4, 5, 6);
  EXPECT_POSITION(p, 1, 1, -6, 5, 6);
  EXPECT_POSITION(p, 1, 2, -11, 5, 6);
}

TEST(BvhPolicy, EveryFixtureOfViewerMdSection2IsHere) {
  std::vector<std::string> names;
  for (auto& [name, text] : policyFixtures()) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"crlf",
                                             "cr_only",
                                             "tabs",
                                             "lowercase_keywords",
                                             "sci_notation",
                                             "tiny_exponent",
                                             "mixed_rot_order",
                                             "nonroot_position",
                                             "root_zero_channels",
                                             "names_space_colon_dot",
                                             "duplicate_names",
                                             "endsite_named",
                                             "multi_root",
                                             "frames_mismatch_more",
                                             "frames_mismatch_less",
                                             "row_short",
                                             "wrapped_rows",
                                             "frame_time_29_97",
                                             "frame_time_zero",
                                             "truncated",
                                             "motion_trailing_token"}));
}

TEST(BvhPolicy, BaseFixture) {
  expectBaseClip(motion::parseBvh("base.bvh", baseBvh()).value());
  EXPECT_TRUE(motion::parseBvh("base.bvh", baseBvh())->warnings.empty());
}

// #6 line endings
TEST(BvhPolicy, Crlf) {
  motion::Clip clip = parseFixture("crlf");
  expectBaseClip(clip);
  EXPECT_TRUE(clip.warnings.empty());
  // Line numbers count CRLF as one newline.
  Error e = parseError(replaced(baseWith("1 2 3 0 0 0 0 0 0", "1 2 3 0 0 0 0 0"), "\n", "\r\n"));
  EXPECT_EQ(e.line, 19);
  EXPECT_EQ(e.col, 16);
}

TEST(BvhPolicy, CrOnly) {
  motion::Clip clip = parseFixture("cr_only");
  expectBaseClip(clip);
  EXPECT_TRUE(clip.warnings.empty());
  Error e = parseError(replaced(baseWith("4 5 6 90", "4 5 6 nan"), "\n", "\r"));
  EXPECT_EQ(e.line, 20);
  EXPECT_EQ(e.col, 7);
  // A NUL byte's line in a CR-only file: the fifth line.
  std::string text = replaced(baseBvh(), "\n", "\r");
  text.insert(text.find("CHANNELS 6"), 1, '\0');
  EXPECT_EQ(parseError(text).line, 5);
}

// #7 whitespace
TEST(BvhPolicy, Tabs) {
  motion::Clip clip = parseFixture("tabs");
  expectBaseClip(clip);
  EXPECT_TRUE(clip.warnings.empty());
}

// #8 keyword case
TEST(BvhPolicy, LowercaseKeywords) {
  motion::Clip clip = parseFixture("lowercase_keywords");
  expectBaseClip(clip);
  EXPECT_TRUE(clip.warnings.empty());
}

// #9 scientific notation and tiny exponents
TEST(BvhPolicy, SciNotation) {
  motion::Clip clip = parseFixture("sci_notation");
  ASSERT_EQ(clip.frameCount, 2);
  EXPECT_EQ(std::vector<float>(clip.row(0), clip.row(0) + 9),
            (std::vector<float>{1, 2, 3, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(std::vector<float>(clip.row(1), clip.row(1) + 9),
            (std::vector<float>{4, 5, 6, 90, 0, 0, 1.2379e-06f, 0, -0.35f}));
  expectBaseClip(clip);  // the Chest rotation is tiny: positions still match to 1e-4
}

TEST(BvhPolicy, TinyExponent) {
  motion::Clip clip = parseFixture("tiny_exponent");
  ASSERT_EQ(clip.frameCount, 2);
  for (int c = 0; c < 9; ++c) {
    EXPECT_EQ(clip.row(0)[c], 0.0f) << "column " << c;
    EXPECT_FALSE(std::signbit(clip.row(0)[c]) && clip.row(0)[c] != 0) << c;
  }
  EXPECT_EQ(clip.skeleton.joints[2].offset, glm::dvec3(0, 5, 0));  // 1e-40 and 1e-400 → 0
  EXPECT_TRUE(clip.warnings.empty());
}

// #1 rotation order per joint
TEST(BvhPolicy, MixedRotationOrder) {
  motion::Clip clip = parseFixture("mixed_rot_order");
  const motion::Skeleton& s = clip.skeleton;
  ASSERT_EQ(s.jointCount(), 5);
  EXPECT_EQ(s.joints[0].channels,
            (std::vector<Channel>{Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                  Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}));
  EXPECT_EQ(s.joints[1].channels,
            (std::vector<Channel>{Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}));
  EXPECT_EQ(s.joints[3].channels,
            (std::vector<Channel>{Channel::Xrotation, Channel::Yrotation, Channel::Zrotation}));
  motion::Positions p = fileUnits(clip);
  EXPECT_POSITION(p, 0, 2, 5, 0, 10);   // ArmZXY_End
  EXPECT_POSITION(p, 0, 4, -15, 0, 0);  // ArmXYZ_End
  EXPECT_POSITION(p, 1, 2, 0, 5, 10);   // the root turned 90° about Z
  EXPECT_POSITION(p, 1, 4, 0, -15, 0);
  // The writer keeps each joint's order.
  auto back = motion::parseBvh("again.bvh", motion::formatBvh(clip).value());
  ASSERT_TRUE(back.ok());
  for (int j = 0; j < s.jointCount(); ++j)
    EXPECT_EQ(back->skeleton.joints[j].channels, s.joints[j].channels);
}

// Intrinsic composition in file order for general angles, against rotation matrices written out
// by hand: Rx = [1 0 0; 0 c −s; 0 s c], Ry = [c 0 s; 0 1 0; −s 0 c], Rz = [c −s 0; s c 0; 0 0 1].
TEST(BvhPolicy, EulerOrdersComposeInFileOrder) {
  using M = std::array<std::array<double, 3>, 3>;
  auto rx = [](double d) {
    double c = std::cos(d * kPi / 180), s = std::sin(d * kPi / 180);
    return M{{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  };
  auto ry = [](double d) {
    double c = std::cos(d * kPi / 180), s = std::sin(d * kPi / 180);
    return M{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  };
  auto rz = [](double d) {
    double c = std::cos(d * kPi / 180), s = std::sin(d * kPi / 180);
    return M{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  };
  auto mul = [](const M& a, const M& b) {
    M r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
    return r;
  };
  const float angles[3] = {30, -45, 110};
  const struct {
    std::vector<Channel> order;
    M want;
  } cases[] = {
      {{Channel::Zrotation, Channel::Xrotation, Channel::Yrotation},
       mul(mul(rz(30), rx(-45)), ry(110))},
      {{Channel::Zrotation, Channel::Yrotation, Channel::Xrotation},
       mul(mul(rz(30), ry(-45)), rx(110))},
      {{Channel::Xrotation, Channel::Yrotation, Channel::Zrotation},
       mul(mul(rx(30), ry(-45)), rz(110))},
      {{Channel::Yrotation, Channel::Xrotation, Channel::Zrotation},
       mul(mul(ry(30), rx(-45)), rz(110))},
  };
  for (const auto& c : cases) {
    motion::Joint j;
    j.channels = c.order;
    glm::dmat3 m = motion::localRotation(j, angles);
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(m[k][r], c.want[r][k], 1e-6);  // glm: m[col][row]
  }
}

// #2 position channels on non-root joints
TEST(BvhPolicy, NonRootPositionReplace) {
  motion::Clip clip = parseFixture("nonroot_position");
  ASSERT_EQ(clip.warnings.size(), 1u);
  EXPECT_EQ(clip.warnings[0].what,
            "non-root joints have position channels; they replace the OFFSET values");
  motion::Positions p = fileUnits(clip, NonRootPositions::Replace);
  EXPECT_POSITION(p, 0, 1, 2, 22, 6);
  EXPECT_POSITION(p, 0, 2, 2, 27, 6);
}

TEST(BvhPolicy, NonRootPositionAdd) {
  motion::LoadOptions o;
  o.nonRootPositions = NonRootPositions::Add;
  motion::Clip clip = parseFixture("nonroot_position", o);
  ASSERT_EQ(clip.warnings.size(), 1u);
  EXPECT_EQ(clip.warnings[0].what,
            "non-root joints have position channels; they add to the OFFSET values");
  motion::Positions p = fileUnits(clip, NonRootPositions::Add);
  EXPECT_POSITION(p, 0, 1, 2, 32, 6);
  EXPECT_POSITION(p, 0, 2, 2, 37, 6);
}

// #3 variable channel counts
TEST(BvhPolicy, RootZeroChannels) {
  motion::Clip clip = parseFixture("root_zero_channels");
  const motion::Skeleton& s = clip.skeleton;
  ASSERT_EQ(s.jointCount(), 4);
  EXPECT_EQ(s.channelCount, 3);
  EXPECT_TRUE(s.joints[0].channels.empty());
  EXPECT_EQ(s.joints[1].firstChannel, 0);
  EXPECT_EQ(s.joints[2].firstChannel, 1);
  EXPECT_EQ(s.joints[2].channels, (std::vector<Channel>{Channel::Xposition, Channel::Yrotation}));
  EXPECT_TRUE(s.joints[3].channels.empty());
  EXPECT_FALSE(
      s.joints[3].endSite);  // a childless joint without an End Site (docs/viewer.md §2.14)
  motion::Positions p = fileUnits(clip);
  EXPECT_POSITION(p, 0, 0, 1, 2, 3);
  EXPECT_POSITION(p, 0, 1, 1, 12, 3);
  EXPECT_POSITION(p, 0, 2, -3, 19, 3);
  EXPECT_POSITION(p, 0, 3, -5, 19, 3);
}

// #4 joint names
TEST(BvhPolicy, NamesWithSpaceColonDot) {
  motion::Clip clip = parseFixture("names_space_colon_dot");
  EXPECT_EQ(clip.skeleton.names(), (std::vector<std::string>{"mixamorig:Hips", "Bip01 Neck",
                                                             "joint.001", "\xC3\x89paule gauche"}));
  EXPECT_EQ(clip.skeleton.parents(), (std::vector<int>{-1, 0, 1, 1}));
  EXPECT_EQ(clip.skeleton.find("Bip01 Neck"), 1);
}

TEST(BvhPolicy, DuplicateNames) {
  motion::Clip clip = parseFixture("duplicate_names");
  ASSERT_EQ(clip.skeleton.jointCount(), 3);
  EXPECT_EQ(clip.skeleton.joints[1].name, "Arm");
  EXPECT_EQ(clip.skeleton.joints[2].name, "Arm");
  EXPECT_EQ(clip.skeleton.joints[1].offset, glm::dvec3(1, 0, 0));
  EXPECT_EQ(clip.skeleton.joints[2].offset, glm::dvec3(-1, 0, 0));
  EXPECT_EQ(clip.row(0)[clip.skeleton.joints[1].firstChannel], 10.0f);
  EXPECT_EQ(clip.row(0)[clip.skeleton.joints[2].firstChannel], 20.0f);
}

// #5 End Sites
TEST(BvhPolicy, EndSiteNamed) {
  motion::Clip clip = parseFixture("endsite_named");
  const motion::Skeleton& s = clip.skeleton;
  EXPECT_EQ(s.names(), (std::vector<std::string>{"Hips", "LeftHand", "LeftHand_End", "RightHand",
                                                 "RightHand_End", "Head_End"}));
  EXPECT_EQ(s.parents(), (std::vector<int>{-1, 0, 1, 0, 3, 0}));
  EXPECT_TRUE(s.joints[2].endSite);
  EXPECT_TRUE(s.joints[4].endSite);
  EXPECT_FALSE(s.joints[5].endSite);  // a real joint named *_End
  EXPECT_EQ(s.joints[2].offset, glm::dvec3(2, 0, 0));
  EXPECT_EQ(s.joints[4].offset, glm::dvec3(-2, 0, 0));
  ASSERT_EQ(clip.warnings.size(), 2u);
  EXPECT_EQ(clip.warnings[0].what, "ignored 'LeftHandEnd' after End Site");
  EXPECT_EQ(clip.warnings[0].line, 10);
  EXPECT_EQ(clip.warnings[1].what, "ignored 'tip' after End Site");
  EXPECT_EQ(clip.warnings[1].line, 19);
}

// #13 several roots
TEST(BvhPolicy, MultiRoot) {
  motion::Clip clip = parseFixture("multi_root");
  EXPECT_EQ(clip.skeleton.roots(), (std::vector<int>{0, 2}));
  EXPECT_EQ(clip.skeleton.joints[2].firstChannel, 3);
  motion::Positions p = fileUnits(clip);
  EXPECT_POSITION(p, 0, 0, 1, 2, 3);
  EXPECT_POSITION(p, 0, 1, 1, 3, 3);
  EXPECT_POSITION(p, 0, 2, 10, 0, 0);
  EXPECT_POSITION(p, 0, 3, 6, 0, 0);
}

// #11 Frames: against the rows
TEST(BvhPolicy, FramesMismatchMore) {
  motion::Clip clip = parseFixture("frames_mismatch_more");
  EXPECT_EQ(clip.frameCount, 3);
  EXPECT_EQ(clip.row(2)[0], 7.0f);
  ASSERT_EQ(clip.warnings.size(), 1u);
  EXPECT_EQ(clip.warnings[0].what, "Frames: says 2 but the file has 3 rows");
}

TEST(BvhPolicy, FramesMismatchLess) {
  motion::Clip clip = parseFixture("frames_mismatch_less");
  EXPECT_EQ(clip.frameCount, 2);
  ASSERT_EQ(clip.warnings.size(), 1u);
  EXPECT_EQ(clip.warnings[0].what, "Frames: says 5 but the file has 2 rows");
}

TEST(BvhPolicy, Truncated) {
  // The last row lost its last 3 values: it is dropped with a warning, the rest is kept.
  motion::Clip clip = parseFixture("truncated");
  EXPECT_EQ(clip.frameCount, 1);
  ASSERT_EQ(clip.warnings.size(), 2u);
  EXPECT_EQ(clip.warnings[0].what, "dropped the partial last row (6 of 9 values)");
  EXPECT_EQ(clip.warnings[0].line, 20);
  EXPECT_EQ(clip.warnings[1].what, "Frames: says 2 but the file has 1 rows");
  // Cut inside a number ("1e", "-", "2.5e-"): still a partial row, not a bad value.
  for (const char* cut : {"4 5 6 90 0 0 1e", "4 5 6 90 0 0 -", "4 5 6 2.5e-", "4 5 6 90 +"}) {
    std::string text = baseBvh().substr(0, baseBvh().find("4 5 6")) + cut;
    auto c = motion::parseBvh("cut.bvh", text);
    ASSERT_TRUE(c.ok()) << cut << ": " << c.error().format();
    EXPECT_EQ(c->frameCount, 1) << cut;
    EXPECT_NE(c->warnings.at(0).what.find("dropped the partial last row"), std::string::npos);
  }
  // The same malformed number before the end of the file is an error.
  Error e = parseError(baseWith("4 5 6 90 0 0", "4 5 6 90 0 1e"));
  EXPECT_EQ(e.what, "unexpected character 'e' after a number in the motion row");
}

// #12 row lengths
TEST(BvhPolicy, RowShort) {
  Error e = parseError(policyFixture("row_short"));
  EXPECT_EQ(e.what, "motion row has 8 values, expected 9");
  EXPECT_EQ(e.file, "bad.bvh");
  EXPECT_EQ(e.line, 19);
  EXPECT_EQ(e.col, 16);
  EXPECT_FALSE(e.hint.empty());
  EXPECT_EQ(e.format(),
            "bad.bvh:19:16: error: motion row has 8 values, expected 9\nhint: " + e.hint);
}

TEST(BvhPolicy, WrappedRows) {
  Error e = parseError(policyFixture("wrapped_rows"));
  EXPECT_EQ(e.what, "motion row has 5 values, expected 9");
  EXPECT_EQ(e.line, 19);
  EXPECT_EQ(e.col, 10);
  EXPECT_NE(e.hint.find("rows may not wrap"), std::string::npos);
}

// #10 frame time
TEST(BvhPolicy, FrameTime2997) {
  motion::Clip clip = parseFixture("frame_time_29_97");
  EXPECT_EQ(clip.fps, 29.97);  // 1/0.033367 = 29.9697, within 0.1% of 29.97 (not of 30)
  EXPECT_DOUBLE_EQ(clip.frameTime, 0.033367);
  EXPECT_TRUE(clip.warnings.empty());
  // The nearest common rate within 0.1%: Frame Times written with 6 decimals.
  EXPECT_EQ(motion::snapFrameRate(1 / 0.041667), 24.0);  // 23.9998: also within 0.1% of 23.976
  EXPECT_EQ(motion::snapFrameRate(1 / 0.016667), 60.0);  // 59.9988: also near 59.94
  EXPECT_EQ(motion::snapFrameRate(1 / 0.041708), 23.976);
  EXPECT_EQ(motion::snapFrameRate(1 / 0.008333), 120.0);
  EXPECT_EQ(motion::snapFrameRate(119.9), 119.88);
  EXPECT_EQ(motion::snapFrameRate(119.5), 119.5);  // 0.3% from 119.88: kept
  EXPECT_EQ(motion::snapFrameRate(27.0), 27.0);
  EXPECT_EQ(motion::parseBvh("x.bvh", baseWith("0.0333333", ".0083333"))->fps, 120.0);
}

TEST(BvhPolicy, FrameTimeZero) {
  motion::Clip clip = parseFixture("frame_time_zero");
  EXPECT_EQ(clip.fps, 60.0);
  EXPECT_DOUBLE_EQ(clip.frameTime, 1.0 / 60.0);
  ASSERT_EQ(clip.warnings.size(), 1u);
  EXPECT_EQ(clip.warnings[0].line, 18);
  EXPECT_NE(clip.warnings[0].what.find("using 1/60 s"), std::string::npos);
  motion::Clip negative = motion::parseBvh("n.bvh", baseWith("0.0333333", "-0.5")).value();
  EXPECT_EQ(negative.fps, 60.0);
  EXPECT_EQ(negative.warnings.size(), 1u);
}

// #17 stray tokens on keyword lines
TEST(BvhPolicy, MotionTrailingToken) {
  motion::Clip clip = parseFixture("motion_trailing_token");
  expectBaseClip(clip);
  ASSERT_EQ(clip.warnings.size(), 1u);
  EXPECT_EQ(clip.warnings[0].what, "ignored 'animation_0' after MOTION");
  EXPECT_EQ(clip.warnings[0].line, 16);
}

TEST(BvhPolicy, HeaderVariants) {
  // A UTF-8 byte-order mark, "Frames:N" and "Time:N" without a space, and "Frames : N".
  expectBaseClip(motion::parseBvh("bom.bvh", "\xEF\xBB\xBF" + baseBvh()).value());
  expectBaseClip(motion::parseBvh("j.bvh", baseWith("Frames: 2\nFrame Time: 0.0333333",
                                                    "Frames:2\nFrame Time:0.0333333"))
                     .value());
  expectBaseClip(motion::parseBvh("s.bvh", baseWith("Frames: 2\nFrame Time: 0.0333333",
                                                    "FRAMES : 2\nframe time : 0.0333333"))
                     .value());
}

// #16 skip leading frames; #10 fps override
TEST(BvhPolicy, SkipFramesAndFpsOverride) {
  motion::LoadOptions o;
  o.skipFrames = 1;
  o.fps = 24;
  motion::Clip clip = motion::parseBvh("b.bvh", baseBvh(), o).value();
  ASSERT_EQ(clip.frameCount, 1);
  EXPECT_EQ(clip.row(0)[3], 90.0f);
  EXPECT_EQ(clip.fps, 24.0);
  EXPECT_EQ(clip.datasetFps, 24.0);
}

}  // namespace
}  // namespace mocast::testing
