// What the viewer shows besides the session and its settings: plain data that the panels, the
// command table and the script read and change through Viewer::state(), so that none of them
// reaches into the Viewer itself.
#pragma once

#include <string>
#include <vector>

namespace mocast::app {

// The 3D area of the window, in framebuffer pixels with GL's origin (bottom left).
struct SceneArea {
  int x = 0, y = 0, width = 1, height = 1;
};

struct ViewerState {
  bool playing = false;
  bool helpShown = false;
  bool openDialogShown = false;
  bool exportDialogShown = false;
  bool quitRequested = false;
  std::string openPathText;           // the Open dialog's path field
  std::vector<std::string> messages;  // problems, listed until the user clears them
  std::string status;                 // one line at the right end of the menu bar
  std::string picked;  // which model was picked for the clip, and why (no model was named)
  SceneArea scene;
  // The two tracks compared (the comparison list, the per-joint difference column); -1: none, so
  // the list ranks windows by compareA's error alone.
  int compareA = 0, compareB = 1;
  // The per-joint table's sort column when sorting is on (settings.sortJointBars): 0..n-1 a
  // visible track's error, n the difference compareA − compareB.
  int jointSortColumn = 0;
  // The last frame's least free share of a viewport around its drawn joints (scene/framing.h).
  float frameMargin = 0.0f;
};

// How far the background forecasts of every start have come.
struct ForecastProgress {
  int done = 0, total = 0;
  bool finished() const { return done >= total; }
};

}  // namespace mocast::app
