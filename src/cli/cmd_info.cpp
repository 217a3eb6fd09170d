// `mocast info FILE [--json] [--map [NAME]]`: what a clip is: format, joints (name, parent,
// channels), frames, rate, duration, the units guess and the reader's warnings; with --map, how a
// BVH clip maps to each model joint set (which map was picked, why, and what it leaves out). For a
// checkpoint folder: what the model is, the rate of its frames and what it was trained on.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/clip_options.h"
#include "cli/command_table.h"
#include "model/checkpoint_meta.h"
#include "model/predictor.h"
#include "motion/load.h"
#include "motion/structure_map.h"
#include "session/joint_maps.h"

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

std::string placeText(const motion::Skeleton& s, const motion::MapBinding::Place& p) {
  if (p.joint >= 0) return s.joints[size_t(p.joint)].name;
  if (p.from >= 0 && p.to >= 0) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3g", p.t);
    return s.joints[size_t(p.from)].name + " -> " + s.joints[size_t(p.to)].name + " at " + t;
  }
  if (p.frame >= 0) return "fixed in " + s.joints[size_t(p.frame)].name + "'s frame";
  return "-";
}

bool isSynthesized(const motion::MapBinding& b, int j) {
  return size_t(j) < b.synthesized.size() && b.synthesized[size_t(j)];
}

std::string roleOf(const motion::JointSet& set, int j) {
  if (j == 0) return "root (removed)";
  if (set.isUsed(j)) return "used";
  return set.isConstant(j) ? "constant" : "twin";
}

// The binding of `clip` to `set`, or the error saying what no map covers.
Result<motion::MapBinding> mappingFor(const motion::Clip& clip, const motion::JointSet& set,
                                      const std::string& forced) {
  return bindClip(clip, set, forced);
}

nlohmann::json mappingJson(const motion::Clip& clip, const motion::MapBinding& b) {
  nlohmann::json targets = nlohmann::json::object(), synthesized = nlohmann::json::array();
  for (int j : motion::requiredTargets(b.set)) {
    targets[motion::datasetJointName(b.set, j)] = placeText(clip.skeleton, b.place[size_t(j)]);
    if (isSynthesized(b, j)) synthesized.push_back(motion::datasetJointName(b.set, j));
  }
  return {{"map", b.map.name},     {"by_structure", !b.synthesized.empty()},
          {"covered", b.covered},  {"required", b.required},
          {"targets", targets},    {"synthesized", synthesized},
          {"unmapped", b.unmapped}};
}

void printMapping(const motion::Clip& clip, const motion::MapBinding& b) {
  std::string others;
  if (auto maps = shippedJointMaps())
    for (const motion::JointMap& m : *maps)
      if (m.jointSet == b.set.name && m.name != b.map.name) {
        motion::MapBinding o = motion::bindJointMap(m, clip.skeleton);
        others += (others.empty() ? "" : ", ") + m.name + " " + std::to_string(o.covered);
      }
  std::printf("\njoint map for %s: %s, covers %d of the %d joints the model needs\n",
              b.set.name.c_str(), b.map.name.c_str(), b.covered, b.required);
  if (!b.synthesized.empty())
    std::printf(
        "  no shipped map covers this skeleton: its parts were found from its structure; "
        "joints marked * are synthesized (not scored)\n");
  else if (!others.empty())
    std::printf("  picked as the best cover; the others cover %s\n", others.c_str());
  std::printf("  %-22s %-36s %s\n", "model joint", "source", "role");
  for (int j : motion::requiredTargets(b.set))
    std::printf("  %-22s %-36s %s%s\n", motion::datasetJointName(b.set, j).c_str(),
                placeText(clip.skeleton, b.place[size_t(j)]).c_str(), roleOf(b.set, j).c_str(),
                isSynthesized(b, j) ? " *" : "");
  std::string unmapped;
  for (const std::string& n : b.unmapped) unmapped += (unmapped.empty() ? "" : ", ") + n;
  std::printf("  source joints not mapped (%zu; they follow their nearest mapped parent): %s\n",
              b.unmapped.size(), unmapped.empty() ? "none" : unmapped.c_str());
}

// A checkpoint folder: its meta.json in short, with the true rate of its frames (the rate a BVH
// clip is resampled to for it) and the average row of its test table.
int runCheckpointInfo(const InfoOptions& o) {
  auto meta = model::readMeta(o.file);
  if (!meta) return reportError(meta.error());
  const model::PredictorInfo info = model::infoFromMeta(*meta, o.file);
  if (o.json) {
    nlohmann::json j = model::metaToJson(*meta);
    j["frames_hz"] = info.framesHz();
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%s: %s, %lld parameters, %s weights\n", meta->name.c_str(),
              std::string(model::archName(meta->spec.arch)).c_str(), meta->parameters,
              meta->weightsDtype.c_str());
  std::printf("  joint set %s (%zu joints of a %d-joint skeleton), %d -> %d frames\n",
              meta->jointSet.name.c_str(), meta->jointSet.used.size(), meta->skeletonJoints,
              meta->spec.inputN, meta->spec.outputN);
  std::printf("  frames: %s; a BVH clip is resampled to %g Hz for it\n",
              meta->fpsConvention.c_str(), info.framesHz());
  std::printf("  padding: %s (the observed frames extended by %s before the DCT)\n",
              std::string(model::kObservedPaddingNames[meta->spec.padding]).c_str(),
              model::describePadding(meta->spec.padding));
  const nlohmann::json& t = meta->training;
  if (t.contains("epochs"))
    std::printf("  trained on %s: %d epochs kept, %.0f min\n", meta->dataset.c_str(),
                t.value("epochs", 0), t.value("wall_time_s", 0.0) / 60.0);
  const nlohmann::json& e = meta->evaluation;
  for (const auto& row : e.value("rows", nlohmann::json::array())) {
    if (row.value("action", "") != "average") continue;
    std::printf("  test average (%s):", e.value("protocol", "").c_str());
    const auto ms = e.value("horizons_ms", nlohmann::json::array());
    const char* separator = " ";
    for (size_t k = 0; k < row["mpjpe_mm"].size() && k < ms.size(); ++k)
      if (row["mpjpe_mm"][k].is_number()) {
        std::printf("%s%s ms %.1f", separator, ms[k].dump().c_str(),
                    row["mpjpe_mm"][k].get<double>());
        separator = ", ";
      }
    std::printf(" mm\n");
  }
  return 0;
}

int runInfo(const InfoOptions& o) {
  std::error_code ec;
  if (std::filesystem::exists(std::filesystem::path(o.file) / "meta.json", ec))
    return runCheckpointInfo(o);
  auto load = o.clip.toLoadOptions();
  if (!load) return reportError(load.error());
  auto clip = motion::loadClip(o.file, *load);
  if (!clip) return reportError(clip.error());
  if (!o.clip.mapGiven() || clip->format != motion::Format::Bvh) {
    if (o.json)
      std::cout << infoJson(*clip).dump(2) << "\n";
    else
      printInfo(*clip);
    if (o.clip.mapGiven() && !o.json)
      std::printf("\n%s is a dataset clip: no joint map is needed\n", o.file.c_str());
    return 0;
  }
  // --map NAME names one map (of one joint set); --map structure binds every set by structure; a
  // bare --map shows the detected map of each set.
  std::vector<motion::MapBinding> bindings;
  for (const std::string& name : motion::jointSetNames()) {
    const motion::JointSet set = *motion::findJointSet(name);
    if (!o.clip.map.empty() && o.clip.map != motion::kStructureMapName) {
      auto maps = shippedJointMaps();
      if (!maps) return reportError(maps.error());
      bool ofThisSet = false;
      for (const motion::JointMap& m : *maps)
        ofThisSet |= m.name == o.clip.map && m.jointSet == name;
      if (!ofThisSet) continue;
    }
    auto b = mappingFor(*clip, set, o.clip.map);
    if (!b) return reportError(b.error());
    bindings.push_back(std::move(*b));
  }
  if (bindings.empty())
    return reportError(usageError("no joint map named '" + o.clip.map + "'",
                                  "see configs/jointmaps for the names, or ask for 'structure'"));
  if (o.json) {
    nlohmann::json j = infoJson(*clip), maps = nlohmann::json::object();
    for (const motion::MapBinding& b : bindings) maps[b.set.name] = mappingJson(*clip, b);
    j["joint_maps"] = maps;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  printInfo(*clip);
  for (const motion::MapBinding& b : bindings) printMapping(*clip, b);
  return 0;
}

}  // namespace

CommandRun setupInfoCommand(CLI::App* cmd) {
  auto o = std::make_shared<InfoOptions>();
  cmd->add_option("FILE", o->file, "a BVH, H3.6M or CMU exp-map clip, or a checkpoint folder")
      ->required();
  cmd->add_flag("--json", o->json, "print one JSON object");
  o->clip.addTo(cmd, true);
  return [o] { return runInfo(*o); };
}

}  // namespace mocast::app
