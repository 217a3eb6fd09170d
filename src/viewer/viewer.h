// `mocast view`: the 3D comparison GUI. One Viewer owns the window, the Session, the view state
// and three helper threads: one loads checkpoints (LibTorch starts up while the first frames are
// already on screen), one fills the forecast cache for every start frame, one runs an export on
// a snapshot of the session.
//
// Files: viewer.cpp (loop, input, threads), panels.cpp (ImGui panels and plots),
// export_dialog.cpp (the Export dialog), commands.cpp (the command table behind menus, shortcuts
// and the help overlay), script.cpp (scripted input for tests). The panels, commands and script
// use the actions below and ViewerState (viewer_state.h), never the Viewer's private members.
#pragma once

#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "export/worker.h"
#include "render/renderer.h"
#include "render/window_context.h"
#include "scene/framing.h"
#include "scene/scene_builder.h"
#include "session/clip_check.h"
#include "session/session.h"
#include "viewer/export_dialog.h"
#include "viewer/plot_texture.h"
#include "viewer/settings.h"
#include "viewer/viewer_state.h"

namespace mocast::app {

class ViewerScript;

struct ViewerOptions {
  std::vector<std::string> files;  // clips and checkpoint folders
  std::string script;              // tests/gui/NAME.json
  std::string scriptReport;        // where the script's result JSON goes
  bool hidden = false;             // no visible window (tests)
  bool noSave = false;             // do not write settings back
  bool pick = true;                // a clip given alone gets the committed model that fits it
  bool blend = true;               // ... blended with the baselines (model/blended_predictor.h)
  motion::LoadOptions load;        // how clips are read (--units, --up, ...)
  motion::MappingOptions mapping;  // how BVH clips meet the models (--map, --no-bone-scale, ...)
  model::Precision precision = model::Precision::Auto;  // the GCNs' arithmetic (--precision)
};

class Viewer {
 public:
  Viewer();
  ~Viewer();
  int run(ViewerOptions options, ViewerSettings settings);

  // ---- actions (the command table, scripts and panels call these) ----
  void openPath(const std::string& path);  // a clip file or a checkpoint folder
  // Paths given together (the command line, a drop): a clip given with no model gets the
  // committed model that fits it best.
  void openPaths(const std::vector<std::string>& paths);
  void openDemo();
  void pickModelForClip();
  // Reads the open clip again in these units and up axis ("" = detected), keeping the
  // prediction start, and remembers the choice for that file.
  void setClipUnits(const std::string& units, const std::string& up);
  void addZeroVelocity();
  void removeTrack(size_t index);  // its forecasts stop first, the others' start again
  void togglePlay() { state_.playing = !state_.playing; }
  void stepHorizon(int delta);
  void stepStart(int delta);
  void goToStart(bool last);
  void setLayout(Layout layout);
  void toggleHeat() { settings_.heat = !settings_.heat; }
  void resetCamera();  // framed again, follow mode on
  void setCameraPreset(CameraPreset preset);
  void toggleOnion() { settings_.onion = !settings_.onion; }
  void toggleTrails();
  // The comparison list's next window with a larger (worse) or smaller (better) value.
  void stepComparison(bool worse);
  void jumpToComparisonRow(int row);  // as a click on the comparison list's row (0-based)
  void requestScreenshot(const std::string& path = "");
  void toggleHelp() { state_.helpShown = !state_.helpShown; }
  void openDialog() { state_.openDialogShown = true; }
  void openExportDialog() { state_.exportDialogShown = true; }
  void startExport();   // the Export dialog's form, on a worker thread
  void cancelExport();  // nothing is left at the output path
  void quit() { state_.quitRequested = true; }
  void changeSpeed(float factor);
  void message(const std::string& text);

  // ---- state the panels and commands read ----
  Session& session() { return session_; }
  const Session& session() const { return session_; }
  ViewerSettings& settings() { return settings_; }
  const ViewerSettings& settings() const { return settings_; }
  ViewerState& state() { return state_; }
  const ViewerState& state() const { return state_; }
  Layout layout() const { return settings_.layout; }
  int pendingModels() const;
  ViewSettings viewSettings() const;  // what the scene shows now, from the settings and layout
  ExportForm& exportForm() { return exportForm_; }
  const ExportWorker& exportWorker() const { return exportWorker_; }
  const ExportOutcome& lastExport() const { return lastExport_; }
  ForecastProgress forecastProgress() const { return {forecastDone_, forecastTotal_}; }
  const render::OrbitCamera& camera() const { return camera_; }
  PlotTexture& rollingPlot() { return rollingPlotTexture_; }  // the error-over-the-clip series
  const ClipCheck& clipCheck() const { return clipCheck_; }   // the models against the baselines
  bool clipCheckBusy() const { return clipCheckPending_ || clipCheck_.running(); }

 private:
  Status startUp();
  void startImGui();
  void runFrames();
  int shutDown();
  void frame(double dt);
  void handleShortcuts();
  void handleMouse(double dt);
  void drawPanels();
  void drawScene();
  void waitForEvents();
  float sceneAspect() const;  // of one viewport of the 3D area
  void matchFontFilter();
  void adoptLoadedModels();
  void restartForecasts();
  void checkClip();
  ForecastWorkers forecastWorkers() const;  // how restartForecasts spreads the models
  void stopForecasts();
  void loadCheckpointAsync(const std::string& path);
  void saveScreenshot();
  void pollExport();
  motion::LoadOptions loadOptionsFor(const std::string& path) const;

  std::unique_ptr<render::WindowContext> window_;
  std::unique_ptr<render::Renderer> renderer_;
  Session session_;
  ViewerSettings settings_;
  ViewerOptions options_;
  render::OrbitCamera camera_;
  bool cameraFramed_ = false;

  ViewerState state_;
  double playClock_ = 0.0;
  std::string pendingScreenshot_;
  bool screenshotRequested_ = false;
  PlotTexture rollingPlotTexture_;

  // Checkpoints loading in the background.
  struct Loaded {
    std::string path;
    std::unique_ptr<model::Predictor> predictor;
    std::string error;
    std::string picked;  // why the picker chose it ("" when the user named it)
  };
  Loaded loadNow(const std::string& path) const;  // on a loader thread
  mutable std::mutex loadMutex_;
  std::deque<Loaded> loaded_;
  std::atomic<int> loading_{0};
  std::vector<std::thread> loaders_;

  // Forecasts for every start, in the background.
  std::thread forecaster_;
  std::atomic<bool> cancelForecasts_{false};
  std::atomic<int> forecastDone_{0}, forecastTotal_{0};

  // The open clip scored against the baselines, in the background (checkClip), once the
  // forecasts are done: side by side, the two would hold the models' memory twice.
  ClipCheck clipCheck_;
  bool clipCheckPending_ = false;

  // The export behind the Export dialog.
  ExportForm exportForm_;
  ExportWorker exportWorker_;
  ExportOutcome lastExport_;
  // GIF/PNG export renders through OSMesa on the worker, reloading glad's global GL pointers;
  // that is safe only when the window's GL is Mesa too (both then dispatch through libglapi).
  bool windowGlIsMesa_ = false;

  std::unique_ptr<ViewerScript> script_;
  int frameIndex_ = 0;
  int settleFrames_ = 0;      // frames still to draw after the last input (waitForEvents)
  bool fontNearest_ = false;  // the font texture's filter (matchFontFilter)
};

}  // namespace mocast::app
