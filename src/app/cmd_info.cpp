// `mocast info FILE [--json]`: what a clip is: format, joints (name, parent, channels), frames,
// rate, duration, the units guess and the reader's warnings.
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "app/clip_options.h"
#include "motion/load.h"

namespace mocast::app {

namespace {

struct InfoOptions {
  std::string file;
  bool json = false;
  ClipOptions clip;
};

nlohmann::json infoJson(const motion::Clip& clip) {
  using nlohmann::json;
  json joints = json::array();
  for (const motion::Joint& j : clip.skeleton.joints) {
    json channels = json::array();
    for (motion::Channel c : j.channels) channels.push_back(std::string(motion::channelName(c)));
    joints.push_back({{"name", j.name},
                      {"parent", j.parent},
                      {"channels", channels},
                      {"offset", {j.offset.x, j.offset.y, j.offset.z}},
                      {"end_site", j.endSite}});
  }
  json warnings = json::array();
  for (const motion::Warning& w : clip.warnings)
    warnings.push_back({{"line", w.line}, {"message", w.what}});
  return {{"file", clip.path},
          {"format", std::string(motion::formatName(clip.format))},
          {"frames", clip.frameCount},
          {"fps", clip.fps},
          {"fps_estimated", clip.fpsEstimated},
          {"frame_time", clip.frameTime},
          {"dataset_fps", clip.datasetFps},
          {"dataset_step", clip.datasetStep},
          {"duration_s", clip.durationSeconds()},
          {"channels", clip.skeleton.channelCount},
          {"roots", clip.skeleton.roots().size()},
          {"joints", joints},
          {"units",
           {{"guess", std::string(motion::unitsName(clip.units.units))},
            {"mm_per_unit", clip.units.mmPerUnit()},
            {"rest_height", clip.units.figureHeight},
            {"overridden", clip.units.overridden},
            {"reason", clip.units.reason}}},
          {"up_axis", std::string(motion::upAxisName(clip.up))},
          {"warnings", warnings}};
}

void printInfo(const motion::Clip& clip) {
  const motion::Skeleton& s = clip.skeleton;
  int endSites = 0;
  for (const motion::Joint& j : s.joints) endSites += j.endSite;
  std::printf("%s\n", clip.path.c_str());
  std::printf("  format    %s\n", std::string(motion::formatName(clip.format)).c_str());
  std::printf("  frames    %d (%.2f s at %g fps%s; frame time %.9g s)\n", clip.frameCount,
              clip.durationSeconds(), clip.fps, clip.fpsEstimated ? ", estimated" : "",
              clip.frameTime);
  if (clip.datasetStep > 1)
    std::printf("  dataset   every %d frames taken as %g Hz (LearnTrajDep convention)\n",
                clip.datasetStep, clip.datasetFps);
  std::printf("  joints    %d (%d end sites), %d channels, %zu root(s)\n", s.jointCount(), endSites,
              s.channelCount, s.roots().size());
  std::printf("  units     %s%s: %s\n", std::string(motion::unitsName(clip.units.units)).c_str(),
              clip.units.overridden ? "" : " (guess)", clip.units.reason.c_str());
  std::printf("  up axis   %s\n", std::string(motion::upAxisName(clip.up)).c_str());
  std::printf("  warnings  %zu\n", clip.warnings.size());
  for (const motion::Warning& w : clip.warnings)
    std::printf("    %s:%d: warning: %s\n", clip.path.c_str(), w.line, w.what.c_str());
  std::printf("\n   #  %-28s %-24s channels\n", "joint", "parent");
  for (int i = 0; i < s.jointCount(); ++i) {
    const motion::Joint& j = s.joints[i];
    std::string channels;
    for (motion::Channel c : j.channels) channels += std::string(motion::channelName(c)) + " ";
    std::printf("%4d  %-28s %-24s %s\n", i, j.name.c_str(),
                j.parent >= 0 ? s.joints[j.parent].name.c_str() : "-", channels.c_str());
  }
}

int runInfo(const InfoOptions& o) {
  auto load = o.clip.toLoadOptions();
  if (!load) return reportError(load.error());
  auto clip = motion::loadClip(o.file, *load);
  if (!clip) return reportError(clip.error());
  if (o.json) std::cout << infoJson(*clip).dump(2) << "\n";
  else printInfo(*clip);
  return 0;
}

}  // namespace

CommandRun setupInfoCommand(CLI::App& parent) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* cmd = parent.add_subcommand("info", "Describe a clip: format, joints, frames, rate, units");
  cmd->add_option("FILE", o->file, "a BVH, H3.6M or CMU exp-map clip")->required();
  cmd->add_flag("--json", o->json, "print one JSON object");
  o->clip.addTo(cmd);
  return [o] { return runInfo(*o); };
}

}  // namespace mocast::app
