// The viewer's Export dialog and its background export (see export_dialog.h).
#include "viewer/export_dialog.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "viewer/viewer.h"

namespace mocast::app {

namespace fs = std::filesystem;

namespace {

bool rendersFrames(ExportFormat f) {
  return f == ExportFormat::Gif || f == ExportFormat::PngSeq;
}

}  // namespace

std::string withExportExtension(const std::string& out, ExportFormat format) {
  fs::path p(out.empty() ? "forecast" : out);
  p.replace_extension(format == ExportFormat::PngSeq ? ""
                                                     : "." + std::string(exportFormatName(format)));
  return p.string();
}

void Viewer::startExport() {
  if (exportWorker_.busy()) return message("an export is already running: wait or cancel it");
  if (!session_.hasClip()) return message("export: open a clip first");
  const ExportForm& f = exportForm_;
  ExportRequest r;
  r.format = f.format;
  r.out = f.out;
  r.width = f.size[0], r.height = f.size[1];
  r.fps = rendersFrames(f.format) ? f.fps : 0.0;  // glTF and BVH keep the frame times
  r.range = f.clipRange ? ExportRange::Clip : ExportRange::Window;
  r.horizon = f.clipRange ? f.horizon : 0;
  r.dither = f.format == ExportFormat::Gif && f.dither;
  r.view = viewSettings();  // the picture on screen: layout, heat, camera
  r.overlay = OverlayOptions{f.legend, f.legend};
  Status s = checkExportRequest(r);
  if (s.ok() && rendersFrames(r.format) && !windowGlIsMesa_)
    s = makeError(r.out, 0, 0,
                  "the viewer renders GIF and PNG exports only when its window uses Mesa's OpenGL",
                  "run `mocast export` from the command line, or export glTF/GLB/BVH here");
  if (!s.ok()) {
    lastExport_ = ExportOutcome{};
    lastExport_.state = ExportState::Failed;
    lastExport_.format = exportFormatName(r.format);
    lastExport_.out = r.out;
    lastExport_.error = s.error().formatForDisplay();
    return message(lastExport_.error);
  }
  // The worker gets its own session, so playing, scrubbing or opening files here cannot move
  // the frames under it; the tracks left out of the export are dropped from that copy only.
  std::unique_ptr<Session> copy = session_.snapshot();
  for (size_t t = copy->tracks().size(); t-- > 0;)
    if (t < f.tracks.size() && !f.tracks[t]) copy->removeTrack(t);
  lastExport_ = ExportOutcome{};
  lastExport_.state = ExportState::Running;
  lastExport_.format = exportFormatName(r.format);
  lastExport_.out = r.out;
  state_.status = "exporting " + r.out;
  exportWorker_.start(std::move(copy), std::move(r));
}

void Viewer::cancelExport() {
  if (exportWorker_.busy()) exportWorker_.cancel();
}

void Viewer::pollExport() {
  if (lastExport_.state != ExportState::Running) return;
  ++lastExport_.framesDrawn;
  auto result = exportWorker_.takeResult();
  if (!result) {
    if (!exportWorker_.busy())
      lastExport_.state = ExportState::Cancelled;  // stopped with the viewer
    state_.status = "exporting " + std::to_string(exportWorker_.done()) + "/" +
                    std::to_string(exportWorker_.total()) +
                    (exportWorker_.cancelRequested() ? ", cancelling" : "");
    return;
  }
  if (result->ok()) {
    lastExport_.state = ExportState::Done;
    lastExport_.written = (*result)->written;
    state_.status = "exported " + lastExport_.out;
    if (!(*result)->notes.empty()) state_.status += " (" + (*result)->notes.front() + ")";
  } else if (result->error().what == "export cancelled") {
    lastExport_.state = ExportState::Cancelled;
    state_.status = "export cancelled: nothing written";
  } else {
    lastExport_.state = ExportState::Failed;
    lastExport_.error = result->error().formatForDisplay();
    message(lastExport_.error);
  }
}

namespace {

// Format and output file; size, rate and legend for the formats that render frames.
void formatAndOutput(ExportForm& f) {
  if (ImGui::BeginCombo("format", std::string(exportFormatName(f.format)).c_str())) {
    for (ExportFormat k : kExportFormatNames.values())
      if (ImGui::Selectable(std::string(exportFormatName(k)).c_str(), k == f.format)) {
        f.format = k;
        f.out = withExportExtension(f.out, k);
      }
    ImGui::EndCombo();
  }
  ImGui::InputText("output", &f.out);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("a file (.gif, .gltf + .bin, .glb, .bvh) or a new folder for png-seq");
  ImGui::BeginDisabled(!rendersFrames(f.format));
  ImGui::InputInt2("size", f.size);
  ImGui::InputFloat("fps", &f.fps, 1.0f, 5.0f, f.fps > 0 ? "%.1f" : "clip rate");
  ImGui::Checkbox("legend and caption", &f.legend);
  ImGui::EndDisabled();
  if (f.format == ExportFormat::Gif) ImGui::Checkbox("dither (Floyd-Steinberg)", &f.dither);
}

// This window or the whole clip (at one horizon step), and which tracks go in.
void rangeAndTracks(ExportForm& f, const Session& s) {
  int range = f.clipRange ? 1 : 0;
  ImGui::RadioButton("this window", &range, 0);
  ImGui::SameLine();
  ImGui::RadioButton("whole clip", &range, 1);
  f.clipRange = range == 1;
  if (f.clipRange) ImGui::SliderInt("horizon step", &f.horizon, 0, s.outputN(), "%d (0 = last)");
  ImGui::TextUnformatted("tracks");
  f.tracks.resize(s.tracks().size(), true);
  for (size_t t = 0; t < s.tracks().size(); ++t) {
    bool on = f.tracks[t];
    ImGui::PushID(int(t));
    if (ImGui::Checkbox(s.tracks()[t].name.c_str(), &on)) f.tracks[t] = on;
    ImGui::PopID();
  }
  if (s.tracks().empty()) ImGui::TextDisabled("(no model: the ground truth only)");
}

// While an export runs: its progress and Cancel; otherwise Export and how the last one ended.
void progressOrStart(Viewer& v) {
  const ExportWorker& worker = v.exportWorker();
  if (worker.busy()) {
    const int total = std::max(1, worker.total());
    char text[64];
    std::snprintf(text, sizeof text, "%d / %d frames", worker.done(), worker.total());
    ImGui::ProgressBar(float(worker.done()) / float(total), ImVec2(300, 0), text);
    ImGui::SameLine();
    ImGui::BeginDisabled(worker.cancelRequested());
    if (ImGui::Button("Cancel", ImVec2(100, 0))) v.cancelExport();
    ImGui::EndDisabled();
    return;
  }
  if (ImGui::Button("Export", ImVec2(100, 0))) v.startExport();
  const ExportOutcome& last = v.lastExport();
  ImGui::SameLine();
  if (last.state == ExportState::Done)
    ImGui::TextWrapped("wrote %s", last.out.c_str());
  else if (last.state == ExportState::Failed)
    ImGui::TextDisabled("failed: see Problems");
  else if (last.state == ExportState::Cancelled)
    ImGui::TextDisabled("cancelled: nothing written");
}

}  // namespace

void drawExportDialog(Viewer& v) {
  bool& shown = v.state().exportDialogShown;
  if (!shown) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.3f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  // Sized to its contents: the form grows with the tracks and the range options.
  const ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize;
  if (!ImGui::Begin("Export", &shown, flags)) return ImGui::End();
  ImGui::PushItemWidth(300);
  ImGui::BeginDisabled(v.exportWorker().busy());  // the form is fixed while an export runs
  formatAndOutput(v.exportForm());
  rangeAndTracks(v.exportForm(), v.session());
  ImGui::EndDisabled();
  ImGui::Separator();
  progressOrStart(v);
  ImGui::PopItemWidth();
  ImGui::End();
}

}  // namespace mocast::app
