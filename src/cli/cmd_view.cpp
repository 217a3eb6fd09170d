// `mocast view [FILES...]`: the 3D comparison viewer. With no files it opens the built-in demo
// (a committed CMU clip, with the committed checkpoints). With no display it renders
// the demo offscreen instead and says where the images went. Also `mocast demo-clip --out FILE`.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/clip_options.h"
#include "cli/command_table.h"
#include "cli/pick_options.h"
#include "render/window_context.h"
#include "scene/framing.h"
#include "scene/offscreen_frames.h"
#include "scene/palette.h"
#include "session/demo.h"
#include "session/predictors.h"
#include "viewer/viewer.h"

namespace mocast::app {

namespace fs = std::filesystem;

namespace {

struct ViewCommandOptions {
  ViewerOptions viewer;
  ViewerSettings settings;
  std::string offscreenOut = "mocast-demo";
  ClipOptions clip;
};

// No display: the demo's forecast as a PNG sequence, so the first README command still shows
// real predictions.
int renderDemoOffscreen(const std::string& outDir, const std::vector<std::string>& files,
                        const ViewerOptions& options) {
  Session session;
  std::vector<std::string> checkpoints;
  std::string clip;
  if (files.empty()) {
    auto demo = prepareDemo();
    if (!demo) return reportError(demo.error());
    clip = demo->clip;
    checkpoints = demo->checkpoints;
  } else {
    for (const std::string& f : files)
      (fs::is_directory(f) ? checkpoints.push_back(f) : void(clip = f));
  }
  if (clip.empty()) return reportError(usageError("no clip to show", "name a clip file"));
  if (Status s = session.openClip(clip, options.load, options.mapping); !s.ok())
    return reportError(s.error());
  const model::Dataset hint = datasetHint(session.clip().format);
  auto models = openPredictors(checkpoints, true, hint, options.precision);
  if (!models) return reportError(models.error());
  for (auto& m : *models) {
    std::string name = m->info().name;
    if (Status s = session.addTrack(std::move(m), name); !s.ok()) return reportError(s.error());
    session.tracks().back().color = newTrackColor(session);
  }
  session.setPredictionStart(std::max(session.inputN(), session.frameCount() / 3));
  auto frames = OffscreenFrames::create(800, 600);
  if (!frames) return reportError(frames.error());
  ViewSettings settings;
  settings.heat = false;
  // Follow mode fits every frame to its window with a margin (scene/framing.h), as the viewer does.
  applyCameraPreset(session, CameraPreset::ThreeQuarter, settings.camera);
  std::error_code ec;
  fs::create_directories(outDir, ec);
  for (int step = 1; step <= session.outputN(); ++step) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03d.png", step);
    if (Status s = render::savePng((*frames)->render(session, settings, step),
                                   (fs::path(outDir) / name).string());
        !s.ok())
      return reportError(s.error());
  }
  std::printf(
      "no display: rendered the demo forecast (%zu models, %d frames of %s) to %s/frame_001.png "
      "...\n",
      session.tracks().size(), session.outputN(), fs::path(clip).filename().c_str(),
      outDir.c_str());
  std::printf(
      "open them with an image viewer, or run `mocast view` where a display is available.\n");
  return 0;
}

}  // namespace

CommandRun setupViewCommand(CLI::App* cmd) {
  auto o = std::make_shared<ViewCommandOptions>();
  cmd->add_option("FILES", o->viewer.files,
                  "clips (.bvh, .txt) and checkpoint folders; 'zero-velocity' adds the baseline");
  cmd->add_option("--script", o->viewer.script,
                  "run a scripted input sequence (tests/gui/*.json) and exit");
  cmd->add_option("--script-report", o->viewer.scriptReport,
                  "write the script's result as JSON here");
  cmd->add_flag("--hidden", o->viewer.hidden, "no visible window (for tests)");
  cmd->add_flag("--no-save", o->viewer.noSave, "do not save settings on exit");
  addNoPickOption(cmd, o->viewer.pick);
  addBlendOption(cmd, o->viewer.blend);
  cmd->add_option("--offscreen-out", o->offscreenOut,
                  "where the no-display demo writes its images (default mocast-demo)");
  cmd->preparse_callback([o](size_t) { o->settings.load(); });
  o->settings.addFlags(cmd);
  o->clip.addTo(cmd, true);
  return [o] {
    auto load = o->clip.toLoadOptions();
    if (!load) return reportError(load.error());
    auto mapping = o->clip.toMappingOptions();
    if (!mapping) return reportError(mapping.error());
    o->viewer.load = *load;
    o->viewer.mapping = *mapping;
    auto precision = model::parsePrecision(o->settings.precision);
    if (!precision)
      return reportError(usageError("--precision must be auto, float32 or bfloat16",
                                    "e.g. --precision float32 for the exact arithmetic"));
    o->viewer.precision = *precision;
    if (!render::WindowContext::displayAvailable()) {
      if (!o->viewer.script.empty())
        return reportError(usageError("--script needs a display", "run it under xvfb-run -a"));
      return renderDemoOffscreen(o->offscreenOut, o->viewer.files, o->viewer);
    }
    Viewer viewer;
    return viewer.run(o->viewer, o->settings);
  };
}

CommandRun setupDemoClipCommand(CLI::App* cmd) {
  auto out = std::make_shared<std::string>();
  auto seconds = std::make_shared<double>(20.0);
  cmd->add_option("--out", *out, "file to write, e.g. demo-walk.txt")->required();
  cmd->add_option("--seconds", *seconds, "length in seconds (default 20)");
  return [out, seconds] {
    if (*seconds <= 0 || *seconds > 3600)
      return reportError(usageError("--seconds must be in (0, 3600]", "e.g. --seconds 20"));
    if (Status s = writeDemoClip(*out, *seconds); !s.ok()) return reportError(s.error());
    std::printf("wrote %s\n", out->c_str());
    return 0;
  };
}

}  // namespace mocast::app
