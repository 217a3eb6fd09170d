// Helpers shared by every test binary: where the real data and the source tree are. A missing
// shared data folder is a failure, never a skip.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace mocast::testing {

inline std::string envOr(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

// The shared data folder, as the build was configured (MOCAST_SHARED_DATA), checked to exist.
inline std::string sharedData() {
  std::string dir = envOr("MOCAST_SHARED_DATA", MOCAST_DEFAULT_SHARED_DATA);
  if (!std::filesystem::is_directory(dir)) {
    ADD_FAILURE() << "the shared data folder is missing: " << dir
                  << " (tests read real clips from ../shared/data; set MOCAST_SHARED_DATA)";
  }
  return dir;
}

inline std::string sourceDir() {
  return envOr("MOCAST_SOURCE_DIR", MOCAST_DEFAULT_SOURCE_DIR);
}
inline std::string buildDir() {
  return envOr("MOCAST_BUILD_DIR", MOCAST_DEFAULT_BUILD_DIR);
}

// In-process tests load the model plugin from beside the mocast executable, not beside the test
// binary (unless MOCAST_MODEL_PLUGIN names one).
inline void useBuiltModelPlugin() {
  setenv("MOCAST_MODEL_PLUGIN", (buildDir() + "/libmocast_model.so").c_str(), 0);
}

// A fresh empty folder under the build tree for one test's outputs.
inline std::string scratchDir(const std::string& name) {
  std::filesystem::path p = std::filesystem::path(buildDir()) / "test-scratch" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace mocast::testing
