// The test windows (protocol.h, numpy_random.h; docs/models.md §7) against numpy itself and a
// Python re-implementation of LearnTrajDep's find_indices_srnn / find_indices_256 and its CMU
// draw (tests/reference/protocol_reference.py), on the real frame counts of the shared S5 and
// CMU test files, through the C++ API and `mocast eval --list-windows --json`.
#include <gtest/gtest.h>

#include "model/numpy_random.h"
#include "model/protocol.h"
#include "model_test_util.h"

namespace mocast::model {
namespace {

using testing::mocastBinary;
using testing::runProcess;
using testing::runReferenceJson;
using testing::sharedData;
using testing::shellQuote;

// Windows of the real data, computed once by the reference.
const nlohmann::json& referenceWindows() {
  static const nlohmann::json j =
      runReferenceJson("protocol_reference.py", "windows " + shellQuote(sharedData()));
  return j;
}

TEST(NumpyRandom, RandintEqualsNumpyForSeveralSeedsAndRanges) {
  // Ranges that are and are not powers of two, tiny, LTD's own, and the 32-bit limit.
  const std::vector<std::string> cases = {"1234567890:16:1350:64",
                                          "1234567890:16:1111:64",
                                          "1234567890:0:1024:64",
                                          "1234567890:0:1025:64",
                                          "0:0:2:64",
                                          "1:0:3:64",
                                          "42:-5:7:64",
                                          "7:100:101:8",
                                          "2147483647:0:65536:64",
                                          "4294967295:0:1000000007:32",
                                          "99:0:2147483648:32",
                                          "5:0:4294967296:32",
                                          "123:3:4:8",
                                          "31337:0:255:64",
                                          "31337:0:256:64",
                                          "31337:0:257:64"};
  std::string args;
  for (const auto& c : cases) args += " " + c;
  nlohmann::json ref = runReferenceJson("protocol_reference.py", "randint" + args);
  ASSERT_FALSE(ref.is_null());
  for (const auto& c : cases) {
    std::uint32_t seed;
    long long lo, hi;
    int count;
    ASSERT_EQ(std::sscanf(c.c_str(), "%u:%lld:%lld:%d", &seed, &lo, &hi, &count), 4);
    NumpyRandomState rng(seed);
    std::vector<long long> got;
    for (int i = 0; i < count; ++i) got.push_back(rng.randint(lo, hi));
    EXPECT_EQ(nlohmann::json(got), ref[c]) << c;
  }
}

TEST(TestWindows, H36mStartsEqualFindIndicesOnRealFrameCounts) {
  const nlohmann::json& ref = referenceWindows();
  ASSERT_FALSE(ref.is_null());
  ASSERT_EQ(ref["h36m"].size(), 11u);  // S5 has both subactions of 11 actions (docs/data.md §7)
  for (const auto& a : ref["h36m"]) {
    int n1 = a["frames"][0], n2 = a["frames"][1];
    std::string action = a["action"];
    EXPECT_EQ(nlohmann::json(h36mWindowStarts(n1, n2, 4, 10)), a["ltd8_in10"]) << action;
    EXPECT_EQ(nlohmann::json(h36mWindowStarts(n1, n2, 128, 10)), a["hri256_in10"]) << action;
    EXPECT_EQ(nlohmann::json(h36mWindowStarts(n1, n2, 128, 50)), a["hri256_in50"]) << action;
  }
}

TEST(TestWindows, CmuStartsEqualTheLtdDrawOnRealFrameCounts) {
  const nlohmann::json& ref = referenceWindows();
  ASSERT_FALSE(ref.is_null());
  ASSERT_EQ(ref["cmu"].size(), 6u);
  for (const auto& f : ref["cmu"])
    EXPECT_EQ(nlohmann::json(cmuWindowStarts(f["frames"], 10)), f["ltd8_in10"]) << f["action"];
}

TEST(TestWindows, BuildTestSetUsesTheRealFilesAndDrawOrder) {
  const nlohmann::json& ref = referenceWindows();
  ASSERT_FALSE(ref.is_null());
  auto set = buildTestSet(Dataset::H36m, sharedData() + "/h36m", Protocol::Ltd8, 10, 10);
  ASSERT_TRUE(set.ok()) << set.error().format();
  EXPECT_EQ(set->incomplete,
            (std::vector<std::string>{"discussion", "directions", "sittingdown", "waiting"}));
  ASSERT_EQ(set->windows.size(), 8u * ref["h36m"].size());
  for (size_t a = 0; a < ref["h36m"].size(); ++a) {
    const auto& r = ref["h36m"][a];
    EXPECT_EQ(set->actions[a], r["action"].get<std::string>());
    // Frame counts at 25 Hz as the reference counts them from the text files.
    EXPECT_EQ(set->split.sequences[2 * a].frames, r["frames"][0].get<int>());
    EXPECT_EQ(set->split.sequences[2 * a + 1].frames, r["frames"][1].get<int>());
    for (int k = 0; k < 8; ++k) {
      const TestWindow& w = set->windows[8 * a + k];
      EXPECT_EQ(w.firstFrame, r["ltd8_in10"][k].get<int>()) << r["action"] << " window " << k;
      EXPECT_EQ(w.subaction, k < 4 ? 1 : 2);
      EXPECT_EQ(w.action, r["action"].get<std::string>());
    }
  }
  auto cmu = buildTestSet(Dataset::Cmu, sharedData() + "/cmu", Protocol::Ltd8, 10, 25);
  ASSERT_TRUE(cmu.ok()) << cmu.error().format();
  EXPECT_EQ(cmu->incomplete, (std::vector<std::string>{"basketball_signal", "directing_traffic"}));
  ASSERT_EQ(cmu->windows.size(), 48u);
  for (size_t f = 0; f < ref["cmu"].size(); ++f) {
    EXPECT_EQ(cmu->split.sequences[f].frames, ref["cmu"][f]["frames"].get<int>());
    for (int k = 0; k < 8; ++k)
      EXPECT_EQ(cmu->windows[8 * f + k].firstFrame, ref["cmu"][f]["ltd8_in10"][k].get<int>());
  }
}

// At frame step 5 (24 Hz) each CMU window predicts from the moment of the file LTD's draw does,
// on the nearest frame, as the reference computes it; a file too short for one window of 10 + 25
// frames (running_1, 33 frames) leaves its action out. The frames are every fifth of the file,
// labelled at their true rate.
TEST(TestSets, CmuWindowsAtAnotherFrameStepPredictFromLtdsMoments) {
  const nlohmann::json& ref = referenceWindows();
  auto cmu = buildTestSet(Dataset::Cmu, sharedData() + "/cmu", Protocol::Ltd8, 10, 25, 0, 5);
  ASSERT_TRUE(cmu.ok()) << cmu.error().format();
  EXPECT_EQ(cmu->incomplete,
            (std::vector<std::string>{"basketball_signal", "directing_traffic", "running"}));
  EXPECT_EQ(cmu->tooShort, (std::vector<std::string>{"running"}));
  EXPECT_NEAR(cmu->frameMs, 1000.0 / 24, 1e-9);
  size_t w = 0;
  for (size_t f = 0; f < ref["cmu"].size(); ++f) {
    const nlohmann::json& r = ref["cmu"][f];
    EXPECT_EQ(cmu->split.sequences[f].frames, r["frames_step5"].get<int>()) << r["action"];
    EXPECT_DOUBLE_EQ(cmu->split.sequences[f].fps, 24.0);
    if (r["step5_in10"].is_null()) continue;
    for (int k = 0; k < 8; ++k, ++w) {
      ASSERT_LT(w, cmu->windows.size());
      EXPECT_EQ(cmu->windows[w].action, r["action"].get<std::string>());
      EXPECT_EQ(cmu->windows[w].firstFrame, r["step5_in10"][k].get<int>()) << r["action"] << k;
    }
  }
  EXPECT_EQ(w, cmu->windows.size());
  auto every = loadDatasetSequence(sharedData() + "/cmu/test/walking/walking_1.txt", 1);
  ASSERT_TRUE(every.ok());
  const motion::Positions& fifth = cmu->split.sequences[4];
  for (int k : {0, 1, 37, fifth.frames - 1})
    for (int i = 0; i < 3 * fifth.joints; ++i)
      ASSERT_FLOAT_EQ(fifth.frame(k)[i], every->frame(5 * k)[i]) << k;
}

// `mocast eval --list-windows --json` → [[action, subaction, first_frame], ...].
std::vector<std::tuple<std::string, int, int>> listedWindows(const std::string& args) {
  auto r = runProcess(shellQuote(mocastBinary()) + " eval --list-windows --json " + args);
  EXPECT_EQ(r.status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  std::vector<std::tuple<std::string, int, int>> out;
  if (j.is_discarded() || !j.contains("windows")) {
    ADD_FAILURE() << "no JSON from --list-windows: " << r.out.substr(0, 500);
    return out;
  }
  for (const auto& w : j["windows"])
    out.emplace_back(w["action"], w["subaction"], w["first_frame"]);
  return out;
}

TEST(TestWindows, ListWindowsCommandEqualsTheReference) {
  const nlohmann::json& ref = referenceWindows();
  ASSERT_FALSE(ref.is_null());
  for (const auto& [protocol, key, inputN] :
       {std::tuple<std::string, std::string, int>{"ltd8", "ltd8_in10", 10},
        {"hri256", "hri256_in50", 50}}) {
    std::vector<std::tuple<std::string, int, int>> expected;
    for (const auto& a : ref["h36m"]) {
      const auto& starts = a[key];
      const size_t half = starts.size() / 2;
      for (size_t k = 0; k < starts.size(); ++k)
        expected.emplace_back(a["action"], k < half ? 1 : 2, starts[k]);
    }
    EXPECT_EQ(listedWindows("--data " + shellQuote(sharedData() + "/h36m") + " --protocol " +
                            protocol + " --input-n " + std::to_string(inputN)),
              expected)
        << protocol;
  }
  std::vector<std::tuple<std::string, int, int>> expected;
  for (const auto& f : ref["cmu"])
    for (const auto& s : f["ltd8_in10"]) expected.emplace_back(f["action"], f["file"], s);
  EXPECT_EQ(listedWindows("--data " + shellQuote(sharedData() + "/cmu")), expected);
}

}  // namespace
}  // namespace mocast::model
