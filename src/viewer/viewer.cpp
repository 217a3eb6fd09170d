// The viewer's loop, input and background threads (see viewer.h).
//
// [SECTION] start and stop
// [SECTION] opening things
// [SECTION] the frame
// [SECTION] input
// [SECTION] background work
#include "viewer/viewer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "render/gl.h"  // before GLFW: glad's GL declarations first

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "base/heap_policy.h"
#include "model/averaged_predictor.h"
#include "render/gl_check.h"
#include "render/image.h"
#include "render/overlay.h"
#include "render/ui_gate.h"
#include "scene/palette.h"
#include "session/demo.h"
#include "session/model_picker.h"
#include "session/model_plugin.h"
#include "session/predictors.h"
#include "viewer/commands.h"
#include "viewer/comparison.h"
#include "viewer/flat_fills.h"
#include "viewer/script.h"

namespace mocast::app {

namespace fs = std::filesystem;

// [SECTION] start and stop -----------------------------------------------------------------------

Viewer::Viewer() = default;

Viewer::~Viewer() {
  exportWorker_.stop();
  stopForecasts();
  for (std::thread& t : loaders_)
    if (t.joinable()) t.join();
}

int Viewer::run(ViewerOptions options, ViewerSettings settings) {
  // The models free megabyte tensors between thousands of small, long-lived forecasts.
  setHeapUse(HeapUse::Interactive);
  options_ = std::move(options);
  settings_ = std::move(settings);
  if (Status s = startUp(); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.error().format().c_str());
    return 2;
  }
  if (options_.files.empty() && !script_) openDemo();
  openPaths(options_.files);
  runFrames();
  return shutDown();
}

// A script with a malformed step is refused before a window opens; then the window, the
// renderer and ImGui.
Status Viewer::startUp() {
  if (!options_.script.empty()) {
    MOCAST_ASSIGN_OR_RETURN(auto script, ViewerScript::load(options_.script));
    script_ = std::move(script);
  }
  MOCAST_ASSIGN_OR_RETURN(
      auto window, render::WindowContext::create(settings_.windowWidth, settings_.windowHeight,
                                                 "mocast", !options_.hidden));
  window_ = std::move(window);
  renderer_ = std::make_unique<render::Renderer>();
  MOCAST_TRY(renderer_->init());
  const char* glVersion = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  windowGlIsMesa_ = glVersion && std::strstr(glVersion, "Mesa");
  startImGui();
  return okStatus();
}

void Viewer::startImGui() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // mocast keeps its own settings (viewer/settings.h)
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  // Anti-aliased lines from geometry, not from the font texture: it may be sampled NEAREST.
  ImGui::GetStyle().AntiAliasedLinesUseTex = false;
  ImGui::GetStyle().ScaleAllSizes(settings_.uiScale);
  io.FontGlobalScale = settings_.uiScale;
  ImGui_ImplGlfw_InitForOpenGL(window_->window(), true);
  ImGui_ImplOpenGL3_Init("#version 330");
  glfwSetWindowUserPointer(window_->window(), this);
  glfwSetDropCallback(window_->window(), [](GLFWwindow* w, int count, const char** paths) {
    auto* viewer = static_cast<Viewer*>(glfwGetWindowUserPointer(w));
    viewer->openPaths(std::vector<std::string>(paths, paths + count));
  });
}

void Viewer::runFrames() {
  auto last = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(window_->window()) && !state_.quitRequested) {
    // A whole frame (events reach ImGui here too) under the UI gate: an export's worker draws its
    // legend with ImGui and loads GL between our frames, never during one.
    std::lock_guard<render::UiGate> gate(render::uiGate());
    waitForEvents();
    auto now = std::chrono::steady_clock::now();
    double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    frame(std::min(dt, 0.25));
    if (script_ && script_->finished()) break;
  }
}

// Stops the workers, reports the script, keeps the window's size in the settings; gives the exit
// status (a script's report can fail it).
int Viewer::shutDown() {
  exportWorker_.stop();  // outside the gate: the worker may be waiting for it
  pollExport();
  int status = 0;
  if (script_) status = script_->report(*this, options_.scriptReport);
  stopForecasts();
  int w = 0, h = 0;
  glfwGetWindowSize(window_->window(), &w, &h);
  if (w > 0 && h > 0 && !options_.hidden) settings_.windowWidth = w, settings_.windowHeight = h;
  if (!options_.noSave) settings_.save();
  rollingPlotTexture_.release();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return status;
}

// [SECTION] opening things -----------------------------------------------------------------------

void Viewer::message(const std::string& text) {
  state_.messages.push_back(text);
  std::fprintf(stderr, "%s\n", text.c_str());
}

namespace {

bool isOneCheckpointFolder(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) &&
         (fs::exists(fs::path(path) / "meta.json", ec) || fs::exists(path + ".previous", ec));
}

// A checkpoint folder, or the picker's average of several ("A + B", docs/viewer.md §3.9).
bool isCheckpointFolder(const std::string& path) {
  for (const std::string& part : model::averagedParts(path))
    if (!isOneCheckpointFolder(part)) return false;
  return true;
}

}  // namespace

void Viewer::openPaths(const std::vector<std::string>& paths) {
  bool modelNamed = false;
  for (const std::string& p : paths) {
    openPath(p);
    modelNamed |= p == kZeroVelocity || isCheckpointFolder(p);
  }
  if (options_.pick && !paths.empty() && !modelNamed && session_.hasClip() &&
      session_.tracks().empty() && loading_ == 0)
    pickModelForClip();
}

// The committed model that forecast the clip's first half best, and why (docs/viewer.md §3.7),
// chosen and loaded on a loader thread: scoring the candidates takes a while on a long clip.
void Viewer::pickModelForClip() {
  ClipBenchmarkOptions o;
  o.load = loadOptionsFor(session_.clip().path);
  o.mapping = options_.mapping;
  o.precision = options_.precision;
  o.blend = options_.blend;
  const std::string clip = session_.clip().path;
  state_.status = "picking a model for " + clip;
  ++loading_;
  loaders_.emplace_back([this, clip, o] {
    Loaded l;
    auto choice = pickModel(clip, committedCheckpoints(), -1, o);
    if (choice) {
      l = loadNow(choice->checkpoint);
      if (l.predictor && choice->blend)
        l.predictor = model::makeBlended(std::move(l.predictor), *choice->blend);
      l.picked = "picked " + choice->name + ": " + choice->why;
    } else {
      l.error = choice.error().format();
    }
    std::lock_guard<std::mutex> lock(loadMutex_);
    loaded_.push_back(std::move(l));
  });
}

void Viewer::openPath(const std::string& path) {
  if (path == kZeroVelocity) return addZeroVelocity();
  if (isCheckpointFolder(path)) {
    state_.picked.clear();  // the user chose
    settings_.addRecent(path);
    return loadCheckpointAsync(path);
  }
  stopForecasts();
  Status s = session_.openClip(path, loadOptionsFor(path), options_.mapping);
  if (!s.ok()) {
    message(s.error().format());
    restartForecasts();
    return;
  }
  settings_.addRecent(path);
  cameraFramed_ = false;
  session_.setPredictionStart(std::max(session_.inputN(), session_.frameCount() / 3));
  state_.status = "opened " + path;
  restartForecasts();
}

// The command line's --units and --up win over what was remembered for the file.
motion::LoadOptions Viewer::loadOptionsFor(const std::string& path) const {
  motion::LoadOptions o = options_.load;
  if (const ClipOverride* kept = settings_.clipOverride(path)) {
    if (!o.units) o.units = motion::parseUnits(kept->units);
    if (!o.up) o.up = motion::parseUpAxis(kept->up);
  }
  return o;
}

void Viewer::setClipUnits(const std::string& units, const std::string& up) {
  if (!session_.hasClip()) return message("open a clip before choosing its units");
  if ((!units.empty() && !motion::parseUnits(units)) || (!up.empty() && !motion::parseUpAxis(up)))
    return message("unknown units '" + units + "' or up axis '" + up +
                   "'\nhint: units are mm, cm, m, in, ft or cmu; the up axis is y or z");
  const std::string path = session_.clip().path;
  // A choice made in the window replaces the command line's for the rest of the run.
  options_.load.units.reset();
  options_.load.up.reset();
  settings_.setClipOverride(path, {units, up});
  const int start = session_.predictionStart(), horizon = session_.horizon();
  stopForecasts();
  if (Status s = session_.openClip(path, loadOptionsFor(path), options_.mapping); !s.ok()) {
    message(s.error().format());
  } else {
    session_.setPredictionStart(start);
    session_.setHorizon(horizon);
    cameraFramed_ = false;  // the figure changed size
    state_.status = "units " + std::string(motion::unitsName(session_.clip().units.units)) +
                    ", up axis " + std::string(motion::upAxisName(session_.clip().up));
  }
  restartForecasts();
}

void Viewer::openDemo() {
  auto demo = prepareDemo();
  if (!demo) {
    message(demo.error().format());
    return;
  }
  openPath(demo->clip);
  for (const std::string& c : demo->checkpoints) openPath(c);
  if (demo->checkpoints.empty()) {
    message("demo: no checkpoints found under assets/checkpoints; showing zero-velocity only");
    addZeroVelocity();
  }
}

void Viewer::removeTrack(size_t index) {
  stopForecasts();
  session_.removeTrack(index);
  restartForecasts();
}

void Viewer::addZeroVelocity() {
  if (!session_.hasClip()) return message("open a clip before adding a model");
  for (const Track& t : session_.tracks())
    if (t.source == kZeroVelocity) return;
  const model::Dataset hint = datasetHint(session_.clip().format);
  const model::Predictor* like =
      session_.tracks().empty() ? nullptr : session_.tracks().front().predictor.get();
  auto p = openPredictor(kZeroVelocity, hint, like);
  if (!p) return message(p.error().format());
  stopForecasts();
  if (Status s = session_.addTrack(std::move(*p), kZeroVelocity); !s.ok())
    message(s.error().format());
  else
    session_.tracks().back().color = palette().zeroVelocity;
  restartForecasts();
}

Viewer::Loaded Viewer::loadNow(const std::string& path) const {
  Loaded l;
  l.path = path;
  // A checkpoint folder, or the picker's average of two (docs/viewer.md §3.9); the dataset hint
  // only matters for the baselines, which are not loaded here.
  auto p = openPredictor(path, model::Dataset::Cmu, nullptr, options_.precision);
  if (p)
    l.predictor = std::move(*p);
  else
    l.error = p.error().format();
  // Reading a checkpoint goes through megabytes of temporaries in this thread's own malloc arena,
  // which glibc keeps resident after the thread ends unless asked.
  returnFreedMemory();
  return l;
}

void Viewer::loadCheckpointAsync(const std::string& path) {
  ++loading_;
  loaders_.emplace_back([this, path] {
    Loaded l = loadNow(path);
    std::lock_guard<std::mutex> lock(loadMutex_);
    loaded_.push_back(std::move(l));
  });
}

int Viewer::pendingModels() const {
  return loading_;
}

void Viewer::adoptLoadedModels() {
  std::deque<Loaded> ready;
  {
    std::lock_guard<std::mutex> lock(loadMutex_);
    ready.swap(loaded_);
  }
  if (ready.empty()) return;
  stopForecasts();
  for (Loaded& l : ready) {
    --loading_;
    if (!l.predictor) {
      message(l.error);
      continue;
    }
    std::string name = l.predictor->info().name;
    if (Status s = session_.addTrack(std::move(l.predictor), l.path); !s.ok()) {
      message(s.error().format());
      continue;
    }
    if (!l.picked.empty()) {
      state_.picked = l.picked;
      std::fprintf(stderr, "%s\n", l.picked.c_str());
    }
    session_.tracks().back().color = newTrackColor(session_);
    state_.status = "loaded " + name;
  }
  restartForecasts();
}

// [SECTION] the frame ----------------------------------------------------------------------------

// Text drawn 1:1 (ui_scale 1 on a 1:1 framebuffer) needs no filtering, and llvmpipe samples
// NEAREST far faster than LINEAR: the interface is one textured, blended quad after another.
void Viewer::matchFontFilter() {
  const ImGuiIO& io = ImGui::GetIO();
  const bool oneToOne = settings_.uiScale == 1.0f && io.DisplayFramebufferScale.x == 1.0f &&
                        io.DisplayFramebufferScale.y == 1.0f;
  if (oneToOne == fontNearest_ || !io.Fonts->TexID) return;
  fontNearest_ = oneToOne;
  const GLint filter = oneToOne ? GL_NEAREST : GL_LINEAR;
  glBindTexture(GL_TEXTURE_2D, GLuint(reinterpret_cast<intptr_t>(io.Fonts->TexID)));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glBindTexture(GL_TEXTURE_2D, 0);
}

// Draws a frame only when something may have changed: when the next frame of a playing clip is
// due, while loading, exporting or running a script, on input (and a few frames after it, for
// ImGui to settle), and 20 times a second while forecasts fill in. Otherwise it sleeps until an
// event: an idle viewer costs no CPU and leaves both cores to the forecasts (under Xvfb nothing
// else limits the frame rate). A script that waits for models, forecasts or an export draws as
// a person's viewer would meanwhile. No export runs while it sleeps, so holding the UI gate
// meanwhile blocks nobody.
void Viewer::waitForEvents() {
  const bool scripted = script_ && !script_->waiting();
  const bool busy = scripted || pendingModels() > 0 || lastExport_.state == ExportState::Running;
  if (busy || settleFrames_ > 0) {
    if (!busy) --settleFrames_;
    glfwPollEvents();
    return;
  }
  double timeout = forecastDone_ < forecastTotal_ ? 0.05 : 0.5;
  if (state_.playing && session_.hasClip() && settings_.speed > 0) {
    // Playback moves in whole clip frames: between them a new frame would show the same picture.
    const double untilNextFrame =
        (session_.realFrameMs() / 1000.0 - playClock_) / double(settings_.speed);
    timeout = std::clamp(untilNextFrame, 0.0, timeout);
  }
  const auto before = std::chrono::steady_clock::now();
  glfwWaitEventsTimeout(timeout);
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
  if (waited < 0.9 * timeout - 0.002) settleFrames_ = 3;  // woken by an event, not the timeout
}

ViewSettings Viewer::viewSettings() const {
  ViewSettings v;
  v.layout = layout();
  v.heat = settings_.heat;
  v.showGroundTruth = settings_.showGroundTruth;
  v.showFloor = settings_.showFloor;
  v.onion = settings_.onion;
  v.trails = settings_.onion && settings_.onionTrails;
  v.camera = camera_;
  v.camera.followRoot = settings_.followRoot;
  return v;
}

void Viewer::frame(double dt) {
  ++frameIndex_;
  adoptLoadedModels();
  if (clipCheckPending_ && forecastProgress().finished()) {
    clipCheckPending_ = false;
    checkClip();
  }
  pollExport();
  if (script_) script_->step(*this);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  matchFontFilter();
  if (script_) script_->injectInput(*this);
  ImGui::NewFrame();
  handleShortcuts();
  handleMouse(dt);
  if (state_.playing && session_.hasClip()) {
    playClock_ += dt * settings_.speed;
    double frameSeconds = session_.realFrameMs() / 1000.0;
    while (playClock_ >= frameSeconds) {
      playClock_ -= frameSeconds;
      if (session_.horizon() < session_.outputN()) {
        session_.setHorizon(session_.horizon() + 1);
      } else if (settings_.advance && session_.windowStart() < session_.lastStart()) {
        session_.setWindowStart(session_.windowStart() + session_.outputN());
        session_.setHorizon(1);
      } else if (settings_.loop) {
        session_.setHorizon(1);
      } else {
        state_.playing = false;
      }
    }
  }
  drawPanels();
  if (session_.hasClip() && !cameraFramed_) {  // after the panels: the 3D area's aspect is known
    frameCamera(session_, camera_, sceneAspect());
    camera_.fitScale = 1.0f;
    cameraFramed_ = true;
  }
  ImGui::Render();

  int fbw = 0, fbh = 0;
  window_->framebufferSize(fbw, fbh);
  if (fbw > 0 && fbh > 0) {
    drawScene();
    clearFlatFills(takeFlatFills(), ImGui::GetIO().DisplayFramebufferScale, fbh);
    glViewport(0, 0, fbw, fbh);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    render::checkGl("viewer frame");
    if (screenshotRequested_) saveScreenshot();
  }
  glfwSwapBuffers(window_->window());
}

void Viewer::drawScene() {
  int fbw = 0, fbh = 0;
  window_->framebufferSize(fbw, fbh);
  render::Scene scene = buildScene(session_, viewSettings(), session_.horizon(), state_.scene.width,
                                   state_.scene.height);
  // Follow mode fitted the camera to the window: keep the fit, so that a pan (which ends follow
  // mode) starts from the picture on screen.
  if (settings_.followRoot && !scene.views.empty()) {
    camera_.target = scene.views[0].camera.target;
    camera_.distance = scene.views[0].camera.distance;
  }
  if (script_) state_.frameMargin = sceneMargin(scene);  // checked by the GUI tests
  for (render::View& v : scene.views)
    v.viewport.x += state_.scene.x, v.viewport.y += state_.scene.y;
  renderer_->render(scene, 0, fbw, fbh);
}

void Viewer::requestScreenshot(const std::string& path) {
  pendingScreenshot_ = path;
  screenshotRequested_ = true;
}

void Viewer::saveScreenshot() {
  screenshotRequested_ = false;
  int fbw = 0, fbh = 0;
  window_->framebufferSize(fbw, fbh);
  render::Image img = renderer_->readPixels(0, fbw, fbh);  // the back buffer, before the swap
  std::string path = pendingScreenshot_;
  if (path.empty()) {
    char name[64];
    std::time_t t = std::time(nullptr);
    std::strftime(name, sizeof name, "mocast-%Y%m%d-%H%M%S.png", std::localtime(&t));
    path = name;
  }
  Status s = render::savePng(img, path);
  if (s.ok())
    state_.status = "screenshot: " + path;
  else
    message(s.error().format());
}

// [SECTION] input --------------------------------------------------------------------------------

void Viewer::handleShortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard) return;
  for (const ViewerCommand& c : viewerCommands()) {
    if (!c.shortcut.key || !ImGui::IsKeyPressed(c.shortcut.key)) continue;
    if (c.shortcut.shift != io.KeyShift || c.shortcut.ctrl != io.KeyCtrl) continue;
    c.run(*this);
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE))
    state_.helpShown = false, state_.openDialogShown = false;
}

void Viewer::handleMouse(double) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
  const float scale = io.DisplayFramebufferScale.y > 0 ? io.DisplayFramebufferScale.y : 1.0f;
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left))
    camera_.orbit(io.MouseDelta.x * 0.4f, io.MouseDelta.y * 0.4f);
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) ||
      ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
    camera_.pan(io.MouseDelta.x * scale, io.MouseDelta.y * scale, float(state_.scene.height));
    settings_.followRoot = false;
  }
  if (io.MouseWheel != 0.0f) camera_.zoom(io.MouseWheel);
}

void Viewer::stepHorizon(int delta) {
  session_.setHorizon(session_.horizon() + delta);
}
void Viewer::stepStart(int delta) {
  session_.setWindowStart(session_.windowStart() + delta);
}
void Viewer::goToStart(bool last) {
  session_.setWindowStart(last ? session_.lastStart() : 0);
}
void Viewer::setLayout(Layout l) {
  settings_.layout = l;
}
void Viewer::changeSpeed(float factor) {
  settings_.speed = std::clamp(settings_.speed * factor, 0.0625f, 8.0f);
}

float Viewer::sceneAspect() const {
  const int views =
      layout() == Layout::SideBySide ? std::max<int>(1, int(session_.tracks().size())) : 1;
  return float(state_.scene.width) / float(views) / float(std::max(state_.scene.height, 1));
}

void Viewer::resetCamera() {
  camera_.fitScale = 1.0f;
  frameCamera(session_, camera_, sceneAspect());
  settings_.followRoot = true;
}

void Viewer::setCameraPreset(CameraPreset preset) {
  applyCameraPreset(session_, preset, camera_);
  resetCamera();
  state_.status = "camera: " + std::string(kCameraPresetNames[preset]);
}

void Viewer::stepComparison(bool worse) {
  const int a = state_.compareA, b = state_.compareB;
  const std::vector<RankedWindow> ranked = rankWindows(session_, a, b);
  const int next =
      nextRankedWindow(ranked, windowValue(session_, a, b, session_.windowStart()), worse);
  if (next < 0) {
    state_.status = worse ? "no worse window" : "no better window";
    return;
  }
  session_.setWindowStart(next);
  state_.status = "window at prediction start " + std::to_string(session_.predictionStart());
}

void Viewer::jumpToComparisonRow(int row) {
  const std::vector<RankedWindow> ranked = rankWindows(session_, state_.compareA, state_.compareB);
  if (row < 0 || row >= int(ranked.size())) return;
  session_.setWindowStart(ranked[size_t(row)].start);
}

void Viewer::toggleTrails() {
  settings_.onionTrails = !settings_.onionTrails;
  if (settings_.onionTrails) settings_.onion = true;  // trails are drawn through the onion skin
}

// [SECTION] background work ----------------------------------------------------------------------

void Viewer::stopForecasts() {
  cancelForecasts_ = true;
  if (forecaster_.joinable()) forecaster_.join();
  cancelForecasts_ = false;
}

// Each GCN on a thread of its own with its share of the cores: side by side the models finish
// their rolling forecasts sooner than one after the other on all cores (bench model, the
// rolling_1500_both rows), and a busy GUI thread then slows one model down, not an OpenMP team
// that waits for its slowest thread.
ForecastWorkers Viewer::forecastWorkers() const {
  int models = 0;
  for (const Track& t : session_.tracks()) models += t.predictor->info().checkpoint.empty() ? 0 : 1;
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  model::ModelApi* api = loadedModelApi();
  ForecastWorkers workers;
  if (std::min(models, cores) < 2 || !api) return workers;  // one thread, all the cores
  workers.count = std::min(models, cores);
  workers.onStart = [api, share = cores / workers.count] { api->useThreadsOnThisThread(share); };
  return workers;
}

// The model panel's verdicts: the clip's checkpoints against both baselines, as `mocast eval
// --clips` scores them, in the background, with the viewer's own models at their precision
// (docs/viewer.md §3.7).
void Viewer::checkClip() {
  if (!session_.hasClip()) return clipCheck_.clear();
  std::vector<SharedModel> models;
  for (size_t t = 0; t < session_.tracks().size(); ++t)
    if (!session_.tracks()[t].predictor->info().checkpoint.empty())
      models.push_back(session_.share(t));
  ClipBenchmarkOptions o;
  o.mapping = options_.mapping;
  o.load = loadOptionsFor(session_.clip().path);
  clipCheck_.start(session_.clip().path, std::move(models), o);
}

void Viewer::restartForecasts() {
  stopForecasts();
  clipCheck_.clear();  // the verdicts of the old models go; new ones follow the forecasts
  clipCheckPending_ = true;
  if (!session_.hasClip() || session_.tracks().empty()) return;
  forecastDone_ = 0;
  forecastTotal_ = (session_.lastStart() + 1) * int(session_.tracks().size());
  forecaster_ = std::thread([this, workers = forecastWorkers()] {
    session_.computeAll(
        &cancelForecasts_,
        [this](int done, int total) {
          forecastDone_ = done;
          forecastTotal_ = total;
        },
        workers);
    forecastDone_ = forecastTotal_.load();
    // The batches' temporaries: LibTorch's cached blocks, then whatever glibc still holds.
    if (model::ModelApi* api = loadedModelApi()) api->releaseCachedMemory();
    returnFreedMemory();
  });
}

}  // namespace mocast::app
