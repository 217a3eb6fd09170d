// Runs `mocast view --hidden` on a script under the test's display and returns the script's
// report: the one way the window tests start the real viewer. ${SCRATCH} in the script text
// becomes the scratch folder, which is also the viewer's settings folder.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "test_support.h"

namespace mocast::testing {

struct ViewerRun {
  std::string extraArgs;  // after the script options, e.g. "--units m CLIP"
  bool saveSettings = false;
  std::string logName = "log.txt";
};

// The report (null when the viewer wrote none); a non-zero exit fails the test with the log.
inline nlohmann::json runViewerScript(const std::string& scriptText, const std::string& scratch,
                                      const ViewerRun& run = {}) {
  const std::string script =
      std::regex_replace(scriptText, std::regex("\\$\\{SCRATCH\\}"), scratch);
  const std::string scriptPath = scratch + "/script.json", report = scratch + "/report.json";
  std::ofstream(scriptPath) << script;
  std::filesystem::remove(report);
  const std::string log = scratch + "/" + run.logName;
  const std::string command =
      "cd '" + sourceDir() + "' && MOCAST_CONFIG_DIR='" + scratch + "' '" + buildDir() +
      "/mocast' view --hidden" + (run.saveSettings ? "" : " --no-save") + " --script '" +
      scriptPath + "' --script-report '" + report + "' " + run.extraArgs + " > '" + log + "' 2>&1";
  int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << slurp(log);
  if (!std::filesystem::exists(report)) return nlohmann::json();
  return nlohmann::json::parse(slurp(report));
}

}  // namespace mocast::testing
