// Command-line options shared by the commands that draw (render, export, view): models, window,
// size, layout, heat colouring and camera. Defined once, with their defaults.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/clip_options.h"
#include "model/precision.h"
#include "scene/scene_builder.h"
#include "session/model_picker.h"
#include "session/session.h"

namespace mocast::app {

struct ViewOptions {
  std::string clip;
  std::vector<std::string> checkpoints;
  bool zeroVelocity = false;
  int start = -1;  // first observed frame of the window (session rate)
  // With no model named, the committed model that fits the clip (--no-pick: the clip alone),
  // blended with the baselines (--no-blend: alone).
  bool pick = true, blend = true;
  std::string size = "640x480";
  bool overlay = false, sideBySide = false;
  bool heat = false;
  bool noLegend = false;
  bool onion = false, trails = false;
  std::string cameraPreset;  // "" or a kCameraPresetNames name
  float yaw = 30.0f, pitch = 15.0f, zoom = 1.0f;
  // float32 by default, so that a batch render gives the same forecast on any CPU.
  model::Precision precision = model::Precision::Float32;
  ClipOptions clipOptions;

  void addTo(CLI::App* cmd, bool startRequired);
  Result<std::pair<int, int>> parsedSize() const;
  // Opens the clip and the models into `session` and sets the window start. With no model named,
  // the pick is judged on the frames before --start (or on the clip's first half) and, when
  // `picked` is given, returned there so that the command can say why.
  Status openSession(Session& session, std::optional<ModelChoice>* picked = nullptr) const;
  ViewSettings viewSettings(const Session& session) const;
};

}  // namespace mocast::app
