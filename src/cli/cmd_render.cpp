// `mocast render --clip F [--checkpoint D ...] --start S [--horizon K | --frames A:B]
// [--size WxH] [--overlay | --side-by-side] --out F.png|DIR`: the viewer's scene drawn offscreen
// through OSMesa, with deterministic pixels. --horizon K draws step K (1..output_n) of the
// forecast; --frames A:B draws steps A..B-1 as DIR/frame_NNN.png.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/command_table.h"
#include "cli/frame_range.h"
#include "cli/pick_options.h"
#include "cli/view_options.h"
#include "scene/offscreen_frames.h"

namespace mocast::app {

namespace fs = std::filesystem;

namespace {

struct RenderOptions {
  ViewOptions view;
  int horizon = 0;
  std::string frames;
  std::string out;
};

int runRender(const RenderOptions& o) {
  auto size = o.view.parsedSize();
  if (!size) return reportError(size.error());
  if (o.horizon != 0 && !o.frames.empty())
    return reportError(usageError("--horizon and --frames exclude each other",
                                  "use --horizon K for one image, --frames A:B for several"));
  Session session;
  std::optional<ModelChoice> picked;
  Status opened = o.view.openSession(session, &picked);
  if (!opened.ok()) return reportError(opened.error());
  if (picked) sayPick(*picked);
  int first = o.horizon > 0 ? o.horizon : session.outputN(), last = first + 1;
  if (!o.frames.empty()) {
    auto range = parseFrameRange(o.frames, "--frames");
    if (!range) return reportError(range.error());
    first = std::max(1, range->start);
    last = range->end < 0 ? session.outputN() + 1 : range->end;
  }
  if (first < 1 || first > session.outputN() || last <= first || last > session.outputN() + 1)
    return reportError(
        usageError("horizon steps must lie in 1.." + std::to_string(session.outputN()),
                   "e.g. --horizon 10, or --frames 1:" + std::to_string(session.outputN() + 1)));
  bool sequence = !o.frames.empty();
  if (sequence) {
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec)
      return reportError(makeError(o.out, 0, 0, "cannot create the output folder: " + ec.message(),
                                   "check the path"));
  } else if (fs::path(o.out).extension() != ".png") {
    return reportError(usageError("--out must name a .png file (or a folder with --frames)",
                                  "e.g. --out frame.png"));
  }
  auto frames = OffscreenFrames::create(size->first, size->second);
  if (!frames) return reportError(frames.error());
  ViewSettings settings = o.view.viewSettings(session);
  OverlayOptions overlay{!o.view.noLegend, !o.view.noLegend};
  for (int step = first; step < last; ++step) {
    render::Image img = (*frames)->render(session, settings, step, overlay);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03d.png", step);
    std::string path = sequence ? (fs::path(o.out) / name).string() : o.out;
    Status saved = render::savePng(img, path);
    if (!saved.ok()) return reportError(saved.error());
    std::printf("wrote %s\n", path.c_str());
  }
  return 0;
}

}  // namespace

CommandRun setupRenderCommand(CLI::App* cmd) {
  auto o = std::make_shared<RenderOptions>();
  o->view.addTo(cmd, true);
  cmd->add_option("--horizon", o->horizon,
                  "forecast step to draw, 1..output_n (default: the last)");
  cmd->add_option("--frames", o->frames,
                  "forecast steps A:B (END exclusive) to draw into the --out folder");
  cmd->add_option("--out", o->out, "a .png file, or a folder with --frames")->required();
  return [o] { return runRender(*o); };
}

}  // namespace mocast::app
