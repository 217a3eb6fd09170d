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
};

// How far the background forecasts of every start have come.
struct ForecastProgress {
  int done = 0, total = 0;
  bool finished() const { return done >= total; }
};

}  // namespace mocast::app
