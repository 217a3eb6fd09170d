// Shared drawing options (see view_options.h).
#include "cli/view_options.h"

#include <cstdio>

#include "cli/command_table.h"
#include "cli/pick_options.h"
#include "cli/precision_option.h"
#include "scene/framing.h"
#include "scene/palette.h"
#include "session/predictors.h"

namespace mocast::app {

void ViewOptions::addTo(CLI::App* cmd, bool startRequired) {
  cmd->add_option("--clip", clip, "a BVH, H3.6M or CMU clip")->required();
  cmd->add_option("--checkpoint", checkpoints, "a model's checkpoint folder (repeat for several)");
  cmd->add_flag("--zero-velocity", zeroVelocity, "add the zero-velocity baseline");
  auto* s = cmd->add_option("--start", start, kStartHelp);
  if (startRequired) s->required();
  addNoPickOption(cmd, pick);
  addBlendOption(cmd, blend);
  cmd->add_option("--size", size, "image size WxH (default 640x480)");
  cmd->add_flag("--overlay", overlay, "all sequences in one view (the default)");
  cmd->add_flag("--side-by-side", sideBySide,
                "one view per model, each with the ground truth, cameras linked");
  cmd->add_flag("--heat", heat, "tint each model's joints by their distance to the ground truth");
  cmd->add_flag("--no-legend", noLegend, "leave out the legend and the caption");
  cmd->add_flag("--onion", onion,
                "onion skin: the whole horizon of every sequence at once, as fading ghosts");
  cmd->add_flag("--trails", trails, "with --onion: trails of the head, wrists and ankles");
  cmd->add_option("--camera", cameraPreset,
                  "a camera preset turned to the figure: " + kCameraPresetNames.choices() +
                      " (instead of --yaw and --pitch)");
  cmd->add_option("--yaw", yaw, "camera yaw in degrees (default 30)");
  cmd->add_option("--pitch", pitch, "camera pitch in degrees (default 15)");
  cmd->add_option(
      "--zoom", zoom,
      "camera zoom factor (default 1: the window's figures fill the frame with a margin)");
  addPrecisionOption(cmd, precision);
  clipOptions.addTo(cmd, true);
}

Result<std::pair<int, int>> ViewOptions::parsedSize() const {
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(size.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 8192 ||
      h > 8192)
    return usageError("--size '" + size + "' is not WIDTHxHEIGHT between 16 and 8192",
                      "e.g. --size 640x480");
  return std::make_pair(w, h);
}

Status ViewOptions::openSession(Session& session, std::optional<ModelChoice>* picked) const {
  if (overlay && sideBySide)
    return usageError("--overlay and --side-by-side exclude each other", "pick one layout");
  if (!cameraPreset.empty() && !kCameraPresetNames.parse(cameraPreset))
    return usageError("unknown --camera '" + cameraPreset + "'",
                      "use " + kCameraPresetNames.choices());
  if (trails && !onion) return usageError("--trails draws through the onion skin", "add --onion");
  MOCAST_ASSIGN_OR_RETURN(auto load, clipOptions.toLoadOptions());
  MOCAST_ASSIGN_OR_RETURN(auto mapping, clipOptions.toMappingOptions());
  MOCAST_TRY(session.openClip(clip, load, mapping));
  const model::Dataset hint = datasetHint(session.clip().format);
  MOCAST_ASSIGN_OR_RETURN(auto models, openPredictors(checkpoints, zeroVelocity, hint, precision));
  if (models.empty() && pick) {
    MOCAST_ASSIGN_OR_RETURN(ModelChoice choice,
                            pickForClip(clip, clipOptions, precision, blend, start));
    MOCAST_ASSIGN_OR_RETURN(auto shown, openChoice(choice, hint, precision));
    models.push_back(std::move(shown));
    if (picked) *picked = std::move(choice);
  }
  for (auto& m : models) {
    std::string source = m->info().checkpoint.empty() ? m->info().name : m->info().checkpoint;
    MOCAST_TRY(session.addTrack(std::move(m), source));
    session.tracks().back().color = newTrackColor(session);
  }
  if (start >= 0) {
    if (start > session.lastStart())
      return usageError("--start " + std::to_string(start) + " is past the last window start " +
                            std::to_string(session.lastStart()) + " (the clip has " +
                            std::to_string(session.frameCount()) + " frames at " +
                            std::to_string(int(session.fps())) + " fps)",
                        "pick a start from 0 to " + std::to_string(session.lastStart()));
    session.setWindowStart(start);
  }
  return okStatus();
}

ViewSettings ViewOptions::viewSettings(const Session& session) const {
  ViewSettings v;
  v.layout = sideBySide ? Layout::SideBySide : Layout::Overlay;
  v.heat = heat;
  v.onion = onion;
  v.trails = trails;
  // Follow mode: every frame is fitted to its window (scene/framing.h), then zoomed.
  v.camera.followRoot = true;
  v.camera.yawDegrees = yaw;
  v.camera.pitchDegrees = pitch;
  if (auto preset = kCameraPresetNames.parse(cameraPreset))
    applyCameraPreset(session, *preset, v.camera);
  v.camera.fitScale = 1.0f / std::max(zoom, 0.05f);
  return v;
}

}  // namespace mocast::app
