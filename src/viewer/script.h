// Scripted input for the viewer (`mocast view --script tests/gui/NAME.json`): a list of steps run
// one per frame through the same paths as a user's input (commands, injected key presses and
// mouse drags, scrubbing), with screenshots. At the end it writes a JSON report (GL errors, final
// state, frame wall and CPU times) and the viewer exits with status 0 only if every step worked and
// no GL error occurred.
//
// Steps (their shapes are checked on load: script_steps.cpp): {"open": PATH},
// {"wait_models": true}, {"wait_forecasts": true}, {"wait_clip_check": true}, {"frames": N},
// {"command": ID}, {"key": "E", "shift": false, "ctrl": false}, {"drag": [DX, DY]},
// {"scroll": STEPS}, {"set_start": S}, {"set_horizon": H}, {"toggle_track": I},
// {"set_units": {"units": "mm", "up": "z"}} ("" = detected), {"screenshot": PATH},
// {"compare": [A, B]} (the compared tracks; B -1: A alone), {"compare_row": I} (as a click on the
// comparison list's row I, 0-based), {"sort_joints": COLUMN} (-1: skeleton order), {"expect":
// {"layout": ..., "heat": ..., "tracks": N, "horizon": H, "units": U, "up": A, "export":
// "none|running|done|cancelled|failed", "export_dialog": B, "onion": B, "trails": B, "follow": B,
// "framed": M (every joint of the last frame at least M of its viewport from the edge),
// "pitch_above": DEGREES, "compare_rank": R (the window is the list's row R, 1-based)}}. Exports:
// {"command": "export"} opens the dialog; {"export": {"format": "gif", "out": PATH, "size": "WxH",
// "fps": N, "range": "window|clip", "horizon": K, "tracks": [I...], "dither": B, "legend": B}}
// fills its form and presses Export; {"wait_export": true} waits for the end, {"wait_export":
// {"done": N}} for N frames; {"cancel_export": true} presses Cancel. The wait steps have time
// limits (models and exports 300 s, forecasts 900 s); running out is a failure.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/result.h"

namespace mocast::app {

class Viewer;

class ViewerScript {
 public:
  static Result<std::unique_ptr<ViewerScript>> load(const std::string& path);
  void step(Viewer& viewer);         // before the frame's ImGui NewFrame
  void injectInput(Viewer& viewer);  // after the backends' NewFrame, before ImGui::NewFrame
  // Whether a wait step (models, forecasts, an export) is holding the script.
  bool waiting() const { return waiting_; }
  bool finished() const { return next_ >= steps_.size() && waitFrames_ == 0 && releaseKey_ == 0; }
  int report(Viewer& viewer, const std::string& path);

 private:
  void recordFrameTimes();
  bool stillWaiting(bool done, int limitSeconds, const std::string& what, const std::string& where);
  bool waitStepHolds(Viewer& viewer, const nlohmann::json& step, const std::string& where);
  void runActions(Viewer& viewer, const nlohmann::json& step, const std::string& where);
  void checkExpectations(const Viewer& viewer, const nlohmann::json& expect,
                         const std::string& where);
  bool startInput(const nlohmann::json& step, const std::string& where);

  std::string path_;
  nlohmann::json steps_;
  size_t next_ = 0;
  int waitFrames_ = 0;
  std::chrono::steady_clock::time_point waitSince_;  // when the current wait step began
  bool waiting_ = false;
  std::vector<std::string> failures_;
  nlohmann::json exports_ = nlohmann::json::array();  // each export's outcome, as a wait saw it
  // input injected on the next frame
  int pressKey_ = 0, releaseKey_ = 0;
  bool shift_ = false, ctrl_ = false;
  float dragX_ = 0, dragY_ = 0;
  int dragFrames_ = 0;
  float scroll_ = 0;
  // Frame timing for scripts/bench render: step() runs once per frame, so the gaps between its
  // calls are whole frames (events, panels, scene, swap); the second call follows the first
  // frame's swap, stamped in Unix time so that a launcher can measure start-up to first frame.
  std::vector<double> stepTimes_;     // steady clock, seconds
  std::vector<double> stepCpuTimes_;  // the process's CPU time, seconds
  double firstFrameUnix_ = 0;
};

}  // namespace mocast::app
