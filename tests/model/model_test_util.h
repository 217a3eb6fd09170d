// Helpers for the model tests (no LibTorch): running the Python references in tests/reference/
// and the mocast binary as subprocesses, and reading the tensors PyTorch saved through mocast's
// own state-dict reader.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/state_dict.h"
#include "test_support.h"

namespace mocast::testing {

// Debian's Python, which has torch and numpy (the `python3` on PATH may not).
inline const char* kPython = "/usr/bin/python3";

inline std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

struct ProcessResult {
  int status = -1;  // exit status; 128 + signal when killed by one
  std::string out, err;
};

// Runs `command` through the shell (optionally in `cwd`) with the test environment, capturing
// stdout and stderr separately.
inline ProcessResult runProcess(const std::string& command, const std::string& cwd = "") {
  static int counter = 0;
  std::string base = (std::filesystem::path(buildDir()) / "test-scratch").string();
  std::filesystem::create_directories(base);
  std::string stem = base + "/proc-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  std::string full = (cwd.empty() ? "" : "cd " + shellQuote(cwd) + " && ") + "( " + command +
                     " ) >" + shellQuote(stem + ".out") + " 2>" + shellQuote(stem + ".err");
  int raw = std::system(full.c_str());
  ProcessResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : WIFSIGNALED(raw) ? 128 + WTERMSIG(raw) : -1;
  r.out = readText(stem + ".out");
  r.err = readText(stem + ".err");
  std::filesystem::remove(stem + ".out");
  std::filesystem::remove(stem + ".err");
  return r;
}

inline std::string referenceScript(const std::string& name) {
  return (std::filesystem::path(sourceDir()) / "tests" / "reference" / name).string();
}

// `/usr/bin/python3 tests/reference/SCRIPT ARGS` → parsed JSON stdout (null on failure, with a
// test failure that shows stderr).
inline nlohmann::json runReferenceJson(const std::string& script, const std::string& args) {
  ProcessResult r =
      runProcess(std::string(kPython) + " " + shellQuote(referenceScript(script)) + " " + args);
  if (r.status != 0) {
    ADD_FAILURE() << script << " " << args << " failed (" << r.status << "):\n" << r.err;
    return nullptr;
  }
  nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  if (j.is_discarded()) ADD_FAILURE() << script << " printed no JSON:\n" << r.out.substr(0, 2000);
  return j;
}

inline std::string mocastBinary() {
  return (std::filesystem::path(buildDir()) / "mocast").string();
}

// Tensors of a torch.save'd dict by name, read with mocast's reader (values as double).
inline std::map<std::string, model::TensorData> readTensors(const std::string& path) {
  std::map<std::string, model::TensorData> out;
  auto sd = model::readStateDict(path);
  if (!sd) {
    ADD_FAILURE() << sd.error().format();
    return out;
  }
  for (auto& t : sd->tensors) out[t.name] = t;
  return out;
}

// The error contract of every CLI command: exit status 2, a `FILE:LINE:COL: error: WHAT` line
// (FILE containing `fileFragment`, WHAT containing `whatFragment`) followed by a `hint:` line.
inline void expectCliError(const ProcessResult& r, const std::string& fileFragment,
                           const std::string& whatFragment) {
  EXPECT_EQ(r.status, 2) << "stderr:\n" << r.err << "\nstdout:\n" << r.out;
  std::istringstream lines(r.err);
  std::string line, errorLine, hintLine;
  while (std::getline(lines, line)) {
    if (errorLine.empty() && line.find(": error: ") != std::string::npos) {
      errorLine = line;
      std::getline(lines, hintLine);
    }
  }
  ASSERT_FALSE(errorLine.empty()) << "no error line in:\n" << r.err;
  std::string location = errorLine.substr(0, errorLine.find(": error: "));
  // FILE:LINE:COL with numeric LINE and COL.
  size_t c2 = location.rfind(':'), c1 = c2 == std::string::npos ? c2 : location.rfind(':', c2 - 1);
  ASSERT_NE(c1, std::string::npos) << errorLine;
  EXPECT_NE(location.substr(0, c1).find(fileFragment), std::string::npos) << errorLine;
  EXPECT_EQ(location.substr(c1 + 1, c2 - c1 - 1).find_first_not_of("0123456789"), std::string::npos)
      << errorLine;
  EXPECT_EQ(location.substr(c2 + 1).find_first_not_of("0123456789"), std::string::npos)
      << errorLine;
  EXPECT_NE(errorLine.find(whatFragment), std::string::npos) << errorLine;
  EXPECT_EQ(hintLine.rfind("hint: ", 0), 0u) << "no hint line after: " << errorLine;
  EXPECT_GT(hintLine.size(), 8u);
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Segmentation"), std::string::npos) << r.err;
}

// The BVH training config `base` with data_dir pointing at the shared clips and `change` merged
// in, written to a scratch file named after `name`; returns its path.
inline std::string bvhConfigVariant(const std::string& base, const std::string& name,
                                    const nlohmann::json& change) {
  nlohmann::json j = nlohmann::json::parse(readText(base));
  j["data_dir"] = sharedData() + "/bvh";
  j.merge_patch(change);
  std::string path = scratchDir("bvh-config-" + name) + "/config.json";
  writeText(path, j.dump(2));
  return path;
}

// An `mocast eval --json` table of a BVH collection scored with one model and zero-velocity:
// one average row each, over the test file's 8 windows, with positive errors.
inline void expectModelAndZeroVelocityAverages(const nlohmann::json& table) {
  int averages = 0;
  for (const auto& row : table["rows"]) {
    if (row["action"] != "average") continue;
    ++averages;
    EXPECT_EQ(row["windows"], 8);
    for (const auto& v : row["mpjpe_mm"])
      EXPECT_TRUE(v.is_number() && v.get<double>() > 0) << row.dump();
  }
  EXPECT_EQ(averages, 2);  // the trained model and zero-velocity
}

}  // namespace mocast::testing
