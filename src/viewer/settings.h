// The viewer's settings, each defined once with its type, default, config key, command-line flag
// and help. They persist between runs in $XDG_CONFIG_HOME/mocast/viewer.json (or
// $MOCAST_CONFIG_DIR/viewer.json), and every one can be set with --flag=value.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "model/precision.h"
#include "scene/scene_builder.h"

namespace mocast::app {

//        type         member          config key         CLI flag            default     help
#define MOCAST_VIEWER_SETTINGS(X)                                                             \
  X(int, windowWidth, "window_width", "--window-width", 1400, "window width in pixels")       \
  X(int, windowHeight, "window_height", "--window-height", 860, "window height in pixels")    \
  X(Layout, layout, "layout", "--layout", Layout::Overlay, "overlay or side-by-side")         \
  X(bool, heat, "heat", "--heat", false, "tint joints by their error")                        \
  X(bool, showGroundTruth, "show_ground_truth", "--show-ground-truth", true,                  \
    "draw the ground truth")                                                                  \
  X(bool, showFloor, "show_floor", "--show-floor", true, "draw the floor")                    \
  X(bool, followRoot, "follow_root", "--follow-root", true, "camera follows the root")        \
  X(float, speed, "speed", "--speed", 1.0f, "playback speed factor")                          \
  X(bool, loop, "loop", "--loop", true, "loop the horizon while playing")                     \
  X(bool, advance, "advance", "--advance", false, "after the horizon, move the start on")     \
  X(bool, sortJointBars, "sort_joint_bars", "--sort-joint-bars", false,                       \
    "sort the per-joint errors (by the column last picked)")                                  \
  X(bool, onion, "onion", "--onion", false, "onion skin: the whole horizon as fading ghosts") \
  X(bool, onionTrails, "onion_trails", "--onion-trails", false,                               \
    "with the onion skin: head, wrist and ankle trails")                                      \
  X(float, uiScale, "ui_scale", "--ui-scale", 1.0f, "scale of the interface")                 \
  X(std::string, precision, "precision", "--precision", "auto", model::kPrecisionHelp)

// Units and up axis picked for one clip file, remembered for the next time it opens (docs/viewer.md
// §2.15). An empty field keeps the detected value.
struct ClipOverride {
  std::string units;  // "mm", "cm", "m", "in", "ft", "cmu" or ""
  std::string up;     // "y", "z" or ""
};

struct ViewerSettings {
#define MOCAST_DECLARE(type, name, key, flag, def, help) type name = def;
  MOCAST_VIEWER_SETTINGS(MOCAST_DECLARE)
#undef MOCAST_DECLARE
  std::vector<std::string> recentFiles;               // most recent first
  std::map<std::string, ClipOverride> clipOverrides;  // by absolute path

  void addFlags(CLI::App* cmd);
  void load();        // from the config file, silently keeping defaults for what is absent
  bool save() const;  // atomically
  void addRecent(const std::string& path);
  const ClipOverride* clipOverride(const std::string& path) const;       // nullptr: none kept
  void setClipOverride(const std::string& path, const ClipOverride& o);  // empty o forgets it
  static std::string configPath();
};

}  // namespace mocast::app
