// How the commands that open a clip choose a model when none is named (session/model_picker.h):
// the flags --no-pick and --no-blend, the help of --start (the frames the pick is judged before),
// and the pick itself. Defined once for predict, render, export, view and eval.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "base/result.h"
#include "cli/clip_options.h"
#include "model/precision.h"
#include "session/model_picker.h"

namespace mocast::app {

// --start's help, the same wherever a window starts: the first observed frame.
inline constexpr const char* kStartHelp =
    "first observed frame of the window: a BVH clip's own frame; for an H3.6M or CMU clip, a "
    "frame at the step of the model that sees it (every second row of the file, every fifth for "
    "a 24 Hz model)";

// `blend` is true until --no-blend is given.
void addBlendOption(CLI::App* cmd, bool& blend);

// `pick` is true until --no-pick is given.
void addNoPickOption(CLI::App* cmd, bool& pick);

// The committed model that fits the clip best, judged on the frames before `before` (a clip frame;
// -1: the clip's first half), blended with the baselines when `blend`.
Result<ModelChoice> pickForClip(const std::string& clip, const ClipOptions& clipOptions,
                                model::Precision precision, bool blend, int before);

// Tells the user which model was picked and why ("picked NAME: WHY"), on stdout.
void sayPick(const ModelChoice& choice);

}  // namespace mocast::app
