// Running one export (see job.h).
#include "export/job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "base/file_io.h"
#include "base/user_error.h"
#include "export/gif_writer.h"
#include "export/gltf_writer.h"
#include "motion/bvh_from_positions.h"
#include "motion/bvh_writer.h"
#include "scene/palette.h"

namespace mocast::app {

namespace fs = std::filesystem;

namespace {

// ImGui's float → byte conversion (IM_F32_TO_INT8_SAT), which is how the legend's colours land.
std::uint8_t toByte(float x) {
  return std::uint8_t(int(std::clamp(x, 0.0f, 1.0f) * 255.0f + 0.5f));
}
Rgb toRgb(glm::vec3 c) {
  return {toByte(c.r), toByte(c.g), toByte(c.b)};
}

std::string sizeText(const std::string& path) {
  std::error_code ec;
  auto bytes = fs::file_size(path, ec);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f KB", ec ? 0.0 : double(bytes) / 1024.0);
  return buf;
}

Error cancelled(const std::string& out) {
  return makeError(out, 0, 0, "export cancelled", "nothing was written");
}

// Renders the exported frames one by one (resampled to the output rate) and hands them on.
Status renderFrames(Session& session, const ExportRequest& r, const ExportFrames& frames,
                    const ExportProgress& progress,
                    const std::function<Status(const render::Image&, int index, int total)>& sink) {
  MOCAST_ASSIGN_OR_RETURN(auto renderer, OffscreenFrames::create(r.width, r.height));
  const double fps = r.fps > 0 ? r.fps : frames.fps;
  std::vector<int> pick = resampleFrames(int(frames.frames.size()), frames.fps, fps);
  const int keepStart = session.windowStart();
  for (size_t k = 0; k < pick.size(); ++k) {
    if (progress && !progress(int(k), int(pick.size()))) return cancelled(r.out);
    const ExportFrame& f = frames.frames[size_t(pick[k])];
    session.setWindowStart(f.windowStart);
    render::Image img = renderer->render(session, r.view, f.step, r.overlay);
    MOCAST_TRY(sink(img, int(k), int(pick.size())));
  }
  session.setWindowStart(keepStart);
  if (progress) progress(int(pick.size()), int(pick.size()));
  return okStatus();
}

Status exportGif(Session& session, const ExportRequest& r, const ExportFrames& frames,
                 const ExportProgress& progress, ExportResult& result) {
  const double fps = r.fps > 0 ? r.fps : frames.fps;
  const int total = int(resampleFrames(int(frames.frames.size()), frames.fps, fps).size());
  std::vector<int> delays = gifDelays(total, fps);
  // The palette comes from the frames themselves: keep them all when there are few, else build
  // it from evenly spaced samples first and render again while encoding.
  constexpr int kKeepAll = 64;
  std::vector<render::Image> kept;
  std::vector<Rgb> reserved = reservedGifColors(session, r.view);
  std::unique_ptr<GifWriter> gif;
  auto openGifWithPaletteOfKept = [&] {
    std::vector<const render::Image*> samples;
    for (const auto& img : kept) samples.push_back(&img);
    gif = std::make_unique<GifWriter>(r.out, r.width, r.height, buildGifPalette(samples, reserved),
                                      r.dither);
  };
  if (total <= kKeepAll) {
    MOCAST_TRY(renderFrames(session, r, frames, progress, [&](const render::Image& img, int, int) {
      kept.push_back(img);
      return okStatus();
    }));
    openGifWithPaletteOfKept();
    for (size_t k = 0; k < kept.size(); ++k) MOCAST_TRY(gif->add(kept[k], delays[k]));
  } else {
    ExportFrames sampled = frames;
    sampled.frames.clear();
    for (int i = 0; i < 8; ++i)
      sampled.frames.push_back(frames.frames[frames.frames.size() * size_t(i) / 8]);
    ExportRequest once = r;
    once.fps = 0;
    MOCAST_TRY(renderFrames(session, once, sampled, {}, [&](const render::Image& img, int, int) {
      kept.push_back(img);
      return okStatus();
    }));
    openGifWithPaletteOfKept();
    MOCAST_TRY(renderFrames(
        session, r, frames, progress,
        [&](const render::Image& img, int k, int) { return gif->add(img, delays[size_t(k)]); }));
  }
  MOCAST_TRY(gif->finish());
  result.written.push_back(r.out);
  result.notes.push_back(std::to_string(total) + " frames at " + std::to_string(r.width) + "x" +
                         std::to_string(r.height) + ", " + sizeText(r.out));
  return okStatus();
}

Status exportPngs(Session& session, const ExportRequest& r, const ExportFrames& frames,
                  const ExportProgress& progress, ExportResult& result) {
  std::error_code ec;
  if (fs::exists(r.out, ec) && !(fs::is_directory(r.out, ec) && fs::is_empty(r.out, ec)))
    return makeError(r.out, 0, 0, "the output folder exists and is not empty",
                     "pick a new folder for --out");
  // Frames go into a temporary folder beside the target, renamed into place at the end.
  const std::string tmp = temporaryPathFor(r.out);
  fs::create_directories(tmp, ec);
  if (ec)
    return makeError(r.out, 0, 0, "cannot create the output folder: " + ec.message(),
                     "check the path");
  int count = 0;
  Status s = renderFrames(session, r, frames, progress, [&](const render::Image& img, int k, int) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03d.png", k);
    ++count;
    return render::savePng(img, (fs::path(tmp) / name).string());
  });
  if (s.ok()) {
    fs::remove(r.out, ec);  // an empty folder, if any
    fs::rename(tmp, r.out, ec);
    if (ec)
      s = makeError(r.out, 0, 0, "cannot move the frames into place: " + ec.message(),
                    "check the folder");
  }
  if (!s.ok()) {
    fs::remove_all(tmp, ec);
    return s;
  }
  result.written.push_back(r.out);
  result.notes.push_back(std::to_string(count) + " PNG frames");
  return okStatus();
}

Status exportGltf(Session& session, const ExportRequest& r, const ExportFrames& frames,
                  ExportResult& result) {
  GltfMetadata meta;
  meta.source = session.clip().path;
  meta.sourceFps = session.clip().fps;
  meta.windowStart = session.windowStart();
  meta.predictionStart = session.predictionStart();
  meta.inputN = session.inputN();
  meta.outputN = session.outputN();
  meta.animationName =
      asciiNodeName(fs::path(meta.source).stem().string()) +
      (frames.range == ExportRange::Window ? "_start" + std::to_string(meta.predictionStart)
                                           : "_clip");
  bool binary = r.format == ExportFormat::Glb;
  MOCAST_TRY(writeGltf(frames, session.jointNames(), session.parents(), meta, r.out, binary));
  result.written.push_back(r.out);
  if (!binary)
    result.written.push_back(
        (fs::path(r.out).parent_path() / (fs::path(r.out).stem().string() + ".bin")).string());
  result.notes.push_back(std::to_string(frames.frames.size()) + " keys per joint, " +
                         std::to_string(frames.sequences.size()) + " sequences, " +
                         sizeText(r.out));
  return okStatus();
}

Status exportBvh(Session& session, const ExportRequest& r, const ExportFrames& frames,
                 ExportResult& result) {
  if (frames.sequences.size() != 2)
    return usageError("a BVH holds one prediction; this export has " +
                          std::to_string(frames.sequences.size() - 1) + " models",
                      "name one model (one --checkpoint, or --zero-velocity), or none to export "
                      "the one mocast picks");
  MOCAST_ASSIGN_OR_RETURN(auto fit,
                          motion::fitRotations(session.clip(), frames.sequences[1].positions));
  MOCAST_TRY(motion::saveBvh(fit.clip, r.out));
  result.written.push_back(r.out);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "bone-length deviation of the prediction: max %.3f mm, mean %.3f mm; "
                "fitted joints off the prediction: max %.3f mm, mean %.3f mm",
                fit.maxBoneDeviationMm, fit.meanBoneDeviationMm, fit.maxPositionErrorMm,
                fit.meanPositionErrorMm);
  result.notes.push_back(buf);
  return okStatus();
}

}  // namespace

std::vector<int> resampleFrames(int frames, double sourceFps, double fps) {
  std::vector<int> out;
  if (frames <= 0) return out;
  for (int k = 0;; ++k) {
    int f = int(std::floor(k * sourceFps / fps + 1e-9));
    if (f >= frames) break;
    out.push_back(f);
  }
  return out;
}

std::vector<Rgb> reservedGifColors(const Session& session, const ViewSettings& view) {
  const Palette& pal = palette();
  std::vector<Rgb> out{toRgb(pal.background), toRgb(pal.floorA), toRgb(pal.floorB)};
  render::Legend legend = buildLegend(session, view);
  for (const auto& e : legend.entries) out.push_back(toRgb(e.color));
  out.push_back({235, 235, 235});  // legend and caption text (render/overlay.cpp)
  if (view.heat) {
    for (const glm::vec3& c : pal.heat.stops) out.push_back(toRgb(c));
    const int steps = 32;  // the legend's ramp, as render/overlay.cpp draws it
    for (int i = 0; i < steps; ++i)
      out.push_back(toRgb(pal.heat.at(pal.heat.maxMm * (i + 0.5f) / steps)));
    out.push_back({200, 200, 200});
  }
  return out;
}

Status checkExportRequest(const ExportRequest& r) {
  const char* want = nullptr;
  switch (r.format) {
    case ExportFormat::Gif:
      want = ".gif";
      break;
    case ExportFormat::Gltf:
      want = ".gltf";
      break;
    case ExportFormat::Glb:
      want = ".glb";
      break;
    case ExportFormat::Bvh:
      want = ".bvh";
      break;
    case ExportFormat::PngSeq:
      break;
  }
  if (r.out.empty()) return usageError("--out is empty", "name the file to write");
  if (want && fs::path(r.out).extension() != want)
    return usageError(std::string("--format ") + std::string(exportFormatName(r.format)) +
                          " writes a " + want + " file; --out is '" + r.out + "'",
                      std::string("e.g. --out forecast") + want);
  if (!std::isfinite(r.fps) || r.fps < 0 || r.fps > 100)
    return usageError("--fps must lie in (0, 100]",
                      "GIF viewers round delays under 2 cs up: 50 fps is the practical top");
  if (r.fps > 0 && r.format != ExportFormat::Gif && r.format != ExportFormat::PngSeq)
    return usageError("--fps applies to gif and png-seq only",
                      "glTF and BVH keep the clip's own frame times");
  if (r.dither && r.format != ExportFormat::Gif)
    return usageError("--dither applies to gif only", "PNG frames keep every colour");
  std::error_code ec;
  fs::path parent = fs::path(r.out).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    return makeError(r.out, 0, 0, "the folder " + parent.string() + " does not exist",
                     "create it first");
  return okStatus();
}

Result<ExportResult> runExport(Session& session, const ExportRequest& r,
                               const ExportProgress& progress) {
  MOCAST_TRY(checkExportRequest(r));
  int horizon = r.horizon > 0 ? r.horizon : session.outputN();
  MOCAST_ASSIGN_OR_RETURN(auto frames, collectExportFrames(session, r.range, horizon));
  ExportResult result;
  switch (r.format) {
    case ExportFormat::Gif:
      MOCAST_TRY(exportGif(session, r, frames, progress, result));
      break;
    case ExportFormat::PngSeq:
      MOCAST_TRY(exportPngs(session, r, frames, progress, result));
      break;
    case ExportFormat::Gltf:
    case ExportFormat::Glb:
      MOCAST_TRY(exportGltf(session, r, frames, result));
      break;
    case ExportFormat::Bvh:
      MOCAST_TRY(exportBvh(session, r, frames, result));
      break;
  }
  for (size_t s = 1; s < frames.sequences.size(); ++s) {
    int predicted = 0;
    for (float e : frames.sequences[s].mpjpe) predicted += !std::isnan(e);
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: mean MPJPE %.2f mm over %d predicted frames",
                  frames.sequences[s].name.c_str(), frames.sequences[s].meanMpjpe(), predicted);
    result.notes.push_back(buf);
  }
  return result;
}

}  // namespace mocast::app
