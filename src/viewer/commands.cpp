// The viewer's command table (see commands.h).
#include "viewer/commands.h"

#include "viewer/viewer.h"

#include "render/gl.h"

#include <GLFW/glfw3.h>

namespace mocast::app {

std::string Shortcut::text() const {
  if (!key) return "";
  std::string k;
  switch (key) {
    case GLFW_KEY_SPACE:
      k = "Space";
      break;
    case GLFW_KEY_LEFT:
      k = "Left";
      break;
    case GLFW_KEY_RIGHT:
      k = "Right";
      break;
    case GLFW_KEY_UP:
      k = "Up";
      break;
    case GLFW_KEY_DOWN:
      k = "Down";
      break;
    case GLFW_KEY_HOME:
      k = "Home";
      break;
    case GLFW_KEY_END:
      k = "End";
      break;
    case GLFW_KEY_COMMA:
      k = ",";
      break;
    case GLFW_KEY_PERIOD:
      k = ".";
      break;
    case GLFW_KEY_EQUAL:
      k = "+";
      break;
    case GLFW_KEY_MINUS:
      k = "-";
      break;
    case GLFW_KEY_ESCAPE:
      k = "Esc";
      break;
    default:
      k = std::string(1, char(key));
      break;
  }
  return std::string(ctrl ? "Ctrl+" : "") + (shift ? "Shift+" : "") + k;
}

const std::vector<ViewerCommand>& viewerCommands() {
  static const std::vector<ViewerCommand> commands = {
      {"open",
       "File",
       "Open...",
       {GLFW_KEY_O, false, true},
       "open a clip or a checkpoint folder by path (or drop files on the window)",
       [](Viewer& v) { v.openDialog(); }},
      {"open-demo",
       "File",
       "Open the demo",
       {},
       "a captured CMU jump (assets/clips) with the committed checkpoints",
       [](Viewer& v) { v.openDemo(); }},
      {"add-zero-velocity",
       "File",
       "Add zero-velocity baseline",
       {},
       "a model that repeats the last observed frame",
       [](Viewer& v) { v.addZeroVelocity(); }},
      {"export",
       "File",
       "Export...",
       {GLFW_KEY_E, false, true},
       "write the forecast as GIF, glTF/GLB, BVH or PNG frames, in the background",
       [](Viewer& v) { v.openExportDialog(); }},
      {"screenshot",
       "File",
       "Screenshot",
       {GLFW_KEY_P},
       "save the window as a PNG in the current folder",
       [](Viewer& v) { v.requestScreenshot(); }},
      {"quit",
       "File",
       "Quit",
       {GLFW_KEY_Q, false, true},
       "close mocast (settings are kept)",
       [](Viewer& v) { v.quit(); }},

      {"layout-overlay",
       "View",
       "Overlay",
       {GLFW_KEY_1},
       "every sequence in one view",
       [](Viewer& v) { v.setLayout(Layout::Overlay); },
       [](const Viewer& v) { return v.layout() == Layout::Overlay; }},
      {"layout-side-by-side",
       "View",
       "Side by side",
       {GLFW_KEY_2},
       "one view per model, each with the ground truth; cameras linked",
       [](Viewer& v) { v.setLayout(Layout::SideBySide); },
       [](const Viewer& v) { return v.layout() == Layout::SideBySide; }},
      {"toggle-heat",
       "View",
       "Error heat colours",
       {GLFW_KEY_E},
       "tint each joint by its distance to the ground truth",
       [](Viewer& v) { v.toggleHeat(); },
       [](const Viewer& v) { return v.settings().heat; }},
      {"toggle-ground-truth",
       "View",
       "Ground truth",
       {GLFW_KEY_G},
       "show or hide the ground truth",
       [](Viewer& v) { v.settings().showGroundTruth = !v.settings().showGroundTruth; },
       [](const Viewer& v) { return v.settings().showGroundTruth; }},
      {"toggle-floor",
       "View",
       "Floor",
       {GLFW_KEY_F, true},
       "show or hide the floor",
       [](Viewer& v) { v.settings().showFloor = !v.settings().showFloor; },
       [](const Viewer& v) { return v.settings().showFloor; }},
      {"toggle-follow",
       "View",
       "Follow",
       {GLFW_KEY_F},
       "keep the window's figures framed while they play",
       [](Viewer& v) { v.settings().followRoot = !v.settings().followRoot; },
       [](const Viewer& v) { return v.settings().followRoot; }},
      {"reset-camera",
       "View",
       "Reset camera",
       {GLFW_KEY_R},
       "frame the window again (every figure over the whole horizon) and follow it",
       [](Viewer& v) { v.resetCamera(); }},
      {"sort-bars",
       "View",
       "Sort joint errors",
       {GLFW_KEY_S},
       "sort the per-joint table by its picked column (click a column's header to pick it)",
       [](Viewer& v) { v.settings().sortJointBars = !v.settings().sortJointBars; },
       [](const Viewer& v) { return v.settings().sortJointBars; }},
      {"toggle-onion",
       "View",
       "Onion skin",
       {GLFW_KEY_O},
       "the whole horizon at once: fading ghosts of every forecast and of the ground truth",
       [](Viewer& v) { v.toggleOnion(); },
       [](const Viewer& v) { return v.settings().onion; }},
      {"toggle-trails",
       "View",
       "Onion skin trails",
       {GLFW_KEY_O, true},
       "with the onion skin: the paths of the head, wrists and ankles over the horizon",
       [](Viewer& v) { v.toggleTrails(); },
       [](const Viewer& v) { return v.settings().onion && v.settings().onionTrails; }},
      {"camera-front",
       "View",
       "Camera: front",
       {GLFW_KEY_3},
       "look at the figure's front, framed",
       [](Viewer& v) { v.setCameraPreset(CameraPreset::Front); }},
      {"camera-side",
       "View",
       "Camera: side",
       {GLFW_KEY_4},
       "look at the figure's left side, framed",
       [](Viewer& v) { v.setCameraPreset(CameraPreset::Side); }},
      {"camera-top",
       "View",
       "Camera: top",
       {GLFW_KEY_5},
       "look down on the figure, framed",
       [](Viewer& v) { v.setCameraPreset(CameraPreset::Top); }},
      {"camera-three-quarter",
       "View",
       "Camera: three-quarter",
       {GLFW_KEY_6},
       "from the front left and a little above, framed",
       [](Viewer& v) { v.setCameraPreset(CameraPreset::ThreeQuarter); }},

      {"play",
       "Playback",
       "Play / pause",
       {GLFW_KEY_SPACE},
       "play the forecast horizon",
       [](Viewer& v) { v.togglePlay(); },
       [](const Viewer& v) { return v.state().playing; }},
      {"toggle-loop",
       "Playback",
       "Loop",
       {GLFW_KEY_L},
       "loop the horizon while playing",
       [](Viewer& v) { v.settings().loop = !v.settings().loop; },
       [](const Viewer& v) { return v.settings().loop; }},
      {"toggle-advance",
       "Playback",
       "Advance the start",
       {GLFW_KEY_A},
       "after the horizon, move the start on (rolling forecast)",
       [](Viewer& v) { v.settings().advance = !v.settings().advance; },
       [](const Viewer& v) { return v.settings().advance; }},
      {"horizon-back",
       "Playback",
       "Horizon step back",
       {GLFW_KEY_COMMA},
       "one predicted frame earlier",
       [](Viewer& v) { v.stepHorizon(-1); }},
      {"horizon-forward",
       "Playback",
       "Horizon step forward",
       {GLFW_KEY_PERIOD},
       "one predicted frame later",
       [](Viewer& v) { v.stepHorizon(1); }},
      {"start-back",
       "Playback",
       "Start back",
       {GLFW_KEY_LEFT},
       "move the prediction start one frame earlier",
       [](Viewer& v) { v.stepStart(-1); }},
      {"start-forward",
       "Playback",
       "Start forward",
       {GLFW_KEY_RIGHT},
       "move the prediction start one frame later",
       [](Viewer& v) { v.stepStart(1); }},
      {"start-back-10",
       "Playback",
       "Start back 10",
       {GLFW_KEY_LEFT, true},
       "ten frames earlier",
       [](Viewer& v) { v.stepStart(-10); }},
      {"start-forward-10",
       "Playback",
       "Start forward 10",
       {GLFW_KEY_RIGHT, true},
       "ten frames later",
       [](Viewer& v) { v.stepStart(10); }},
      {"first",
       "Playback",
       "First start",
       {GLFW_KEY_HOME},
       "the first window of the clip",
       [](Viewer& v) { v.goToStart(false); }},
      {"last",
       "Playback",
       "Last start",
       {GLFW_KEY_END},
       "the last window of the clip",
       [](Viewer& v) { v.goToStart(true); }},
      {"next-worse",
       "Playback",
       "Next worse window",
       {GLFW_KEY_N},
       "the comparison list's next window with a larger error (or difference)",
       [](Viewer& v) { v.stepComparison(true); }},
      {"next-better",
       "Playback",
       "Next better window",
       {GLFW_KEY_N, true},
       "the comparison list's next window with a smaller error (or difference)",
       [](Viewer& v) { v.stepComparison(false); }},
      {"faster",
       "Playback",
       "Faster",
       {GLFW_KEY_EQUAL},
       "double the playback speed",
       [](Viewer& v) { v.changeSpeed(2.0f); }},
      {"slower",
       "Playback",
       "Slower",
       {GLFW_KEY_MINUS},
       "halve the playback speed",
       [](Viewer& v) { v.changeSpeed(0.5f); }},

      {"help",
       "Help",
       "Shortcuts",
       {GLFW_KEY_H},
       "show or hide this overlay",
       [](Viewer& v) { v.toggleHelp(); },
       [](const Viewer& v) { return v.state().helpShown; }},
  };
  return commands;
}

const ViewerCommand* findViewerCommand(const std::string& id) {
  for (const ViewerCommand& c : viewerCommands())
    if (id == c.id) return &c;
  return nullptr;
}

}  // namespace mocast::app
