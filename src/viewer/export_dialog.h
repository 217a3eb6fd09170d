// The viewer's Export dialog: a form with the options of `mocast export` (format, output path,
// size, fps, range, which tracks, dithering), the export running behind it (export/worker.h) and
// what became of the last one, which the script report and the status line show.
#pragma once

#include <string>
#include <vector>

#include "export/job.h"

namespace mocast::app {

class Viewer;

struct ExportForm {
  ExportFormat format = ExportFormat::Gif;
  std::string out = "forecast.gif";
  int size[2] = {640, 480};
  float fps = 0.0f;        // GIF / PNG frames per second; 0 = the clip's rate
  bool clipRange = false;  // every frame of the clip, not just the current window
  int horizon = 0;         // with clipRange: the step each frame shows; 0 = the last
  bool dither = false;
  bool legend = true;        // legend and time caption drawn in (GIF / PNG)
  std::vector<bool> tracks;  // per session track: exported or not (resized to the tracks)
};

enum class ExportState { None, Running, Done, Cancelled, Failed };
inline constexpr EnumNames<ExportState, 5> kExportStateNames{
    {"none", "running", "done", "cancelled", "failed"}};
static_assert(kExportStateNames.size() == std::size_t(ExportState::Failed) + 1,
              "a name per ExportState");

// What happened to the last export started from the viewer.
struct ExportOutcome {
  ExportState state = ExportState::None;
  std::string format, out;
  std::vector<std::string> written;
  std::string error;
  int framesDrawn = 0;  // viewer frames drawn while it ran: the UI kept going
};

// The Export window; drawn every frame while shown.
void drawExportDialog(Viewer& viewer);

// `out` with the extension `format` writes (none for png-seq, a folder).
std::string withExportExtension(const std::string& out, ExportFormat format);

}  // namespace mocast::app
