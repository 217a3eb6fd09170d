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
#include <functional>
#include <numeric>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "model/model_spec.h"
#include "motion/joint_set.h"
#include "motion/structure_map.h"
#include "render/overlay.h"
#include "viewer/commands.h"
#include "viewer/comparison.h"
#include "viewer/flat_fills.h"
#include "viewer/joint_table.h"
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
  // Ticks along the clip scrubber at a round number of seconds, about every 90 pixels, labelled.
  static void timeTicks(ImDrawList* dl, ImVec2 o, float width, float height, double clipSeconds) {
    double tick = 600.0;
    for (double nice : {600.0, 300.0, 120.0, 60.0, 30.0, 15.0, 10.0, 5.0, 2.0, 1.0, 0.5, 0.2, 0.1})
      if (clipSeconds / nice * 90.0 <= width) tick = nice;
    for (int k = 0; k * tick <= clipSeconds; ++k) {
      const float x = o.x + width * float(k * tick / std::max(clipSeconds, 1e-9));
      dl->AddLine(ImVec2(x, o.y + height - 6), ImVec2(x, o.y + height),
                  IM_COL32(200, 200, 200, 150));
      char buf[24];
      const double t = k * tick;
      if (t >= 60.0)
        std::snprintf(buf, sizeof buf, "%d:%02d", int(t / 60.0), int(std::lround(t)) % 60);
      else
        std::snprintf(buf, sizeof buf, tick < 1.0 ? "%.1f s" : "%.0f s", t);
      const float tw = ImGui::CalcTextSize(buf).x;
      if (x + 3 + tw < o.x + width)
        dl->AddText(ImVec2(x + 3, o.y + 1), IM_COL32(190, 190, 190, 200), buf);
    }
  }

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
    timeTicks(dl, o, width, height, frames * s.realFrameMs() / 1000.0);
    if (ImGui::IsItemActive()) {
      float f = (ImGui::GetIO().MousePos.x - o.x) / std::max(width, 1.0f) * float(frames);
      s.setPredictionStart(int(std::lround(f)));
    }
    if (ImGui::IsItemHovered()) {
      float f = (ImGui::GetIO().MousePos.x - o.x) / std::max(width, 1.0f) * float(frames);
      ImGui::SetTooltip("frame %d (%s)", int(f), secondsText(s, f).c_str());
    }
  }

  // A label before its widget, both on the current line.
  static void label(const char* text) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(text);
    ImGui::SameLine();
  }

  // "1.23 s" or "1 min 2.3 s" for a frame at the session's real rate.
  static std::string secondsText(const Session& s, double frames) {
    const double seconds = frames * s.realFrameMs() / 1000.0;
    char buf[48];
    if (seconds < 60.0)
      std::snprintf(buf, sizeof buf, "%.2f s", seconds);
    else
      std::snprintf(buf, sizeof buf, "%d min %.1f s", int(seconds / 60.0),
                    seconds - 60.0 * std::floor(seconds / 60.0));
    return buf;
  }

  static void timeline(Viewer& v) {
    Session& s = v.session();
    const float scale = v.settings().uiScale;
    if (ImGui::Button(v.state().playing ? "Pause" : "Play", ImVec2(64 * scale, 0))) v.togglePlay();
    ImGui::SameLine();
    ImGui::Checkbox("loop", &v.settings().loop);
    ImGui::SameLine();
    ImGui::Checkbox("advance", &v.settings().advance);
    ImGui::SameLine(0.0f, 18.0f * scale);
    label("speed");
    ImGui::SetNextItemWidth(90 * scale);
    ImGui::SliderFloat("##speed", &v.settings().speed, 0.0625f, 8.0f, "%.2fx",
                       ImGuiSliderFlags_Logarithmic);
    ImGui::SameLine(0.0f, 18.0f * scale);
    label("prediction start");
    int start = s.predictionStart();
    ImGui::SetNextItemWidth(110 * scale);
    if (ImGui::InputInt("##prediction-start", &start)) s.setPredictionStart(start);
    ImGui::SameLine();
    ImGui::TextDisabled("frame, at %s", secondsText(s, s.predictionStart()).c_str());
    // The horizon slider wants room: on a narrow window (or a large ui-scale) it gets a line.
    const float right = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x;
    if (ImGui::GetWindowWidth() - right > 360.0f * scale) ImGui::SameLine(0.0f, 18.0f * scale);
    label("horizon");
    int h = s.horizon();
    char text[128];
    const double ms = h * s.labelledFrameMs();
    if (std::fabs(s.realFrameMs() - s.labelledFrameMs()) > 0.5)
      std::snprintf(text, sizeof text, "%d of %d frames: +%.0f ms (%.0f ms real)", h, s.outputN(),
                    ms, h * s.realFrameMs());
    else
      std::snprintf(text, sizeof text, "%d of %d frames: +%.0f ms", h, s.outputN(), ms);
    ImGui::SetNextItemWidth(std::max(120.0f * scale, ImGui::GetContentRegionAvail().x));
    if (ImGui::SliderInt("##horizon", &h, 1, s.outputN(), text)) s.setHorizon(h);
    clipScrubber(v);
  }

  // [SECTION] plots
  // --------------------------------------------------------------------------------
  static void plots(Viewer& v) {
    Session& s = v.session();
    const float columnWidth = (ImGui::GetContentRegionAvail().x - 16) / 3.0f;
    std::vector<PlotSeries> horizonSeries, rollingSeries;
    std::vector<size_t> horizons;  // each series' own horizon, in session frames
    for (size_t t = 0; t < s.tracks().size(); ++t) {
      const Track& track = s.tracks()[t];
      if (!track.visible) continue;
      auto f = s.forecast(t, s.windowStart());
      if (!f) continue;
      horizonSeries.push_back({track.name, track.color, f->mpjpe});
      rollingSeries.push_back({track.name, track.color, s.rollingError(t)});
      horizons.push_back(f->mpjpe.size());
    }
    // Models of other horizons (siMLPe's 1 s beside 400 ms) each average over their own: say so.
    const bool ownHorizons = std::adjacent_find(horizons.begin(), horizons.end(),
                                                std::not_equal_to<>()) != horizons.end();
    for (size_t k = 0; ownHorizons && k < rollingSeries.size(); ++k)
      rollingSeries[k].label +=
          " (over " + std::to_string(int(std::lround(horizons[k] * s.labelledFrameMs()))) + " ms)";
    // Per-joint error at the current horizon frame: a row per joint, a column per model.
    ImGui::BeginChild("joint-bars", ImVec2(columnWidth, 0), true);
    ImGui::TextWrapped("per-joint error at +%.0f ms, mm (click a header to sort)",
                       s.horizon() * s.labelledFrameMs());
    drawJointTable(v);
    ImGui::EndChild();
    ImGui::SameLine();
    // Error against horizon, with the current horizon as cursor.
    ImGui::BeginChild("horizon-plot", ImVec2(columnWidth, 0), true);
    ImGui::TextWrapped("MPJPE against horizon (mm)");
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
      ImGui::TextWrapped("error over the clip (mean over the horizon), computing %d/%d",
                         progress.done, progress.total);
    else
      ImGui::TextWrapped(ownHorizons ? "error over the clip (mean over each model's own horizon)"
                                     : "error over the clip (mean over the horizon)");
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
      // The remove button before the name: a long picked name ("NAME (blended)") wraps instead
      // of running under it.
      if (ImGui::SmallButton("x")) remove = int(t);
      ImGui::SameLine();
      ImGui::TextWrapped("%s", track.name.c_str());
      if (ImGui::IsItemHovered()) {
        const auto& info = track.predictor->info();
        if (info.checkpoint.empty())
          ImGui::SetTooltip("%s", track.source.c_str());
        else  // the arithmetic too: bfloat16 forecasts differ slightly from float32 ones
          ImGui::SetTooltip("%s\n%s arithmetic (--precision)", track.source.c_str(),
                            std::string(model::precisionName(info.precision)).c_str());
      }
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
      // The same checkpoint may be open twice, blended and alone: the names tell them apart.
      if (m.source != t.source || m.model != t.name || m.baseline) continue;
      if (m.fit.required > 0)  // a model left out before it met the clip has no fit
        ImGui::TextWrapped(
            "frames at %g Hz, the clip at %g Hz (resampled %.2fx); %d of %d joints "
            "placed, %d synthesized",
            m.fit.modelFps, m.fit.clipFps, m.fit.resampling, m.fit.covered, m.fit.required,
            m.fit.synthesized);
      for (const std::string& w : m.fit.warnings) warningText(w);
      if (const std::string& blend = t.predictor->info().blend; !blend.empty())
        ImGui::TextWrapped("blended with the baselines by weights fit on the clip's first half: %s",
                           blend.c_str());
      if (!m.skipped.empty()) {
        ImGui::TextWrapped("not scored against the baselines: %s", m.skipped.c_str());
      } else if (std::string w = baselineWarning(score, m); !w.empty()) {
        warningText(w);
      } else {
        ImGui::TextWrapped(
            "beats both baselines on this clip: %.1f mm against %.1f (zero "
            "velocity) and %.1f (constant velocity) over %.0f ms (%d windows)",
            m.meanMm, m.zeroVelocityMm, m.constantVelocityMm, score.horizonMs, score.windows);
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
    clipFacts(v, c);
    if (const motion::MappedMotion* m = s.mapped())
      mappingFacts(s, *m);
    else if (c.format == motion::Format::Bvh)
      ImGui::TextDisabled("joint map: picked when a model is added");
    if (!c.warnings.empty() && ImGui::TreeNode("warnings", "%zu warning%s", c.warnings.size(),
                                               c.warnings.size() == 1 ? "" : "s")) {
      for (const auto& w : c.warnings) ImGui::TextWrapped("line %d: %s", w.line, w.what.c_str());
      ImGui::TreePop();
    }
    const std::optional<ClipScore> score = v.clipCheck().result();
    for (const Track& t : s.tracks()) trackFacts(s, t, score);
  }

  // Name, format, frames and rate, the dataset's step, units and axes.
  static void clipFacts(Viewer& v, const motion::Clip& c) {
    Session& s = v.session();
    ImGui::TextWrapped("%s", baseName(c.path).c_str());
    ImGui::TextWrapped("format %s, %d joints", std::string(motion::formatName(c.format)).c_str(),
                       c.skeleton.jointCount());
    ImGui::TextWrapped("%d frames at %g fps%s, %s", c.frameCount, c.fps,
                       c.fpsEstimated ? " (estimated)" : "",
                       secondsText(s, s.frameCount()).c_str());
    if (c.datasetStep > 1)  // LearnTrajDep's step labels its frames 25 Hz whatever their rate
      ImGui::TextWrapped("models see %s, labelled %g Hz%s; 1 step = %.1f ms real",
                         motion::everyNthFrame(c.datasetStep).c_str(), c.datasetFps,
                         c.datasetStep == motion::kDatasetFrameStep ? " (LearnTrajDep)" : "",
                         s.realFrameMs());
    if (c.format == motion::Format::Bvh) {
      unitsChoice(v, c);
    } else {  // the dataset defines its unit and axes; the models depend on them
      ImGui::TextWrapped("units: %s (%s)", std::string(motion::unitsName(c.units.units)).c_str(),
                         c.units.reason.c_str());
      ImGui::TextWrapped("up axis: %s", std::string(motion::upAxisName(c.up)).c_str());
    }
  }

  // How a BVH clip reaches the models: the map, its coverage, the rates, what it left out.
  static void mappingFacts(const Session& s, const motion::MappedMotion& m) {
    const motion::MapBinding& b = m.binding();
    std::string rates;  // "25 Hz", or "24 and 60 Hz" for models of several rates
    const std::vector<double> at = s.modelRates();
    for (size_t k = 0; k < at.size(); ++k) {
      char r[32];
      std::snprintf(r, sizeof r, "%g", at[k]);
      rates += (k == 0 ? "" : k + 1 == at.size() ? " and " : ", ") + std::string(r);
    }
    ImGui::TextWrapped("joint map: %s, %d of %d %s joints; models see it at %s Hz, %s",
                       b.map.name.c_str(), b.covered, b.required, b.set.name.c_str(), rates.c_str(),
                       m.scaleBones() ? "scaled to the model's bones" : "at its own bone lengths");
    if (!b.unmapped.empty()) {
      // A tree node's label does not wrap: the reason goes under it.
      const bool open = ImGui::TreeNode("unmapped", "%zu joints not mapped", b.unmapped.size());
      const float labelIndent = ImGui::GetTreeNodeToLabelSpacing();
      ImGui::Indent(labelIndent);
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextDisabled("they follow their parent");
      ImGui::PopTextWrapPos();
      ImGui::Unindent(labelIndent);
      if (open) {
        std::string names;
        for (const std::string& n : b.unmapped) names += (names.empty() ? "" : ", ") + n;
        ImGui::TextWrapped("%s", names.c_str());
        ImGui::TreePop();
      }
    }
    synthesizedJoints(b);
  }

  // One track: its name in its colour, window and size, its mean error, and its verdict
  // against the baselines.
  static void trackFacts(const Session& s, const Track& t, const std::optional<ClipScore>& score) {
    const auto& info = t.predictor->info();
    ImGui::Spacing();
    ImGui::PushStyleColor(ImGuiCol_Text, toImVec4(t.color));
    ImGui::TextWrapped("%s", t.name.c_str());
    ImGui::PopStyleColor();
    ImGui::TextWrapped("%s, %d -> %d frames, %s",
                       std::string(model::archName(info.spec.arch)).c_str(), info.spec.inputN,
                       info.spec.outputN, info.jointSet.name.c_str());
    if (!model::isBaseline(info.spec.arch))
      ImGui::TextWrapped("%.2f M parameters, dct %d", model::parameterCount(info.spec) / 1e6,
                         info.spec.dctN);
    auto rolling = s.rollingError(size_t(&t - &s.tracks()[0]));
    double sum = 0;
    int n = 0;
    for (float e : rolling)
      if (std::isfinite(e)) sum += e, ++n;
    if (n) ImGui::TextWrapped("mean error over this clip: %.1f mm (%d windows)", sum / n, n);
    if (score) clipVerdict(*score, t);
  }

  // Windows ranked by A's error, or by A's minus B's; a click jumps there, N / Shift+N step.
  // A menu of the session's tracks in their colours; `allowNone`: B may be none (A alone).
  static void trackCombo(Session& s, const char* id, int& index, bool allowNone) {
    const char* preview = index >= 0 ? s.tracks()[size_t(index)].name.c_str() : "(none)";
    ImGui::SetNextItemWidth(-1);
    if (!ImGui::BeginCombo(id, preview)) return;
    if (allowNone && ImGui::Selectable("(none: A's error alone)", index < 0)) index = -1;
    for (int t = 0; t < int(s.tracks().size()); ++t) {
      ImGui::PushStyleColor(ImGuiCol_Text, toImVec4(s.tracks()[size_t(t)].color));
      if (ImGui::Selectable(s.tracks()[size_t(t)].name.c_str(), index == t)) index = t;
      ImGui::PopStyleColor();
    }
    ImGui::EndCombo();
  }

  // The ranked windows, a row each: its prediction start in frames and seconds, and its value.
  static void comparisonRows(Viewer& v, bool difference) {
    Session& s = v.session();
    const std::vector<RankedWindow> ranked = rankWindows(s, v.state().compareA, v.state().compareB);
    const float rowHeight = ImGui::GetTextLineHeightWithSpacing();
    ImGui::BeginChild("compare-list", ImVec2(0, rowHeight * 7.5f), true);
    ImGuiListClipper clipper;
    clipper.Begin(int(ranked.size()));
    while (clipper.Step())
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        const RankedWindow& w = ranked[size_t(i)];
        char row[96];
        std::snprintf(row, sizeof row, "%3d. start %d (%s)", i + 1, w.start + s.inputN(),
                      secondsText(s, w.start + s.inputN()).c_str());
        ImGui::PushID(i);
        const bool here = std::abs(s.windowStart() - w.start) < std::max(1, s.outputN());
        if (ImGui::Selectable(row, here, ImGuiSelectableFlags_SpanAllColumns))
          v.jumpToComparisonRow(i);
        ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize("+000.0").x);
        ImGui::Text(difference ? "%+.1f" : "%.1f", w.value);
        ImGui::PopID();
      }
    if (ranked.empty()) ImGui::TextDisabled("no window predicted yet");
    ImGui::EndChild();
  }

  // Windows ranked by A's error, or by A's minus B's (docs/viewer.md §1.12).
  static void comparison(Viewer& v) {
    Session& s = v.session();
    if (s.tracks().empty()) return;
    ImGui::Spacing();
    if (!ImGui::CollapsingHeader("Compare windows", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ViewerState& st = v.state();
    const int n = int(s.tracks().size());
    st.compareA = std::clamp(st.compareA, 0, n - 1);
    if (st.compareB >= n) st.compareB = n > 1 ? (st.compareA == 0 ? 1 : 0) : -1;
    label("A");
    trackCombo(s, "##compare-a", st.compareA, false);
    label("B");
    trackCombo(s, "##compare-b", st.compareB, true);
    const bool difference = st.compareB >= 0 && st.compareB != st.compareA;
    const std::string a = shortTrackName(s, size_t(st.compareA));
    const std::string what = difference ? a + " - " + shortTrackName(s, size_t(st.compareB)) : a;
    ImGui::TextWrapped(
        "windows by %s (mean over the horizon, mm), worst first; N: next worse, "
        "Shift+N: next better",
        what.c_str());
    comparisonRows(v, difference);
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
  ViewerPanels::comparison(*this);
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
