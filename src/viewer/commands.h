// The viewer's command table: one entry per command with its menu, label, shortcut and help.
// It drives the menu bar, the keyboard shortcuts, the help overlay (H) and scripted tests, so a
// command added here shows up everywhere.
#pragma once

#include <string>
#include <vector>

namespace mocast::app {

class Viewer;

struct Shortcut {
  int key = 0;  // GLFW key code, 0 = none
  bool shift = false;
  bool ctrl = false;
  std::string text() const;  // "Shift+Right", "Space", ...
};

struct ViewerCommand {
  const char* id;    // stable name for scripts and settings, e.g. "toggle-heat"
  const char* menu;  // "File", "View", "Playback", "Help"
  const char* label;
  Shortcut shortcut;
  const char* help;
  void (*run)(Viewer&);
  bool (*checked)(const Viewer&) = nullptr;  // shows a tick in the menu when set
};

const std::vector<ViewerCommand>& viewerCommands();
const ViewerCommand* findViewerCommand(const std::string& id);

}  // namespace mocast::app
