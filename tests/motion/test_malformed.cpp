// Malformed input: every case of bvh_fixtures.h's table gives its own error text at its own line
// and column, quickly and without a crash; hostile sizes (deep nesting, huge Frames: claims) stay
// fast and small; and nothing is written when writing fails.
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "base/file_io.h"
#include "bvh_fixtures.h"
#include "motion/bvh_reader.h"
#include "motion/bvh_writer.h"
#include "motion/expmap_reader.h"
#include "motion_test_util.h"

namespace mocast::testing {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Result<motion::Clip> parseCase(const MalformedCase& c) {
  std::string path = c.name + "." + c.ext;
  return c.ext == "bvh" ? motion::parseBvh(path, c.text) : motion::parseExpmap(path, c.text);
}

TEST(Malformed, AtLeast25DistinctCases) {
  auto cases = malformedCases();
  EXPECT_GE(cases.size(), 25u);
  std::set<std::string> names;
  for (auto& c : cases) EXPECT_TRUE(names.insert(c.name).second) << c.name;
}

TEST(Malformed, EachCaseGivesItsErrorAtItsPlace) {
  for (const MalformedCase& c : malformedCases()) {
    SCOPED_TRACE(c.name);
    auto t0 = std::chrono::steady_clock::now();
    auto clip = parseCase(c);
    EXPECT_LT(secondsSince(t0), 2.0);
    ASSERT_FALSE(clip.ok()) << "parsed without an error";
    const Error& e = clip.error();
    EXPECT_EQ(e.what, c.what);
    EXPECT_EQ(e.line, c.line);
    EXPECT_EQ(e.col, c.col);
    EXPECT_EQ(e.file, c.name + "." + c.ext);
    EXPECT_FALSE(e.hint.empty());
    EXPECT_EQ(e.what.find('\n'), std::string::npos);
    EXPECT_EQ(e.format(), e.file + ":" + std::to_string(c.line) + ":" + std::to_string(c.col) +
                              ": error: " + c.what + "\nhint: " + e.hint);
  }
}

TEST(Malformed, TruncatedAtEveryByteNeverCrashes) {
  // Every prefix of a valid file either parses (with warnings) or gives an error with a line.
  const std::string b = baseBvh();
  for (size_t n = 0; n < b.size(); ++n) {
    auto clip = motion::parseBvh("cut.bvh", b.substr(0, n));
    if (!clip.ok()) {
      EXPECT_GE(clip.error().line, 1) << n;
      EXPECT_FALSE(clip.error().hint.empty()) << n;
    } else {
      EXPECT_LE(clip->frameCount, 2) << n;
    }
  }
  const std::string row = expmapRow(99) + expmapRow(99);
  for (size_t n = 0; n < row.size(); n += 7) {
    auto clip = motion::parseExpmap("cut.txt", row.substr(0, n), motion::Format::H36m);
    if (clip.ok()) EXPECT_LE(clip->frameCount, 2);
  }
}

TEST(Malformed, DeepNestingFailsFastWithoutRecursion) {
  // 100,000 nested joints: the depth error comes at joint 1001 (line 3·1000 + 1), quickly.
  std::string text = deeplyNestedBvh(100000);
  auto t0 = std::chrono::steady_clock::now();
  auto clip = motion::parseBvh("deep.bvh", text);
  EXPECT_LT(secondsSince(t0), 1.0);
  ASSERT_FALSE(clip.ok());
  EXPECT_EQ(clip.error().what, "joints nest more than 1000 deep");
  // 999 levels are fine, and FK walks them without recursion either.
  std::string ok = deeplyNestedBvh(999);
  for (int i = 0; i < 999; ++i) ok += "}\n";
  ok += "MOTION\nFrames: 1\nFrame Time: 0.01\n\n";
  auto deep = motion::parseBvh("ok.bvh", ok);
  ASSERT_TRUE(deep.ok()) << deep.error().format();
  EXPECT_EQ(deep->skeleton.jointCount(), 999);
  EXPECT_EQ(deep->frameCount, 1);
  motion::FkOptions o;
  o.toMillimetres = false;
  motion::Positions p = motion::forwardKinematics(*deep, o);
  EXPECT_NEAR(p.at(0, 998)[1], 998.0, 1e-3);  // 998 bones of length 1 straight up
}

TEST(Malformed, HugeFramesClaimOnATinyFile) {
  // The claim is not trusted for allocation: a 2-row file claiming 2e9 frames reads fast, keeps
  // 2 rows and a small buffer, and warns.
  std::string text = baseWith("Frames: 2", "Frames: 2000000000");
  auto t0 = std::chrono::steady_clock::now();
  auto clip = motion::parseBvh("claim.bvh", text);
  EXPECT_LT(secondsSince(t0), 0.5);
  ASSERT_TRUE(clip.ok());
  EXPECT_EQ(clip->frameCount, 2);
  EXPECT_LT(clip->values.capacity(), 10000u);
  ASSERT_EQ(clip->warnings.size(), 1u);
  EXPECT_EQ(clip->warnings[0].what, "Frames: says 2000000000 but the file has 2 rows");
  // Without channels, the rows are empty lines: they are counted, not the claim believed.
  auto empty = motion::parseBvh("empty-rows.bvh",
                                "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\n"
                                "MOTION\nFrames: 2000000000\nFrame Time: 0.01\n\n\n\n");
  ASSERT_TRUE(empty.ok()) << empty.error().format();
  EXPECT_EQ(empty->frameCount, 3);
  EXPECT_EQ(empty->warnings.at(0).what, "Frames: says 2000000000 but the file has 3 rows");
  auto valued = motion::parseBvh("x.bvh",
                                 "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\n}\n"
                                 "MOTION\nFrames: 1\nFrame Time: 0.01\n\n 0\n");
  ASSERT_FALSE(valued.ok());
  EXPECT_EQ(valued.error().what, "motion row has a value, but no joint declares channels");
  EXPECT_EQ(valued.error().line, 10);
  EXPECT_EQ(valued.error().col, 2);
}

TEST(Malformed, FrameRangeWithAHugeStep) {
  // START + STEP past INT_MAX must end the range, not wrap around.
  motion::Clip clip = motion::parseBvh("b.bvh", baseBvh()).value();
  motion::FkOptions o;
  o.frames = {1, -1, std::numeric_limits<int>::max()};
  motion::Positions p = motion::forwardKinematics(clip, o);
  ASSERT_EQ(p.frames, 1);
  EXPECT_EQ(p.frameIndex[0], 1);
  o.frames = {std::numeric_limits<int>::max(), -1, std::numeric_limits<int>::max()};
  EXPECT_EQ(motion::forwardKinematics(clip, o).frames, 0);
}

TEST(Malformed, OffsetsThatAddUpPastFloatRange) {
  // Each value is below 3.4e38 and accepted; their sum is not a float: FK gives +infinity.
  motion::Clip clip =
      motion::parseBvh("big.bvh", replaced(baseWith("OFFSET 0 10 0", "OFFSET 0 3e38 0"), "4 5 6 90",
                                           "4 3e38 6 0", true))
          .value();
  motion::FkOptions o;
  o.toMillimetres = false;
  motion::Positions p = motion::forwardKinematics(clip, o);
  EXPECT_EQ(p.at(1, 0)[1], 3e38f);
  EXPECT_TRUE(std::isinf(p.at(1, 1)[1]) && p.at(1, 1)[1] > 0);
}

TEST(Malformed, ExpmapWithAForcedFormat) {
  // A short row that is not the last one is an error (a short last row is a cut-off file).
  auto clip = motion::parseExpmap("cmu.txt", expmapRow(99) + expmapRow(99), motion::Format::Cmu);
  ASSERT_FALSE(clip.ok());
  EXPECT_EQ(clip.error().what, "row has 99 values, expected 117");
  EXPECT_EQ(clip.error().line, 1);
}

TEST(Malformed, FilesThatCannotBeRead) {
  const std::string dir = scratchDir("malformed-files");
  auto missing = motion::loadClip(dir + "/nope.bvh");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().what, "cannot open file: No such file or directory");
  auto folder = motion::loadClip(dir);
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().what, "is a directory, not a file");
  ASSERT_TRUE(writeFileAtomic(dir + "/mystery.dat", "just words\n").ok());
  auto unknown = motion::loadClip(dir + "/mystery.dat");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().what, "unknown clip format");
  // Content sniffing without an extension.
  ASSERT_TRUE(writeFileAtomic(dir + "/clip", baseBvh()).ok());
  EXPECT_TRUE(motion::loadClip(dir + "/clip").ok());
}

// --- nothing is written on error ---------------------------------------------------------------

std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> out;
  for (auto& e : std::filesystem::directory_iterator(dir))
    out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(NothingWrittenOnError, SaveToAMissingFolder) {
  const std::string dir = scratchDir("save-missing-folder");
  motion::Clip clip = motion::parseBvh("b.bvh", baseBvh()).value();
  Status s = motion::saveBvh(clip, dir + "/no/such/folder/out.bvh");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().what, "the output folder does not exist");
  EXPECT_FALSE(s.error().hint.empty());
  EXPECT_TRUE(listing(dir).empty());
}

TEST(NothingWrittenOnError, ExpmapClipNotConverted) {
  const std::string dir = scratchDir("save-expmap");
  motion::Clip clip = motion::parseExpmap("h.txt", expmapRow(99)).value();
  Status s = motion::saveBvh(clip, dir + "/out.bvh");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().what, "exp-map channels cannot be written to BVH directly");
  EXPECT_TRUE(listing(dir).empty());
}

TEST(NothingWrittenOnError, FailedProducerLeavesNoTemporary) {
  const std::string dir = scratchDir("save-producer");
  Status s = writeAtomicWith(dir + "/out.bin", [](const std::string& tmp) -> Status {
    EXPECT_TRUE(writeFileAtomic(tmp, "half").ok());
    return makeError(tmp, 0, 0, "producer failed", "none");
  });
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(listing(dir).empty());
}

TEST(NothingWrittenOnError, ExistingFileIsKeptWhenTheTargetIsADirectory) {
  // Renaming onto a directory fails: the temporary file is removed, the directory untouched.
  const std::string dir = scratchDir("save-onto-dir");
  std::filesystem::create_directory(dir + "/out.bvh");
  motion::Clip clip = motion::parseBvh("b.bvh", baseBvh()).value();
  Status s = motion::saveBvh(clip, dir + "/out.bvh");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"out.bvh"}));
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/out.bvh"));
}

TEST(NothingWrittenOnError, SuccessfulSaveLeavesOnlyTheFile) {
  const std::string dir = scratchDir("save-ok");
  motion::Clip clip = motion::parseBvh("b.bvh", baseBvh()).value();
  ASSERT_TRUE(motion::saveBvh(clip, dir + "/out.bvh").ok());
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"out.bvh"}));
}

}  // namespace
}  // namespace mocast::testing
