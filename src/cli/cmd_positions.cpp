// `mocast positions FILE [--fps 25] [--zero-root] [--frames START:END:STEP] [--json]`: world joint
// positions in mm after forward kinematics. For H3.6M and CMU, --fps 25 is the datasets' 25 Hz
// (every second frame) and frames are indexed at that rate.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/clip_options.h"
#include "cli/command_table.h"
#include "cli/frame_range.h"
#include "cli/positions_json.h"
#include "motion/fk.h"
#include "motion/load.h"

namespace mocast::app {

namespace {

struct PositionsOptions {
  std::string file;
  double fps = 0;
  bool zeroRoot = false;
  std::string frames;
  bool json = false;
  bool yUp = false;
  ClipOptions clip;
};

int runPositions(const PositionsOptions& o) {
  auto load = o.clip.toLoadOptions();
  if (!load) return reportError(load.error());
  motion::FkOptions fk;
  fk.zeroRoot = o.zeroRoot;
  fk.yUp = o.yUp;
  fk.nonRootPositions = load->nonRootPositions;
  if (!o.frames.empty()) {
    auto range = parseFrameRange(o.frames, "--frames");
    if (!range) return reportError(range.error());
    fk.frames = *range;
  }
  auto clip = motion::loadClip(o.file, *load);
  if (!clip) return reportError(clip.error());
  if (o.fps > 0) {
    bool native = std::fabs(o.fps - clip->fps) < 1e-6;
    bool dataset = clip->datasetStep > 1 && std::fabs(o.fps - clip->datasetFps) < 1e-6;
    if (dataset)
      fk.datasetRate = true;
    else if (!native)
      return reportError(usageError("--fps " + std::to_string(int(o.fps)) +
                                        " is not this clip's rate (" + std::to_string(clip->fps) +
                                        (clip->datasetStep > 1 ? " or the dataset's 25" : "") + ")",
                                    "leave --fps out for the clip's own rate"));
  }
  motion::Positions p = motion::forwardKinematics(*clip, fk);
  if (o.json) {
    nlohmann::json frames = p.frameIndex;
    nlohmann::json names = clip->skeleton.names();
    nlohmann::json positions = positionsJson(p, 4);
    nlohmann::json out = {
        {"fps", p.fps}, {"frames", frames}, {"joint_names", names}, {"positions_mm", positions}};
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::string header = "frame";
  for (const auto& name : clip->skeleton.names())
    header += "," + name + ".x," + name + ".y," + name + ".z";
  std::printf("%s\n", header.c_str());
  for (int f = 0; f < p.frames; ++f) {
    std::printf("%d", p.frameIndex[f]);
    for (int j = 0; j < p.joints; ++j) {
      const float* q = p.at(f, j);
      std::printf(",%.4f,%.4f,%.4f", q[0], q[1], q[2]);
    }
    std::printf("\n");
  }
  return 0;
}

}  // namespace

CommandRun setupPositionsCommand(CLI::App* cmd) {
  auto o = std::make_shared<PositionsOptions>();
  cmd->add_option("FILE", o->file, "a BVH, H3.6M or CMU exp-map clip")->required();
  cmd->add_option("--fps", o->fps,
                  "output rate; for H3.6M/CMU, 25 takes every second frame (the datasets' 25 Hz)");
  cmd->add_flag("--zero-root", o->zeroRoot,
                "zero the root translation and rotation (LearnTrajDep's columns 0-5)");
  cmd->add_option("--frames", o->frames, "START:END:STEP at the output rate; END is exclusive");
  cmd->add_flag("--y-up", o->yUp, "rotate Z-up clips so that +Y is up");
  cmd->add_flag("--json", o->json,
                "print {fps, frames, joint_names, positions_mm[frame][joint][3]}");
  o->clip.addTo(cmd);
  return [o] { return runPositions(*o); };
}

}  // namespace mocast::app
