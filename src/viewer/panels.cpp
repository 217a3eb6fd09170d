// The viewer's ImGui panels: menu bar (from the command table), the timeline with the observed
// band and the horizon scrubber, the three linked plots, the sequence list, the info panel, the
// error panel, the open dialog and the help overlay (the Export dialog is export_dialog.cpp).
//
// [SECTION] layout
// [SECTION] menu bar
// [SECTION] timeline
// [SECTION] plots
// [SECTION] side panel
// [SECTION] dialogs and overlays
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "model/model_spec.h"
#include "motion/structure_map.h"
#include "render/overlay.h"
#include "viewer/commands.h"
#include "viewer/flat_fills.h"
#include "viewer/plot_widgets.h"
#include "viewer/viewer.h"

namespace mocast::app {

namespace fs = std::filesystem;

namespace {

// Text that asks for the user's attention: a poor fit, a model that loses to a baseline, units.
const ImVec4 kWarning(1.0f, 0.75f, 0.3f, 1.0f);
void warningText(const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, kWarning);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

// The docked panels draw no background of their own: it is a flat fill (flat_fills.h).
constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground;

// The current window's background as a flat fill, the colour as ImGui would blend it over black.
void queuePanelBackground() {
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  queueFlatFill(pos, ImVec2(pos.x + size.x, pos.y + size.y),
                ImVec4(bg.x * bg.w, bg.y * bg.w, bg.z * bg.w, 1.0f), false);
}

ImVec4 toImVec4(const glm::vec4& c) {
  return ImVec4(c.r, c.g, c.b, c.a);
}

std::string baseName(const std::string& path) {
  return fs::path(path).filename().string();
}

}  // namespace

struct ViewerPanels {
  // [SECTION] menu bar
  // -----------------------------------------------------------------------------
  static float menuBar(Viewer& v) {
    float height = 0;
    // Its background is a flat fill (flat_fills.h); the menus that open from it keep theirs.
    const ImGuiStyle& style = ImGui::GetStyle();
    const ImVec4 barColor = style.Colors[ImGuiCol_MenuBarBg];
    ImGui::PushStyleColor(ImGuiCol_MenuBarBg, ImVec4(0, 0, 0, 0));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
    const bool open = ImGui::BeginMainMenuBar();
    ImGui::PopStyleColor(2);
    if (open) {
      queueFlatFill(ImGui::GetWindowPos(),
                    ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowSize().x,
                           ImGui::GetWindowPos().y + ImGui::GetWindowSize().y),
                    barColor, false);
      for (const char* menu : {"File", "View", "Playback", "Help"}) {
        if (!ImGui::BeginMenu(menu)) continue;
        for (const ViewerCommand& c : viewerCommands()) {
          if (std::string(c.menu) != menu) continue;
          bool checked = c.checked ? c.checked(v) : false;
          if (ImGui::MenuItem(c.label, c.shortcut.text().c_str(), checked)) c.run(v);
          if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.help);
        }
        if (std::string(menu) == "File" && ImGui::BeginMenu("Recent files")) {
          for (const std::string& f : v.settings().recentFiles)
            if (ImGui::MenuItem(f.c_str())) v.openPath(f);
          if (v.settings().recentFiles.empty()) ImGui::TextDisabled("(none yet)");
          ImGui::EndMenu();
        }
        ImGui::EndMenu();
      }
      if (!v.state().status.empty()) {
        ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(v.state().status.c_str()).x -
                        20);
        ImGui::TextDisabled("%s", v.state().status.c_str());
      }
      height = ImGui::GetWindowSize().y;
      ImGui::EndMainMenuBar();
    }
    return height;
  }

  // [SECTION] timeline ----------------------------------------------------------------------------

  // A clip scrubber: the whole clip, the observed band before the prediction start and the
  // predicted span after it; dragging sets the prediction start.
  static void clipScrubber(Viewer& v) {
    Session& s = v.session();
    const int frames = std::max(1, s.frameCount());
    const float width = ImGui::GetContentRegionAvail().x, height = 26.0f;
    ImVec2 o = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("clip-scrubber", ImVec2(width, height));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    auto xAt = [&](float f) { return o.x + width * f / float(frames); };
    dl->AddRectFilled(o, ImVec2(o.x + width, o.y + height), IM_COL32(38, 40, 45, 255), 3.0f);
    const int p = s.predictionStart();
    dl->AddRectFilled(ImVec2(xAt(float(p - s.inputN())), o.y), ImVec2(xAt(float(p)), o.y + height),
                      IM_COL32(86, 180, 233, 90));
    dl->AddRectFilled(ImVec2(xAt(float(p)), o.y), ImVec2(xAt(float(p + s.outputN())), o.y + height),
                      IM_COL32(230, 159, 0, 70));
    float head = xAt(float(p + s.horizon() - 1) + 0.5f);
    dl->AddLine(ImVec2(head, o.y - 2), ImVec2(head, o.y + height + 2), IM_COL32(255, 255, 255, 220),
                2.0f);
    for (int t = 0; t <= 10; ++t) {
      float x = o.x + width * t / 10.0f;
      dl->AddLine(ImVec2(x, o.y + height - 5), ImVec2(x, o.y + height),
                  IM_COL32(200, 200, 200, 120));
    }
    if (ImGui::IsItemActive()) {
      float f = (ImGui::GetIO().MousePos.x - o.x) / std::max(width, 1.0f) * float(frames);
      s.setPredictionStart(int(std::lround(f)));
    }
    if (ImGui::IsItemHovered()) {
      float f = (ImGui::GetIO().MousePos.x - o.x) / std::max(width, 1.0f) * float(frames);
      ImGui::SetTooltip("frame %d (%.2f s)", int(f), f * s.realFrameMs() / 1000.0);
    }
  }

  static void timeline(Viewer& v) {
    Session& s = v.session();
    if (ImGui::Button(v.state().playing ? "Pause" : "Play", ImVec2(64, 0))) v.togglePlay();
    ImGui::SameLine();
    ImGui::Checkbox("loop", &v.settings().loop);
    ImGui::SameLine();
    ImGui::Checkbox("advance", &v.settings().advance);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    ImGui::SliderFloat("speed", &v.settings().speed, 0.0625f, 8.0f, "%.2fx",
                       ImGuiSliderFlags_Logarithmic);
    ImGui::SameLine();
    int start = s.predictionStart();
    ImGui::SetNextItemWidth(170);
    if (ImGui::InputInt("prediction start", &start)) s.setPredictionStart(start);
    ImGui::SameLine();
    int h = s.horizon();
    char label[96];
    double ms = h * s.labelledFrameMs();
    if (std::fabs(s.realFrameMs() - s.labelledFrameMs()) > 0.5)
      std::snprintf(label, sizeof label, "+%.0f ms (%.0f ms real)", ms, h * s.realFrameMs());
    else
      std::snprintf(label, sizeof label, "+%.0f ms", ms);
    ImGui::SetNextItemWidth(std::max(120.0f, ImGui::GetContentRegionAvail().x - 90));
    if (ImGui::SliderInt("horizon", &h, 1, s.outputN(), label)) s.setHorizon(h);
    clipScrubber(v);
  }

  // [SECTION] plots
  // --------------------------------------------------------------------------------
  static void plots(Viewer& v) {
    Session& s = v.session();
    const float columnWidth = (ImGui::GetContentRegionAvail().x - 16) / 3.0f;
    std::vector<PlotSeries> horizonSeries, rollingSeries;
    std::vector<glm::vec4> colors;
    std::vector<std::shared_ptr<const Forecast>> forecasts;
    for (size_t t = 0; t < s.tracks().size(); ++t) {
      const Track& track = s.tracks()[t];
      if (!track.visible) continue;
      auto f = s.forecast(t, s.windowStart());
      if (!f) continue;
      forecasts.push_back(f);
      colors.push_back(track.color);
      horizonSeries.push_back({track.name, track.color, f->mpjpe});
      rollingSeries.push_back({track.name, track.color, s.rollingError(t)});
    }
    // Per-joint error at the current horizon frame.
    ImGui::BeginChild("joint-bars", ImVec2(columnWidth, 0), true);
    ImGui::Text("per-joint error at +%.0f ms (mm)", s.horizon() * s.labelledFrameMs());
    ImGui::SameLine();
    ImGui::Checkbox("sort", &v.settings().sortJointBars);
    if (!forecasts.empty()) {
      const int frame = std::min(s.predictionStart() + s.horizon() - 1, s.frameCount() - 1);
      const float* truth = s.truth().frame(frame);
      std::vector<Bar> bars;
      float maxValue = 1.0f;
      for (int j = 0; j < s.truth().joints; ++j) {
        Bar b{s.jointNames()[size_t(j)], {}};
        for (const auto& f : forecasts) {
          const float* p = f->predicted.at(std::min(s.horizon(), f->predicted.frames) - 1, j);
          const float* q = truth + 3 * j;
          float e = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                              (p[2] - q[2]) * (p[2] - q[2]));
          b.values.push_back(e);
          maxValue = std::max(maxValue, e);
        }
        if (b.values.empty() || *std::max_element(b.values.begin(), b.values.end()) < 1e-3f)
          continue;  // constant joints
        bars.push_back(std::move(b));
      }
      if (v.settings().sortJointBars)
        std::stable_sort(bars.begin(), bars.end(),
                         [](const Bar& a, const Bar& b) { return a.values[0] > b.values[0]; });
      barChart("bars", bars, colors, maxValue);
    } else {
      ImGui::TextDisabled(v.pendingModels() ? "loading models..." : "no model: open a checkpoint");
    }
    ImGui::EndChild();
    ImGui::SameLine();
    // Error against horizon, with the current horizon as cursor.
    ImGui::BeginChild("horizon-plot", ImVec2(columnWidth, 0), true);
    ImGui::Text("MPJPE against horizon (mm)");
    LinePlotSpec hs;
    hs.id = "horizon";
    hs.height = ImGui::GetContentRegionAvail().y - 4;
    for (int k = 1; k <= s.outputN(); ++k) hs.xLabels.push_back(float(k * s.labelledFrameMs()));
    hs.xUnit = " ms";
    hs.cursor = s.horizon() - 1;
    if (auto clicked = linePlot(hs, horizonSeries)) s.setHorizon(*clicked + 1);
    ImGui::EndChild();
    ImGui::SameLine();
    // Rolling-forecast error over the whole clip, with the current start.
    ImGui::BeginChild("rolling-plot", ImVec2(0, 0), true);
    const ForecastProgress progress = v.forecastProgress();
    if (progress.total > 0 && !progress.finished())
      ImGui::Text("error over the clip (mean over the horizon)  computing %d/%d", progress.done,
                  progress.total);
    else
      ImGui::Text("error over the clip (mean over the horizon)");
    LinePlotSpec rs;
    rs.id = "rolling";
    rs.height = ImGui::GetContentRegionAvail().y - 4;
    rs.cursor = s.windowStart();
    rs.cache = &v.rollingPlot();
    rs.xUnit = "";
    for (int k = 0; k <= s.lastStart(); ++k) rs.xLabels.push_back(float(k + s.inputN()));
    if (auto clicked = linePlot(rs, rollingSeries)) s.setWindowStart(*clicked);
    ImGui::EndChild();
  }

  // [SECTION] side panel
  // ---------------------------------------------------------------------------
  static void sequences(Viewer& v) {
    Session& s = v.session();
    ImGui::TextUnformatted("Sequences");
    ImGui::Separator();
    ImGui::Checkbox("##gt", &v.settings().showGroundTruth);
    ImGui::SameLine();
    ImGui::ColorButton("##gtc", ImVec4(0.66f, 0.66f, 0.66f, 1), ImGuiColorEditFlags_NoTooltip);
    ImGui::SameLine();
    ImGui::TextUnformatted("ground truth");
    int remove = -1;
    for (size_t t = 0; t < s.tracks().size(); ++t) {
      Track& track = s.tracks()[t];
      ImGui::PushID(int(t));
      ImGui::Checkbox("##visible", &track.visible);
      ImGui::SameLine();
      ImGui::ColorEdit4("##color", &track.color.r,
                        ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_NoLabel);
      ImGui::SameLine();
      ImGui::TextUnformatted(track.name.c_str());
      if (ImGui::IsItemHovered()) {
        const auto& info = track.predictor->info();
        if (info.checkpoint.empty())
          ImGui::SetTooltip("%s", track.source.c_str());
        else  // the arithmetic too: bfloat16 forecasts differ slightly from float32 ones
          ImGui::SetTooltip("%s\n%s arithmetic (--precision)", track.source.c_str(),
                            std::string(model::precisionName(info.precision)).c_str());
      }
      ImGui::SameLine(ImGui::GetContentRegionAvail().x + ImGui::GetCursorPosX() - 20);
      if (ImGui::SmallButton("x")) remove = int(t);
      ImGui::PopID();
    }
    if (remove >= 0) v.removeTrack(size_t(remove));
    if (v.pendingModels() > 0) ImGui::TextDisabled("loading %d model(s)...", v.pendingModels());
    if (!v.state().picked.empty()) ImGui::TextWrapped("%s", v.state().picked.c_str());
    if (ImGui::Button("Open...")) v.openDialog();
    ImGui::SameLine();
    if (ImGui::Button("+ zero-velocity")) v.addZeroVelocity();
  }

  // Two combos: "auto: <guess>" first, then every unit (up axis). Picking one reads the clip
  // again and remembers the choice for the file.
  static void unitsChoice(Viewer& v, const motion::Clip& c) {
    auto name = [](motion::Units u) { return std::string(motion::unitsName(u)); };
    std::string units = c.units.overridden ? name(c.units.units) : "";
    std::string up = c.upOverridden ? std::string(motion::upAxisName(c.up)) : "";
    bool changed = false;
    auto comboWidth = [](const char* widest) {
      return ImGui::CalcTextSize(widest).x + 2 * ImGui::GetStyle().FramePadding.x +
             ImGui::GetFrameHeight();
    };
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("units");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(comboWidth("auto: cmu"));
    std::string autoUnits = "auto: " + name(c.units.detected);
    if (ImGui::BeginCombo("##units", units.empty() ? autoUnits.c_str() : units.c_str())) {
      if (ImGui::Selectable(autoUnits.c_str(), units.empty())) units.clear(), changed = true;
      for (motion::Units u : motion::kUnitsNames.values())
        if (ImGui::Selectable(name(u).c_str(), units == name(u))) units = name(u), changed = true;
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::TextUnformatted("up");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(comboWidth("auto: y"));
    std::string autoUp = "auto: " + std::string(motion::upAxisName(c.detectedUp));
    if (ImGui::BeginCombo("##up", up.empty() ? autoUp.c_str() : up.c_str())) {
      if (ImGui::Selectable(autoUp.c_str(), up.empty())) up.clear(), changed = true;
      for (const char* axis : {"y", "z"})
        if (ImGui::Selectable(axis, up == axis)) up = axis, changed = true;
      ImGui::EndCombo();
    }
    if (c.units.unusualHeight && !c.units.overridden) warningText("check the units:");
    ImGui::TextWrapped("%s", c.units.reason.c_str());
    if (changed) v.setClipUnits(units, up);
  }

  // The track's fit and its score beside both baselines, as `mocast eval --clips` gives them; a
  // model that loses to a baseline, and a poor fit, in the warning colour.
  static void clipVerdict(const ClipScore& score, const Track& t) {
    for (const ClipModelScore& m : score.models) {
      if (m.source != t.source || m.baseline) continue;
      ImGui::TextWrapped(
          "frames at %g Hz, the clip at %g Hz (resampled %.2fx); %d of %d joints "
          "placed, %d synthesized",
          m.fit.modelFps, m.fit.clipFps, m.fit.resampling, m.fit.covered, m.fit.required,
          m.fit.synthesized);
      for (const std::string& w : m.fit.warnings) warningText(w);
      if (!m.skipped.empty()) {
        ImGui::TextWrapped("not scored against the baselines: %s", m.skipped.c_str());
      } else if (std::string w = baselineWarning(score, m); !w.empty()) {
        warningText(w);
      } else {
        ImGui::TextWrapped(
            "beats both baselines on this clip: %.1f mm against %.1f (zero "
            "velocity) and %.1f (constant velocity) over %.0f ms",
            m.meanMm, m.zeroVelocityMm, m.constantVelocityMm, score.horizonMs);
      }
      return;
    }
  }

  // The model joints a structure binding placed where the skeleton has none (docs/viewer.md
  // §3.6): they are drawn and fed to the models but left out of the error.
  static void synthesizedJoints(const motion::MapBinding& b) {
    const int count = int(std::count(b.synthesized.begin(), b.synthesized.end(), true));
    const std::string names = motion::synthesizedNames(b);
    if (count > 0 && ImGui::TreeNode("synthesized", "%d joints synthesized (not scored)", count)) {
      ImGui::TextWrapped("%s", names.c_str());
      ImGui::TreePop();
    }
  }

  static void info(Viewer& v) {
    Session& s = v.session();
    ImGui::Spacing();
    ImGui::TextUnformatted("Clip");
    ImGui::Separator();
    if (!s.hasClip()) {
      ImGui::TextDisabled("no clip: File > Open, or drop a file here");
      return;
    }
    const motion::Clip& c = s.clip();
    ImGui::TextWrapped("%s", baseName(c.path).c_str());
    ImGui::Text("format %s, %d joints", std::string(motion::formatName(c.format)).c_str(),
                c.skeleton.jointCount());
    ImGui::Text("%d frames at %g fps%s", c.frameCount, c.fps, c.fpsEstimated ? " (estimated)" : "");
    if (c.datasetStep > 1)
      ImGui::TextWrapped(
          "models see every %d frames, labelled %g Hz (LearnTrajDep); 1 step = %.1f ms real",
          c.datasetStep, c.datasetFps, s.realFrameMs());
    if (c.format == motion::Format::Bvh) {
      unitsChoice(v, c);
    } else {  // the dataset defines its unit and axes; the models depend on them
      ImGui::TextWrapped("units: %s (%s)", std::string(motion::unitsName(c.units.units)).c_str(),
                         c.units.reason.c_str());
      ImGui::Text("up axis: %s", std::string(motion::upAxisName(c.up)).c_str());
    }
    if (const motion::MappedMotion* m = s.mapped()) {
      const motion::MapBinding& b = m->binding();
      ImGui::TextWrapped(
          "joint map: %s, %d of %d %s joints; models see it at %g Hz, %s", b.map.name.c_str(),
          b.covered, b.required, b.set.name.c_str(), m->modelFps(),
          m->scaleBones() ? "scaled to the model's bones" : "at its own bone lengths");
      if (!b.unmapped.empty() &&
          ImGui::TreeNode("unmapped", "%zu joints not mapped (they follow their parent)",
                          b.unmapped.size())) {
        std::string names;
        for (const std::string& n : b.unmapped) names += (names.empty() ? "" : ", ") + n;
        ImGui::TextWrapped("%s", names.c_str());
        ImGui::TreePop();
      }
      synthesizedJoints(b);
    } else if (c.format == motion::Format::Bvh) {
      ImGui::TextDisabled("joint map: picked when a model is added");
    }
    if (!c.warnings.empty() && ImGui::TreeNode("warnings", "%zu warnings", c.warnings.size())) {
      for (const auto& w : c.warnings) ImGui::TextWrapped("line %d: %s", w.line, w.what.c_str());
      ImGui::TreePop();
    }
    const std::optional<ClipScore> score = v.clipCheck().result();
    for (const Track& t : s.tracks()) {
      const auto& info = t.predictor->info();
      ImGui::Spacing();
      ImGui::TextColored(toImVec4(t.color), "%s", t.name.c_str());
      ImGui::Text("%s, %d -> %d frames, %s", std::string(model::archName(info.spec.arch)).c_str(),
                  info.spec.inputN, info.spec.outputN, info.jointSet.name.c_str());
      if (!model::isBaseline(info.spec.arch))
        ImGui::Text("%.2f M parameters, dct %d", model::parameterCount(info.spec) / 1e6,
                    info.spec.dctN);
      auto rolling = s.rollingError(&t - &s.tracks()[0]);
      double sum = 0;
      int n = 0;
      for (float e : rolling)
        if (std::isfinite(e)) sum += e, ++n;
      if (n) ImGui::Text("mean error over this clip: %.1f mm (%d windows)", sum / n, n);
      if (score) clipVerdict(*score, t);
    }
  }

  static void messages(Viewer& v) {
    if (v.state().messages.empty()) return;
    ImGui::Spacing();
    ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.4f, 1.0f), "Problems (%zu)",
                       v.state().messages.size());
    ImGui::Separator();
    for (const std::string& m : v.state().messages) ImGui::TextWrapped("%s", m.c_str());
    if (ImGui::SmallButton("clear")) v.state().messages.clear();
  }

  // [SECTION] dialogs and overlays
  // -----------------------------------------------------------------
  static void openDialog(Viewer& v) {
    if (v.state().openDialogShown) ImGui::OpenPopup("Open");
    v.state().openDialogShown = false;
    ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_Appearing);
    if (ImGui::BeginPopupModal("Open", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
      ImGui::TextWrapped(
          "A clip (.bvh, H3.6M or CMU .txt) or a checkpoint folder (with meta.json). You can also "
          "drop files on the window.");
      ImGui::SetNextItemWidth(-1);
      if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
      bool go =
          ImGui::InputText("##path", &v.state().openPathText, ImGuiInputTextFlags_EnterReturnsTrue);
      if (ImGui::Button("Open") || go) {
        v.openPath(v.state().openPathText);
        ImGui::CloseCurrentPopup();
      }
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
      if (!v.settings().recentFiles.empty()) {
        ImGui::Separator();
        ImGui::TextDisabled("recent");
        for (const std::string& f : v.settings().recentFiles)
          if (ImGui::Selectable(f.c_str())) {
            v.openPath(f);
            ImGui::CloseCurrentPopup();
          }
      }
      ImGui::EndPopup();
    }
  }

  static void help(Viewer& v) {
    if (!v.state().helpShown) return;
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.92f);
    ImGui::Begin("Shortcuts (H to close)", &v.state().helpShown,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    if (ImGui::BeginTable("keys", 3, ImGuiTableFlags_RowBg)) {
      for (const ViewerCommand& c : viewerCommands()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(c.shortcut.text().c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(c.label);
        ImGui::TableNextColumn();
        ImGui::TextDisabled("%s", c.help);
      }
      ImGui::EndTable();
    }
    ImGui::Separator();
    ImGui::TextUnformatted(
        "Mouse: left-drag orbits, right-drag pans, wheel zooms. Click a plot to move the "
        "playhead.");
    ImGui::End();
  }

  static void overlay(Viewer& v) {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    ImGuiIO& io = ImGui::GetIO();
    float top = io.DisplaySize.y - float(v.state().scene.y + v.state().scene.height);
    ViewSettings vs = v.viewSettings();
    render::drawLegend(dl, buildLegend(v.session(), vs), float(v.state().scene.x), top);
    render::drawCaption(dl, captionText(v.session(), v.session().horizon()),
                        float(v.state().scene.x), top, float(v.state().scene.width),
                        float(v.state().scene.height));
    if (v.layout() == Layout::SideBySide) {
      std::vector<const Track*> visible;
      for (const Track& t : v.session().tracks())
        if (t.visible) visible.push_back(&t);
      for (size_t i = 0; i < visible.size() && visible.size() > 1; ++i) {
        float x = float(v.state().scene.x) +
                  float(v.state().scene.width) * float(i) / float(visible.size());
        dl->AddText(ImVec2(x + 10, top + float(v.state().scene.height) - 50),
                    ImGui::ColorConvertFloat4ToU32(toImVec4(visible[i]->color)),
                    visible[i]->name.c_str());
        if (i > 0)
          dl->AddLine(ImVec2(x, top), ImVec2(x, top + float(v.state().scene.height)),
                      IM_COL32(0, 0, 0, 200), 2.0f);
      }
    }
  }
};

// [SECTION] layout -------------------------------------------------------------------------------

void Viewer::drawPanels() {
  ImGuiIO& io = ImGui::GetIO();
  const float scale = settings_.uiScale;
  const float menuHeight = ViewerPanels::menuBar(*this);
  const float sideWidth = 330.0f * scale,
              bottomHeight = std::min(310.0f * scale, io.DisplaySize.y * 0.45f);
  const ImVec2 size = io.DisplaySize;

  ImGui::SetNextWindowPos(ImVec2(0, size.y - bottomHeight));
  ImGui::SetNextWindowSize(ImVec2(size.x, bottomHeight));
  ImGui::Begin("##bottom", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar);
  queuePanelBackground();
  if (session_.hasClip()) {
    ViewerPanels::timeline(*this);
    ViewerPanels::plots(*this);
  } else {
    ImGui::TextDisabled(
        "Open a clip: File > Open (Ctrl+O), drop a file on the window, or File > Open the demo.");
  }
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(size.x - sideWidth, menuHeight));
  ImGui::SetNextWindowSize(ImVec2(sideWidth, size.y - menuHeight - bottomHeight));
  ImGui::Begin("##side", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar);
  queuePanelBackground();
  ViewerPanels::sequences(*this);
  ViewerPanels::info(*this);
  ViewerPanels::messages(*this);
  ImGui::End();

  ViewerPanels::openDialog(*this);
  drawExportDialog(*this);
  ViewerPanels::help(*this);

  // The 3D area in framebuffer pixels (GL origin at the bottom left).
  const float fx = io.DisplayFramebufferScale.x > 0 ? io.DisplayFramebufferScale.x : 1.0f;
  const float fy = io.DisplayFramebufferScale.y > 0 ? io.DisplayFramebufferScale.y : 1.0f;
  state_.scene.x = 0;
  state_.scene.y = int(bottomHeight * fy);
  state_.scene.width = std::max(1, int((size.x - sideWidth) * fx));
  state_.scene.height = std::max(1, int((size.y - menuHeight - bottomHeight) * fy));
  ViewerPanels::overlay(*this);
}

}  // namespace mocast::app
