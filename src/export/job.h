// One export, from an open session to files: GIF, PNG sequence, glTF/GLB or BVH. Shared by
// `mocast export` and the viewer's Export dialog; reports progress and can be cancelled, and
// whatever stops it early leaves nothing at the output path.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "base/enum_names.h"
#include "export/frames.h"
#include "scene/offscreen_frames.h"
#include "scene/scene_builder.h"

namespace mocast::app {

enum class ExportFormat { Gif, Gltf, Glb, Bvh, PngSeq };
inline constexpr EnumNames<ExportFormat, 5> kExportFormatNames{
    {"gif", "gltf", "glb", "bvh", "png-seq"}};
static_assert(kExportFormatNames.size() == std::size_t(ExportFormat::PngSeq) + 1,
              "a name per ExportFormat");
inline std::string_view exportFormatName(ExportFormat f) {
  return kExportFormatNames[f];
}
inline std::optional<ExportFormat> parseExportFormat(std::string_view name) {
  return kExportFormatNames.parse(name);
}

struct ExportRequest {
  ExportFormat format = ExportFormat::Gif;
  std::string out;
  int width = 640, height = 480;
  double fps = 0;  // frames per second of GIF / PNG output; 0 = the session rate
  ExportRange range = ExportRange::Window;
  int horizon = 0;      // step shown with range Clip; 0 = the last
  bool dither = false;  // GIF only: Floyd–Steinberg error diffusion
  ViewSettings view;
  OverlayOptions overlay;
};

struct ExportResult {
  std::vector<std::string> written;
  std::vector<std::string> notes;  // one line each: sizes, errors, bone-length deviation
};

// `progress(done, total)` returns false to cancel.
using ExportProgress = std::function<bool(int done, int total)>;

// Checks the request before anything is computed: extension of --out, fps, format options.
Status checkExportRequest(const ExportRequest& request);

Result<ExportResult> runExport(Session& session, const ExportRequest& request,
                               const ExportProgress& progress = {});

// The colours a GIF keeps exactly: background, floor, legend swatches and text, heat ramp.
std::vector<std::array<std::uint8_t, 3>> reservedGifColors(const Session& session,
                                                           const ViewSettings& view);

// Which exported frame each output frame shows at `fps` (nearest earlier frame: a fixed timestep).
std::vector<int> resampleFrames(int frames, double sourceFps, double fps);

}  // namespace mocast::app
