// glTF 2.0 output (.gltf + .bin, or .glb) of exported frames, following docs/viewer.md §4.2: per
// sequence one joint-node tree, one skin and a rigidly skinned stick figure; one animation for them
// all; metres, +Y up, times in seconds; legend colours in materials; metadata in extras.
#pragma once

#include <string>
#include <vector>

#include "export/frames.h"

namespace mocast::app {

struct GltfMetadata {
  std::string source;         // the clip's path
  std::string animationName;  // e.g. "walking_1_start240"
  int windowStart = 0;        // first observed frame (session rate)
  int predictionStart = 0;
  int inputN = 0, outputN = 0;
  double sourceFps = 0;  // the clip's own rate
};

// Joint nodes are animated by rotation and translation: each joint's world rotation turns its
// bone (from its parent) from the first frame's direction to the frame's direction, and its local
// translation places it exactly at the exported position, so any loader's world positions are
// the exported positions whatever the bone lengths.
Status writeGltf(const ExportFrames& frames, const std::vector<std::string>& jointNames,
                 const std::vector<int>& parents, const GltfMetadata& meta, const std::string& path,
                 bool binary);

// "Left Arm.001" → "Left_Arm_001": what survives three.js's name sanitising unchanged.
std::string asciiNodeName(const std::string& raw);

}  // namespace mocast::app
