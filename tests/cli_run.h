// Running the built `mocast` binary as the user runs it, for the CLI tests of every module: a
// fresh working folder per run, stdout and stderr captured, and the user-error contract (status
// 2, nothing on stdout, the error and hint lines, no file left behind).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace mocast::testing {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliRun {
  int status = -1;
  std::string out, err;
  std::vector<std::string> leftInCwd;  // files the command left in its working folder
};

// Runs `mocast ARGS` (a shell-quoted string) in a fresh empty folder, stdout and stderr captured
// outside it. `prefix` goes before the command (e.g. a ulimit).
inline CliRun mocast(const std::string& args, const std::string& prefix = "") {
  // One folder per run, named after the test: ctest runs tests in parallel processes.
  static int counter = 0;
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string base = scratchDir(std::string("cli-") + test->test_suite_name() + "." +
                                      test->name() + "-" + std::to_string(counter++));
  const std::string cwd = base + "/cwd";
  std::filesystem::create_directories(cwd);
  std::string cmd = "cd '" + cwd + "' && " + prefix + " '" + buildDir() + "/mocast' " + args +
                    " > '" + base + "/out' 2> '" + base + "/err'";
  int st = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(base + "/out");
  r.err = slurp(base + "/err");
  for (auto& e : std::filesystem::directory_iterator(cwd))
    r.leftInCwd.push_back(e.path().filename().string());
  return r;
}

inline std::string data(const std::string& rel) {
  return sharedData() + "/" + rel;
}
inline std::string q(const std::string& path) {
  return "'" + path + "'";
}

inline nlohmann::json parseJson(const CliRun& r) {
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON: " << e.what() << "\n" << r.out.substr(0, 300);
    return nlohmann::json::object();
  }
}

// A user error: status 2, nothing on stdout, exactly the error line and a hint line on stderr.
inline void expectUserError(const CliRun& r, const std::string& firstLine) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 200);
  std::vector<std::string> lines;
  std::stringstream s(r.err);
  for (std::string l; std::getline(s, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 2u) << r.err;
  EXPECT_EQ(lines[0], firstLine);
  EXPECT_EQ(lines[1].rfind("hint: ", 0), 0u) << lines[1];
  EXPECT_GT(lines[1].size(), 6u);
  EXPECT_TRUE(r.leftInCwd.empty()) << r.leftInCwd[0];
}

}  // namespace mocast::testing
