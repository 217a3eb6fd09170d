// Helpers for the motion tests: walking the shared data folder, the numbers that
// docs/data.md §7 states for its files, the shipped joint maps, running a helper process, and an
// independent check of the bone-length invariant of forward kinematics.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "motion/clip.h"
#include "motion/fk.h"
#include "motion/joint_map.h"
#include "motion/load.h"
#include "test_support.h"

namespace mocast::testing {

// Every regular file under `dir` whose name ends in `ext`, sorted (fails when there is none).
inline std::vector<std::string> filesUnder(const std::string& dir, const std::string& ext) {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    const std::string p = it->path().string();
    if (it->is_regular_file() && p.size() >= ext.size() &&
        p.compare(p.size() - ext.size(), ext.size(), ext) == 0)
      out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  EXPECT_FALSE(out.empty()) << "no *" << ext << " files under " << dir;
  return out;
}

inline std::string fileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

// The BVH files of docs/data.md §7.4's table: the top of bvh/, not bvh/bandai-dataset-1/.
inline std::vector<std::string> readmeTableBvhFiles() {
  std::vector<std::string> out;
  for (const std::string& p : filesUnder(sharedData() + "/bvh", ".bvh"))
    if (std::filesystem::path(p).parent_path() == std::filesystem::path(sharedData() + "/bvh"))
      out.push_back(p);
  return out;
}

// Bandai-Namco dataset-1 clips: bvh/bandai1_*.bvh and bvh/bandai-dataset-1/dataset-1_*.bvh.
inline bool isBandaiClip(const std::string& path) {
  const std::string name = fileName(path);
  return name.rfind("bandai", 0) == 0 || name.rfind("dataset-1_", 0) == 0;
}
inline std::string stem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

// docs/data.md §7.2: frames per H3.6M S5 file.
inline const std::map<std::string, int>& readmeS5Frames() {
  static const std::map<std::string, int> m = {
      {"directions_2", 2067}, {"eating_1", 3276},          {"eating_2", 2331},
      {"greeting_1", 1474},   {"greeting_2", 3199},        {"phoning_1", 3277},
      {"phoning_2", 2085},    {"posing_1", 2245},          {"posing_2", 1885},
      {"purchases_1", 2479},  {"purchases_2", 3124},       {"sitting_1", 3937},
      {"sitting_2", 3878},    {"sittingdown_2", 3926},     {"smoking_1", 3201},
      {"smoking_2", 3421},    {"takingphoto_1", 3325},     {"takingphoto_2", 2782},
      {"walking_1", 3000},    {"walking_2", 2521},         {"walkingdog_1", 1937},
      {"walkingdog_2", 2135}, {"walkingtogether_1", 3016}, {"walkingtogether_2", 2984}};
  return m;
}

// docs/data.md §7.4: the BVH table. `joints` counts joints with a CHANNELS line (End Sites are
// not joints there): cgspeed 31 joints / 96 channels, DAZ 165 / 498, Bandai 22 / 132.
struct ReadmeBvh {
  int frames;
  double fps;
  int joints;
  int channels;
  const char* units;  // what units detection must say (README: "CMU/cgspeed uses CMU units",
                      // "Bandai and DAZ look like cm"; 102_01 see test_real_data.cpp)
};
inline const std::map<std::string, ReadmeBvh>& readmeBvh() {
  static const std::map<std::string, ReadmeBvh> m = {
      {"cmu_01_01_playground_forward_jumps.bvh", {2752, 120, 31, 96, "cmu"}},
      {"cmu_131_01_mj_style_start_walk_stop.bvh", {994, 120, 31, 96, "cmu"}},
      {"cmu_131_03_mj_style_start_hop_stop.bvh", {1102, 120, 31, 96, "cmu"}},
      {"cmu_102_01_basketball_right_wide_turn.bvh", {278, 120, 31, 96, "cm"}},
      {"cmu_49_04_run_leap_daz165.bvh", {252, 25, 165, 498, "cm"}},
      {"cmu_02_03_run_jog_daz165.bvh", {174, 25, 165, 498, "cm"}},
      {"bandai1_walk_normal_001.bvh", {195, 30, 22, 132, "cm"}},
      {"bandai1_run_happy_001.bvh", {140, 30, 22, 132, "cm"}},
      {"bandai1_dash_active_001.bvh", {85, 30, 22, 132, "cm"}},
      {"bandai1_dance-short_normal_001.bvh", {1901, 30, 22, 132, "cm"}},
      {"bandai1_kick_normal_001.bvh", {358, 30, 22, 132, "cm"}}};
  return m;
}

inline motion::Clip loadOrFail(const std::string& path, const motion::LoadOptions& o = {}) {
  auto clip = motion::loadClip(path, o);
  if (!clip) {
    ADD_FAILURE() << clip.error().format();
    return motion::Clip{};
  }
  return std::move(clip).value();
}

// Runs a shell command; returns its exit status and stdout.
struct CommandOutput {
  int status = -1;
  std::string out;
};
inline CommandOutput runCommand(const std::string& command) {
  CommandOutput r;
  std::FILE* p = ::popen(command.c_str(), "r");
  if (!p) return r;
  std::array<char, 65536> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// The bone vector a joint must have in one frame, worked out from the file's own numbers and
// not through motion::poseFrame: the OFFSET, with each position channel's value replacing (or
// added to) that component.
inline glm::dvec3 expectedBone(const motion::Joint& j, const float* row,
                               motion::NonRootPositions mode) {
  glm::dvec3 v = j.offset;
  for (size_t k = 0; k < j.channels.size(); ++k) {
    int c = static_cast<int>(j.channels[k]);
    if (c > 2) continue;  // Xposition, Yposition, Zposition are 0, 1, 2
    double value = row[j.firstChannel + int(k)];
    v[c] = mode == motion::NonRootPositions::Replace ? value : v[c] + value;
  }
  return v;
}

// Checks |p(joint) − p(parent)| = |bone| on every frame, in mm; returns the worst error (mm).
inline double checkBoneLengths(const motion::Clip& clip, motion::NonRootPositions mode,
                               const std::string& label) {
  motion::FkOptions o;
  o.nonRootPositions = mode;
  motion::Positions p = motion::forwardKinematics(clip, o);
  EXPECT_EQ(p.frames, clip.frameCount) << label;
  const double mm = clip.units.mmPerUnit();
  double worst = 0;
  int failures = 0;
  for (int f = 0; f < p.frames; ++f) {
    for (int j = 0; j < p.joints; ++j) {
      const motion::Joint& joint = clip.skeleton.joints[j];
      if (joint.parent < 0) continue;
      const float* a = p.at(f, j);
      const float* b = p.at(f, joint.parent);
      double got = std::sqrt(std::pow(double(a[0]) - b[0], 2) + std::pow(double(a[1]) - b[1], 2) +
                             std::pow(double(a[2]) - b[2], 2));
      double want = glm::length(expectedBone(joint, clip.row(f), mode)) * mm;
      // float positions: allow a few float ulps of the coordinates involved.
      double scale = 0;
      for (int k = 0; k < 3; ++k)
        scale = std::max({scale, double(std::fabs(a[k])), double(std::fabs(b[k]))});
      double err = std::fabs(got - want);
      worst = std::max(worst, err);
      if (err > 1e-3 + 4e-7 * scale && failures++ < 5)
        ADD_FAILURE() << label << " frame " << f << " joint " << joint.name << ": bone length "
                      << got << " mm, expected " << want << " mm";
    }
  }
  return worst;
}

// The joint maps this tree ships (configs/jointmaps), loaded once per test binary.
inline const std::vector<motion::JointMap>& shippedMaps() {
  static const std::vector<motion::JointMap> maps = [] {
    auto m = motion::loadJointMaps(sourceDir() + "/configs/jointmaps");
    EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().format());
    return m.ok() ? *m : std::vector<motion::JointMap>{};
  }();
  return maps;
}

}  // namespace mocast::testing
