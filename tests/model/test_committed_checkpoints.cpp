// Every checkpoint committed under assets/checkpoints (and extra/) beats zero-velocity at every
// reported horizon on its own test set, through `mocast eval --zero-velocity --json`: H3.6M S5
// (ltd8), the CMU test files at the model's frame step, or the BVH test clips its meta.json
// names. The data folder comes from meta.json; the errors are computed by eval, not here.
#include <filesystem>

#include <gtest/gtest.h>

#include "model_test_util.h"

namespace mocast::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> committedCheckpoints() {
  std::vector<std::string> out;
  const fs::path root = fs::path(sourceDir()) / "assets" / "checkpoints";
  for (const fs::path& dir : {root, root / "extra"}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (fs::exists(e.path() / "meta.json")) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The shared-data folder a checkpoint is tested on: its dataset's, or its BVH collection's (the
// recorded folder, taken from "data/" on so that another machine's copy is found).
std::string testFolder(const nlohmann::json& meta) {
  const std::string dataset = meta["dataset"];
  if (dataset != "bvh") return sharedData() + "/" + dataset;
  std::string folder = meta["training"]["bvh"]["folder"];
  const size_t at = folder.rfind("/data/");
  return sharedData() + "/" + (at == std::string::npos ? folder : folder.substr(at + 6));
}

const nlohmann::json* averageRow(const nlohmann::json& table, const std::string& model) {
  for (const auto& row : table["rows"])
    if (row["action"] == "average" && row["model"] == model) return &row;
  return nullptr;
}

TEST(CommittedCheckpoints, EachBeatsZeroVelocityAtEveryHorizonOnItsTestSet) {
  const std::vector<std::string> checkpoints = committedCheckpoints();
  ASSERT_GE(checkpoints.size(), 9u);
  for (const std::string& dir : checkpoints) {
    const nlohmann::json meta = nlohmann::json::parse(readText(dir + "/meta.json"));
    ProcessResult r =
        runProcess(shellQuote(mocastBinary()) + " eval --checkpoint " + shellQuote(dir) +
                   " --data " + shellQuote(testFolder(meta)) + " --zero-velocity --json");
    ASSERT_EQ(r.status, 0) << dir << "\n" << r.err;
    const nlohmann::json table = nlohmann::json::parse(r.out);
    const nlohmann::json* model = averageRow(table, meta["name"]);
    const nlohmann::json* zero = averageRow(table, "zero-velocity");
    ASSERT_TRUE(model && zero) << dir;
    const auto& ms = table["horizons_ms"];
    int compared = 0;
    for (size_t h = 0; h < ms.size(); ++h) {
      const auto& mine = (*model)["mpjpe_mm"][h];
      const auto& still = (*zero)["mpjpe_mm"][h];
      if (mine.is_null()) continue;  // the model's horizon stops short of this one
      ASSERT_TRUE(still.is_number()) << dir;
      ++compared;
      EXPECT_LT(mine.get<double>(), still.get<double>())
          << meta["name"] << " at " << ms[h] << " ms on " << testFolder(meta);
    }
    EXPECT_GE(compared, 4) << dir << ": fewer horizons than the tables report";
  }
}

}  // namespace
}  // namespace mocast::testing
