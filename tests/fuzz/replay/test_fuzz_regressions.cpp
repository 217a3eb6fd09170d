// Replays every saved fuzz input (tests/fuzz/regressions/<target>/*) through the entry point of
// the fuzz target it was found by. Each one crashed (or broke a check) once; here it must run
// through (the reader may still refuse it). fuzz_entry_points.h aborts on a broken check.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include <gtest/gtest.h>

#include "fuzz_entry_points.h"
#include "test_support.h"

namespace mocast::testing {
namespace {

namespace fs = std::filesystem;

std::string regressionsDir() {
  return sourceDir() + "/tests/fuzz/regressions";
}

TEST(FuzzRegressions, FoldersAreFuzzTargets) {
  std::set<std::string> known;
  for (const auto& t : fuzz::kTargets) known.insert(t.name);
  ASSERT_TRUE(fs::is_directory(regressionsDir())) << regressionsDir();
  for (const auto& e : fs::directory_iterator(regressionsDir()))
    if (e.is_directory()) EXPECT_TRUE(known.count(e.path().filename().string())) << e.path();
}

TEST(FuzzRegressions, EverySavedInputRunsThrough) {
  int replayed = 0;
  for (const auto& t : fuzz::kTargets) {
    const fs::path dir = fs::path(regressionsDir()) / t.name;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (!e.is_regular_file() || e.path().filename().string()[0] == '.') continue;
      SCOPED_TRACE(e.path().string());
      std::ifstream in(e.path(), std::ios::binary);
      std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_EQ(t.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0);
      ++replayed;
    }
  }
  std::printf("replayed %d saved fuzz inputs\n", replayed);
}

TEST(FuzzRegressions, EntryPointsRunOnFixtures) {
  // The entry points themselves work (so that a replay would notice a crash): a valid BVH goes
  // through FK, the writer and back; empty input is refused politely by every reader.
  const std::string bvh =
      "HIERARCHY\nROOT A{{\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
      "JOINT {{\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n10 20 30\n";
  EXPECT_EQ(fuzz::fuzzBvh(reinterpret_cast<const std::uint8_t*>(bvh.data()), bvh.size()), 0);
  static const std::uint8_t nothing[1] = {0};
  for (const auto& t : fuzz::kTargets) EXPECT_EQ(t.run(nothing, 0), 0) << t.name;
}

}  // namespace
}  // namespace mocast::testing
