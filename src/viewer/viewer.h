// `mocast view`: the 3D comparison GUI. One Viewer owns the window, the Session, the view state
// and three helper threads: one loads checkpoints (LibTorch starts up while the first frames are
// already on screen), one fills the forecast cache for every start frame, one runs an export on
// a snapshot of the session.
//
// Files: viewer.cpp (loop, input, threads), viewer_panels.cpp (ImGui panels and plots),
// viewer_export.cpp (the Export dialog),
// viewer_commands.cpp (the command table behind menus, shortcuts and the help overlay),
// viewer_script.cpp (scripted input for tests).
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
#include "viewer/plot_texture.h"
#include "scene/scene_builder.h"
#include "session/session.h"
#include "viewer/export_dialog.h"
#include "viewer/settings.h"
#include "render/renderer.h"
#include "render/window_context.h"

namespace mocast::app {

class ViewerScript;

struct ViewerOptions {
  std::vector<std::string> files;  // clips and checkpoint folders
  std::string script;              // tests/gui/NAME.json
  std::string scriptReport;        // where the script's result JSON goes
  bool hidden = false;             // no visible window (tests)
  bool noSave = false;             // do not write settings back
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
  void openDemo();
  // Reads the open clip again in these units and up axis ("" = detected), keeping the
  // prediction start, and remembers the choice for that file.
  void setClipUnits(const std::string& units, const std::string& up);
  void addZeroVelocity();
  void togglePlay() { playing_ = !playing_; }
  void stepHorizon(int delta);
  void stepStart(int delta);
  void goToStart(bool last);
  void setLayout(Layout layout);
  void toggleHeat() { settings_.heat = !settings_.heat; }
  void resetCamera();
  void requestScreenshot(const std::string& path = "");
  void toggleHelp() { showHelp_ = !showHelp_; }
  void openDialog() { showOpenDialog_ = true; }
  void openExportDialog() { showExportDialog_ = true; }
  void startExport();   // the Export dialog's form, on a worker thread
  void cancelExport();  // nothing is left at the output path
  void quit() { quit_ = true; }
  void changeSpeed(float factor);
  void message(const std::string& text);

  // ---- state the panels and commands read ----
  Session& session() { return session_; }
  const Session& session() const { return session_; }
  ViewerSettings& settings() { return settings_; }
  const ViewerSettings& settings() const { return settings_; }
  bool playing() const { return playing_; }
  bool helpShown() const { return showHelp_; }
  Layout layout() const {
    return settings_.layout == "side-by-side" ? Layout::SideBySide : Layout::Overlay;
  }
  int pendingModels() const;
  ExportForm& exportForm() { return exportForm_; }
  const ExportRunner& exporter() const { return exporter_; }
  const ExportOutcome& lastExport() const { return lastExport_; }
  bool& exportDialogShown() { return showExportDialog_; }

 private:
  friend struct ViewerPanels;
  friend class ViewerScript;

  void frame(double dt);
  void handleShortcuts();
  void handleMouse(double dt);
  void drawPanels();
  void drawScene();
  void waitForEvents();
  void matchFontFilter();
  void adoptLoadedModels();
  void restartForecasts();
  ForecastWorkers forecastWorkers() const;  // how restartForecasts spreads the models
  void stopForecasts();
  void loadCheckpointAsync(const std::string& path);
  void saveScreenshot();
  void pollExport();
  ViewSettings viewSettings() const;
  motion::LoadOptions loadOptionsFor(const std::string& path) const;

  std::unique_ptr<render::WindowContext> window_;
  std::unique_ptr<render::Renderer> renderer_;
  Session session_;
  ViewerSettings settings_;
  ViewerOptions options_;
  render::OrbitCamera camera_;
  bool cameraFramed_ = false;

  bool playing_ = false;
  double playClock_ = 0.0;
  bool showHelp_ = false;
  bool showOpenDialog_ = false;
  bool quit_ = false;
  std::string openBuffer_;
  std::string pendingScreenshot_;
  bool screenshotRequested_ = false;
  std::vector<std::string> messages_;
  std::string status_;
  PlotTexture rollingPlotTexture_;  // the error-over-the-clip plot's series
  int sceneX_ = 0, sceneY_ = 0, sceneW_ = 1,
      sceneH_ = 1;  // 3D area in framebuffer pixels (GL origin)

  // Checkpoints loading in the background.
  struct Loaded {
    std::string path;
    std::unique_ptr<model::Predictor> predictor;
    std::string error;
  };
  mutable std::mutex loadMutex_;
  std::deque<Loaded> loaded_;
  std::atomic<int> loading_{0};
  std::vector<std::thread> loaders_;

  // Forecasts for every start, in the background.
  std::thread forecaster_;
  std::atomic<bool> cancelForecasts_{false};
  std::atomic<int> forecastDone_{0}, forecastTotal_{0};

  // The export behind the Export dialog.
  ExportForm exportForm_;
  ExportRunner exporter_;
  ExportOutcome lastExport_;
  bool showExportDialog_ = false;
  // GIF/PNG export renders through OSMesa on the worker, reloading glad's global GL pointers;
  // that is safe only when the window's GL is Mesa too (both then dispatch through libglapi).
  bool windowGlIsMesa_ = false;

  std::unique_ptr<ViewerScript> script_;
  int frameIndex_ = 0;
  int settleFrames_ = 0;
  bool fontNearest_ = false;  // the font texture's filter (matchFontFilter)  // frames still to
                              // draw after the last input (waitForEvents)
};

}  // namespace mocast::app
