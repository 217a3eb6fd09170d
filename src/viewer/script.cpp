// Scripted viewer input (see script.h).
#include "viewer/script.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>

#include "render/gl.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "base/file_io.h"
#include "base/json_text.h"
#include "render/gl_check.h"
#include "viewer/commands.h"
#include "viewer/comparison.h"
#include "viewer/joint_table.h"
#include "viewer/script_steps.h"
#include "viewer/viewer.h"

namespace mocast::app {

namespace {
std::string stepsHint() {
  return "each step is an object with some of: " + scriptStepKeys() + " (docs/viewer.md §7)";
}
}  // namespace

Result<std::unique_ptr<ViewerScript>> ViewerScript::load(const std::string& path) {
  MOCAST_ASSIGN_OR_RETURN(auto text, readWholeFile(path, 1 << 20));
  MOCAST_ASSIGN_OR_RETURN(auto j, parseJsonText(path, text, "the viewer script", stepsHint()));
  if (!(j.is_array() || (j.is_object() && j.contains("steps"))))
    return makeError(path, 0, 0, "a viewer script is a JSON list of steps (or {\"steps\": [...]})",
                     stepsHint());
  auto s = std::make_unique<ViewerScript>();
  s->path_ = path;
  s->steps_ = j.is_array() ? j : j["steps"];
  if (std::string error = checkScriptSteps(s->steps_); !error.empty())
    return makeError(path, 0, 0, error, stepsHint());
  return s;
}

namespace {

std::string clipUnits(const Viewer& v) {
  return v.session().hasClip() ? std::string(motion::unitsName(v.session().clip().units.units))
                               : "";
}
std::string clipUp(const Viewer& v) {
  return v.session().hasClip() ? std::string(motion::upAxisName(v.session().clip().up)) : "";
}
// The model panel's verdicts, as the clip check left them.
nlohmann::json clipCheckJson(const Viewer& v) {
  nlohmann::json rows = nlohmann::json::array();
  const std::optional<ClipScore> score = v.clipCheck().result();
  if (!score) return rows;
  for (const ClipModelScore& m : score->models)
    if (!m.baseline)
      rows.push_back({{"source", m.source},
                      {"model", m.model},
                      {"mean_mm", m.meanMm},
                      {"zero_velocity_mm", m.zeroVelocityMm},
                      {"constant_velocity_mm", m.constantVelocityMm},
                      {"warning", baselineWarning(*score, m)},
                      {"fit_warnings", m.fit.warnings}});
  return rows;
}
std::vector<std::string> trackSources(const Viewer& v) {
  std::vector<std::string> out;
  for (const Track& t : v.session().tracks()) out.push_back(t.source);
  return out;
}
// Each track's blend with the baselines (docs/viewer.md §3.8): "" where it shows the model alone.
std::vector<std::string> trackBlends(const Viewer& v) {
  std::vector<std::string> out;
  for (const Track& t : v.session().tracks()) out.push_back(t.predictor->info().blend);
  return out;
}

// The Export dialog's form from a script step; "" or what is wrong with the step.
std::string fillExportForm(Viewer& viewer, const nlohmann::json& j) {
  if (!j.is_object()) return "export takes an object of options";
  ExportForm& f = viewer.exportForm();
  if (j.contains("format")) {
    auto format = parseExportFormat(j["format"].get<std::string>());
    if (!format) return "unknown export format " + j["format"].dump();
    f.format = *format;
    f.out = withExportExtension(f.out, f.format);
  }
  if (j.contains("out")) f.out = j["out"].get<std::string>();
  if (j.contains("size")) {
    int w = 0, h = 0;
    if (std::sscanf(j["size"].get<std::string>().c_str(), "%dx%d", &w, &h) != 2)
      return "size is WxH, e.g. \"320x240\"";
    f.size[0] = w, f.size[1] = h;
  }
  f.fps = j.value("fps", f.fps);
  if (j.contains("range")) f.clipRange = j["range"].get<std::string>() == "clip";
  f.horizon = j.value("horizon", f.horizon);
  f.dither = j.value("dither", f.dither);
  f.legend = j.value("legend", f.legend);
  if (j.contains("tracks")) {
    f.tracks.assign(viewer.session().tracks().size(), false);
    for (const auto& t : j["tracks"]) {
      size_t i = t.get<size_t>();
      if (i >= f.tracks.size()) return "no track " + std::to_string(i);
      f.tracks[i] = true;
    }
  }
  return "";
}

nlohmann::json exportJson(const ExportOutcome& e) {
  return {{"state", kExportStateNames[e.state]},
          {"format", e.format},
          {"out", e.out},
          {"written", e.written},
          {"error", e.error},
          {"frames_drawn", e.framesDrawn}};
}

// The per-joint table as the panel shows it: the column tracks and each row's errors.
nlohmann::json jointTableJson(Viewer& viewer) {
  const ViewerState& st = viewer.state();
  JointTable t = jointTable(viewer.session(), st.compareA, st.compareB,
                            viewer.settings().sortJointBars ? st.jointSortColumn : -1);
  nlohmann::json rows = nlohmann::json::array();
  for (const JointRow& r : t.rows)
    rows.push_back({{"joint", r.joint},
                    {"name", r.name},
                    {"errors", r.errors},
                    {"difference", std::isfinite(r.difference) ? nlohmann::json(r.difference)
                                                               : nlohmann::json(nullptr)}});
  return {{"tracks", t.tracks}, {"difference", t.differenceA >= 0}, {"rows", rows}};
}

// The comparison list: the pair and the ranked windows.
nlohmann::json compareJson(const Viewer& viewer) {
  const ViewerState& st = viewer.state();
  nlohmann::json windows = nlohmann::json::array();
  for (const RankedWindow& w : rankWindows(viewer.session(), st.compareA, st.compareB))
    windows.push_back({{"start", w.start}, {"value", w.value}});
  return {{"a", st.compareA}, {"b", st.compareB}, {"windows", windows}};
}

// The comparison list's row (1-based) that the current window is, 0 when it is none.
int comparisonRank(const Viewer& viewer) {
  const ViewerState& st = viewer.state();
  const std::vector<RankedWindow> ranked = rankWindows(viewer.session(), st.compareA, st.compareB);
  for (size_t i = 0; i < ranked.size(); ++i)
    if (ranked[i].start == viewer.session().windowStart()) return int(i) + 1;
  return 0;
}

int keyCode(const std::string& k) {
  if (k == "Space") return GLFW_KEY_SPACE;
  if (k == "Left") return GLFW_KEY_LEFT;
  if (k == "Right") return GLFW_KEY_RIGHT;
  if (k == "Home") return GLFW_KEY_HOME;
  if (k == "End") return GLFW_KEY_END;
  if (k == "Esc") return GLFW_KEY_ESCAPE;
  if (k == ",") return GLFW_KEY_COMMA;
  if (k == ".") return GLFW_KEY_PERIOD;
  if (k == "+") return GLFW_KEY_EQUAL;
  if (k == "-") return GLFW_KEY_MINUS;
  if (k.size() == 1 && k[0] >= 'a' && k[0] <= 'z') return k[0] - 'a' + 'A';
  if (k.size() == 1 && ((k[0] >= 'A' && k[0] <= 'Z') || (k[0] >= '0' && k[0] <= '9'))) return k[0];
  return 0;
}
}  // namespace

void ViewerScript::recordFrameTimes() {
  stepTimes_.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count());
  timespec cpu{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu);  // all threads: llvmpipe's and the models' too
  stepCpuTimes_.push_back(double(cpu.tv_sec) + 1e-9 * double(cpu.tv_nsec));
  if (stepTimes_.size() == 2)
    firstFrameUnix_ =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// A wait step holds the script until its condition holds, up to a time limit (not a frame count:
// frames come faster or slower with the machine); running out is a failure.
bool ViewerScript::stillWaiting(bool done, int limitSeconds, const std::string& what,
                                const std::string& where) {
  const auto now = std::chrono::steady_clock::now();
  if (!waiting_) waitSince_ = now, waiting_ = true;
  if (!done && now - waitSince_ < std::chrono::seconds(limitSeconds)) return true;
  waiting_ = false;
  if (!done)
    failures_.push_back(where + ": " + what + " took over " + std::to_string(limitSeconds) + " s");
  return false;
}

bool ViewerScript::waitStepHolds(Viewer& viewer, const nlohmann::json& s,
                                 const std::string& where) {
  if (s.contains("wait_models"))
    return stillWaiting(viewer.pendingModels() == 0, 300, "loading the models", where);
  if (s.contains("wait_export")) {
    const auto& w = s["wait_export"];
    const bool running = viewer.lastExport().state == ExportState::Running;
    const bool enough = w.is_object() && viewer.exportWorker().done() >= w.value("done", 0);
    if (stillWaiting(!running || enough, 300, "the export", where)) return true;
    if (!running) exports_.push_back(exportJson(viewer.lastExport()));
    return false;
  }
  if (s.contains("wait_forecasts"))
    return stillWaiting(viewer.forecastProgress().finished(), 900, "the forecasts", where);
  if (s.contains("wait_clip_check"))
    return stillWaiting(!viewer.clipCheckBusy(), 300, "the clip check", where);
  return false;
}

// Steps that act at once: open, command, export, set_*, toggle_track, screenshot.
void ViewerScript::runActions(Viewer& viewer, const nlohmann::json& s, const std::string& where) {
  if (s.contains("open")) viewer.openPath(s["open"].get<std::string>());
  if (s.contains("command")) {
    if (const ViewerCommand* c = findViewerCommand(s["command"].get<std::string>()))
      c->run(viewer);
    else
      failures_.push_back(where + ": unknown command " + s["command"].dump());
  }
  if (s.contains("export")) {
    if (std::string error = fillExportForm(viewer, s["export"]); !error.empty())
      failures_.push_back(where + ": " + error);
    else
      viewer.startExport();
  }
  if (s.contains("cancel_export")) viewer.cancelExport();
  if (s.contains("set_start")) viewer.session().setPredictionStart(s["set_start"].get<int>());
  if (s.contains("set_horizon")) viewer.session().setHorizon(s["set_horizon"].get<int>());
  if (s.contains("set_units")) {  // {"set_units": {"units": "mm", "up": ""}}, "" = detected
    const auto& u = s["set_units"];
    viewer.setClipUnits(u.value("units", std::string()), u.value("up", std::string()));
  }
  if (s.contains("toggle_track")) {
    size_t i = s["toggle_track"].get<size_t>();
    if (i < viewer.session().tracks().size())
      viewer.session().tracks()[i].visible = !viewer.session().tracks()[i].visible;
    else
      failures_.push_back(where + ": no track " + std::to_string(i));
  }
  if (s.contains("screenshot")) viewer.requestScreenshot(s["screenshot"].get<std::string>());
  if (s.contains("compare")) {  // {"compare": [A, B]}, B = -1: A's error alone
    viewer.state().compareA = s["compare"][0].get<int>();
    viewer.state().compareB = s["compare"][1].get<int>();
  }
  if (s.contains("compare_row")) viewer.jumpToComparisonRow(s["compare_row"].get<int>());
  if (s.contains("sort_joints")) {  // a column of the per-joint table, -1: skeleton order
    const int column = s["sort_joints"].get<int>();
    viewer.settings().sortJointBars = column >= 0;
    if (column >= 0) viewer.state().jointSortColumn = column;
  }
}

void ViewerScript::checkExpectations(const Viewer& viewer, const nlohmann::json& e,
                                     const std::string& where) {
  auto fail = [&](const std::string& what) { failures_.push_back(where + ": " + what); };
  const Session& session = viewer.session();
  const std::string layout(kLayoutNames[viewer.settings().layout]);
  if (e.contains("layout") && e["layout"].get<std::string>() != layout) fail("layout is " + layout);
  if (e.contains("heat") && e["heat"].get<bool>() != viewer.settings().heat) fail("heat differs");
  if (e.contains("tracks") && e["tracks"].get<size_t>() != session.tracks().size())
    fail("tracks: " + std::to_string(session.tracks().size()));
  if (e.contains("units") && e["units"].get<std::string>() != clipUnits(viewer))
    fail("units are " + clipUnits(viewer));
  if (e.contains("up") && e["up"].get<std::string>() != clipUp(viewer))
    fail("up axis is " + clipUp(viewer));
  if (e.contains("horizon") && e["horizon"].get<int>() != session.horizon())
    fail("horizon is " + std::to_string(session.horizon()));
  if (e.contains("start") && e["start"].get<int>() != session.predictionStart())
    fail("prediction start is " + std::to_string(session.predictionStart()));
  if (e.contains("playing") && e["playing"].get<bool>() != viewer.state().playing)
    fail("playing differs");
  if (e.contains("export_dialog") &&
      e["export_dialog"].get<bool>() != viewer.state().exportDialogShown)
    fail("the Export dialog is not as expected");
  const std::string exportState(kExportStateNames[viewer.lastExport().state]);
  if (e.contains("export") && e["export"].get<std::string>() != exportState)
    fail("export is " + exportState +
         (viewer.lastExport().error.empty() ? "" : ": " + viewer.lastExport().error));
  if (e.contains("messages") && e["messages"].get<size_t>() != viewer.state().messages.size())
    fail("messages: " + std::to_string(viewer.state().messages.size()));
  if (e.contains("onion") && e["onion"].get<bool>() != viewer.settings().onion)
    fail("onion skin differs");
  if (e.contains("trails") && e["trails"].get<bool>() != viewer.settings().onionTrails)
    fail("trails differ");
  if (e.contains("follow") && e["follow"].get<bool>() != viewer.settings().followRoot)
    fail("follow differs");
  if (e.contains("framed") && viewer.state().frameMargin < e["framed"].get<float>())
    fail("a joint lies " + std::to_string(viewer.state().frameMargin) +
         " of the viewport from its edge, under " + e["framed"].dump());
  if (e.contains("pitch_above") && viewer.camera().pitchDegrees <= e["pitch_above"].get<float>())
    fail("camera pitch is " + std::to_string(viewer.camera().pitchDegrees));
  if (e.contains("compare_rank") && e["compare_rank"].get<int>() != comparisonRank(viewer))
    fail("the window is row " + std::to_string(comparisonRank(viewer)) + " of the comparison list");
}

// Steps that take frames: key, drag, scroll, frames, screenshot. True when this one does.
bool ViewerScript::startInput(const nlohmann::json& s, const std::string& where) {
  if (s.contains("key")) {
    pressKey_ = keyCode(s["key"].get<std::string>());
    if (!pressKey_) failures_.push_back(where + ": unknown key " + s["key"].dump());
    shift_ = s.value("shift", false);
    ctrl_ = s.value("ctrl", false);
    waitFrames_ = 1;
  } else if (s.contains("drag")) {
    dragX_ = s["drag"][0].get<float>();
    dragY_ = s["drag"][1].get<float>();
    dragFrames_ = 6;
    waitFrames_ = 7;
  } else if (s.contains("scroll")) {
    scroll_ = s["scroll"].get<float>();
    waitFrames_ = 1;
  } else if (s.contains("frames")) {
    waitFrames_ = s["frames"].get<int>();
  } else if (s.contains("screenshot")) {
    waitFrames_ = 1;
  } else {
    return false;
  }
  return true;
}

void ViewerScript::step(Viewer& viewer) {
  recordFrameTimes();
  if (waitFrames_ > 0) {
    --waitFrames_;
    return;
  }
  while (next_ < steps_.size()) {
    const nlohmann::json& s = steps_[next_];
    const std::string where = path_ + " step " + std::to_string(next_ + 1);
    if (waitStepHolds(viewer, s, where)) return;
    ++next_;
    runActions(viewer, s, where);
    if (s.contains("expect")) checkExpectations(viewer, s["expect"], where);
    if (startInput(s, where)) return;
  }
}

void ViewerScript::injectInput(Viewer& viewer) {
  ImGuiIO& io = ImGui::GetIO();
  if (releaseKey_) {
    io.KeysDown[releaseKey_] = false;
    io.KeyShift = io.KeyCtrl = false;
    releaseKey_ = 0;
  }
  if (pressKey_) {
    io.KeysDown[pressKey_] = true;
    io.KeyShift = shift_;
    io.KeyCtrl = ctrl_;
    releaseKey_ = pressKey_;
    pressKey_ = 0;
  }
  if (dragFrames_ > 0) {
    float cx = float(viewer.state().scene.x) + viewer.state().scene.width * 0.5f;
    float cy =
        io.DisplaySize.y - (float(viewer.state().scene.y) + viewer.state().scene.height * 0.5f);
    int done = 6 - dragFrames_;
    io.MousePos = ImVec2(cx + dragX_ * done / 5.0f, cy + dragY_ * done / 5.0f);
    io.MouseDown[0] = dragFrames_ > 1;
    --dragFrames_;
  }
  if (scroll_ != 0.0f) {
    float cx = float(viewer.state().scene.x) + viewer.state().scene.width * 0.5f;
    float cy =
        io.DisplaySize.y - (float(viewer.state().scene.y) + viewer.state().scene.height * 0.5f);
    io.MousePos = ImVec2(cx, cy);
    io.MouseWheel = scroll_;
    scroll_ = 0.0f;
  }
}

int ViewerScript::report(Viewer& viewer, const std::string& path) {
  int glErrors = render::glErrorCount();
  std::vector<double> frameMs;
  for (size_t i = 1; i < stepTimes_.size(); ++i)
    frameMs.push_back(1000.0 * (stepTimes_[i] - stepTimes_[i - 1]));
  std::vector<double> frameCpuMs;
  for (size_t i = 1; i < stepCpuTimes_.size(); ++i)
    frameCpuMs.push_back(1000.0 * (stepCpuTimes_[i] - stepCpuTimes_[i - 1]));
  nlohmann::json r = {
      {"script", path_},
      {"steps", steps_.size()},
      {"steps_run", next_},
      {"gl_errors", glErrors},
      {"failures", failures_},
      {"messages", viewer.state().messages},
      {"state",
       {{"layout", kLayoutNames[viewer.settings().layout]},
        {"heat", viewer.settings().heat},
        {"tracks", viewer.session().tracks().size()},
        {"track_sources", trackSources(viewer)},
        {"track_blends", trackBlends(viewer)},
        {"picked", viewer.state().picked},
        {"clip_check", clipCheckJson(viewer)},
        {"prediction_start", viewer.session().hasClip() ? viewer.session().predictionStart() : -1},
        {"horizon", viewer.session().horizon()},
        {"units", clipUnits(viewer)},
        {"up", clipUp(viewer)},
        {"camera_yaw", viewer.camera().yawDegrees},
        {"camera_pitch", viewer.camera().pitchDegrees},
        {"camera_distance", viewer.camera().distance},
        {"frame_margin", viewer.state().frameMargin},
        {"onion", viewer.settings().onion},
        {"joint_table", jointTableJson(viewer)},
        {"compare", compareJson(viewer)}}},
      {"export", exportJson(viewer.lastExport())},
      {"exports", exports_},
      {"timing",
       {{"frames", stepTimes_.size()},
        {"frame_ms", frameMs},
        {"frame_cpu_ms", frameCpuMs},
        {"first_frame_unix_s", firstFrameUnix_}}}};
  if (!path.empty()) {
    std::ofstream out(path);
    out << r.dump(2) << "\n";
  }
  for (const std::string& f : failures_) std::fprintf(stderr, "%s\n", f.c_str());
  if (glErrors) std::fprintf(stderr, "%s: %d GL errors\n", path_.c_str(), glErrors);
  return failures_.empty() && glErrors == 0 && next_ == steps_.size() ? 0 : 1;
}

}  // namespace mocast::app
