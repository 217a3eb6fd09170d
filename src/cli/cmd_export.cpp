// `mocast export --clip F [--checkpoint D ...] [--zero-velocity] --start S --format
// gif|gltf|glb|bvh|png-seq --out F [--size WxH] [--fps N] [--range window|clip] [--horizon K]
// [--dither]`:
// a forecast taken out of mocast (export/job.h does the work; this is the command line).
#include <cstdio>
#include <memory>
#include <optional>

#include "cli/command_table.h"
#include "cli/pick_options.h"
#include "cli/view_options.h"
#include "export/job.h"

namespace mocast::app {

namespace {

struct ExportOptions {
  ViewOptions view;
  std::string format, out, range = "window";
  double fps = 0;
  int horizon = 0;
  bool dither = false;
};

int runExportCommand(const ExportOptions& o) {
  ExportRequest r;
  auto format = parseExportFormat(o.format);
  if (!format)
    return reportError(
        usageError("unknown --format '" + o.format + "'", "use gif, gltf, glb, bvh or png-seq"));
  r.format = *format;
  r.out = o.out;
  r.fps = o.fps;
  r.horizon = o.horizon;
  r.dither = o.dither;
  if (o.range == "window")
    r.range = ExportRange::Window;
  else if (o.range == "clip")
    r.range = ExportRange::Clip;
  else
    return reportError(usageError("unknown --range '" + o.range + "'",
                                  "use window (one forecast) or clip (every frame)"));
  if (r.range == ExportRange::Window && o.view.start < 0)
    return reportError(
        usageError("--range window needs --start S", "e.g. --start 100, the first observed frame"));
  if (r.range == ExportRange::Window && o.horizon != 0)
    return reportError(usageError("--horizon is for --range clip",
                                  "a window export shows every step of the forecast"));
  if (o.view.onion && r.format != ExportFormat::Gif && r.format != ExportFormat::PngSeq)
    return reportError(usageError("--onion draws ghosts into pictures: gif and png-seq only",
                                  "glTF and BVH carry every frame of the motion itself"));
  auto size = o.view.parsedSize();
  if (!size) return reportError(size.error());
  r.width = size->first, r.height = size->second;
  if (Status s = checkExportRequest(r); !s.ok()) return reportError(s.error());
  Session session;
  std::optional<ModelChoice> picked;
  if (Status s = o.view.openSession(session, &picked); !s.ok()) return reportError(s.error());
  if (picked) sayPick(*picked);
  r.view = o.view.viewSettings(session);
  r.overlay = OverlayOptions{!o.view.noLegend, !o.view.noLegend};
  auto result = runExport(session, r);
  if (!result) return reportError(result.error());
  for (const std::string& path : result->written) std::printf("wrote %s\n", path.c_str());
  for (const std::string& note : result->notes) std::printf("  %s\n", note.c_str());
  return 0;
}

}  // namespace

CommandRun setupExportCommand(CLI::App* cmd) {
  auto o = std::make_shared<ExportOptions>();
  o->view.addTo(cmd, false);
  cmd->add_option("--format", o->format,
                  "gif, gltf (+ .bin), glb, bvh (one model) or png-seq (a folder)")
      ->required();
  cmd->add_option("--out", o->out, "the file to write (a new folder for png-seq)")->required();
  cmd->add_option(
      "--fps", o->fps,
      "GIF / PNG frame rate (default: the clip's 25 Hz); glTF and BVH keep the frame times");
  cmd->add_option(
      "--range", o->range,
      "window: the observed and predicted frames of --start (default); clip: every frame");
  cmd->add_option("--horizon", o->horizon,
                  "with --range clip, the forecast step each frame shows (default: the last)");
  cmd->add_flag("--dither", o->dither,
                "GIF: Floyd-Steinberg dithering (smoother gradients, larger file; off by default)");
  return [o] { return runExportCommand(*o); };
}

}  // namespace mocast::app
