// A training config a person wrote is refused at the place of the mistake: a syntax error at its
// line and column, a refused setting at its key's line, as FILE:LINE:COL in `mocast train`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "model/train_config.h"
#include "model_test_util.h"

namespace {

namespace fs = std::filesystem;
using namespace mocast::testing;

std::string writeConfig(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "mocast_config_errors";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

TEST(TrainConfigErrors, ASyntaxErrorIsReportedAtItsLineAndColumn) {
  // Line 3, column 11 is the 'l' of the unquoted ltd.
  const std::string path =
      writeConfig("syntax.json", "{\n  \"name\": \"x\",\n  \"arch\": ltd\n}\n");
  auto config = mocast::model::readTrainConfig(path);
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.error().line, 3);
  EXPECT_EQ(config.error().col, 11);
  EXPECT_NE(config.error().what.find("not valid JSON"), std::string::npos);
  expectCliError(runProcess(mocastBinary() + " train --config " + path), "syntax.json",
                 "not valid JSON");
}

TEST(TrainConfigErrors, ARefusedSettingIsReportedAtItsKey) {
  // The unknown architecture on line 4 and the unknown setting on line 5, each at its key's quote.
  const std::string arch = writeConfig(
      "arch.json", "{\n  \"name\": \"x\",\n  \"dataset\": \"cmu\",\n    \"arch\": \"ltdx\"\n}\n");
  auto refused = mocast::model::readTrainConfig(arch);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().line, 4);
  EXPECT_EQ(refused.error().col, 5);
  EXPECT_NE(refused.error().what.find("'arch'"), std::string::npos);

  const std::string unknown = writeConfig(
      "unknown.json",
      "{\n  \"name\": \"x\",\n  \"arch\": \"ltd\",\n  \"dataset\": \"cmu\",\n  \"epoch\": 3\n}\n");
  auto notKnown = mocast::model::readTrainConfig(unknown);
  ASSERT_FALSE(notKnown.ok());
  EXPECT_EQ(notKnown.error().line, 5);
  EXPECT_EQ(notKnown.error().col, 3);
  EXPECT_NE(notKnown.error().what.find("not a known setting"), std::string::npos);
  expectCliError(runProcess(mocastBinary() + " train --config " + unknown), "unknown.json",
                 "'epoch'");
}
