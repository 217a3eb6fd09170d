// What the renderer draws: figures (joint positions in mm, parents, colours, optional per-joint
// heat tints), a floor with contact shadows, a background and a camera. It knows nothing of
// clips, models or files: the app builds a Scene from its Session each frame.
#pragma once

#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "render/camera.h"

namespace mocast::render {

struct Figure {
  std::vector<glm::vec3> joints;            // world positions, mm, Y up
  std::vector<int> parents;                 // -1 for roots
  glm::vec4 color{0.6f, 0.6f, 0.6f, 1.0f};  // alpha < 1: see-through (onion-skin ghosts)
  std::vector<glm::vec4> jointColors;       // empty, or one per joint (heat colouring)
  // An outline at the silhouette in this colour where its alpha is above 0: heat colours tint the
  // body, the outline keeps the figure's legend colour (docs/viewer.md §1.3).
  glm::vec4 rimColor{0.0f};
  std::vector<bool> hidden;   // empty, or one per joint: skip this joint and its bone
  float boneRadius = 15.0f;   // mm
  float jointRadius = 22.0f;  // mm
  bool castShadow = true;
  bool drawJoints = true;  // false: bones only (ghosts, trails)
};

struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;  // pixels, origin at the bottom left (GL)
};

struct View {
  Viewport viewport;
  OrbitCamera camera;
  std::vector<Figure> figures;
};

struct Scene {
  std::vector<View> views;  // one for the overlay layout, one per model side by side
  glm::vec3 background{0.16f, 0.17f, 0.19f};
  bool showFloor = true;
  float floorY = 0.0f;  // mm
  glm::vec3 floorCenter{0.0f};
  float floorCell = 500.0f;  // checker size, mm
  glm::vec3 floorColorA{0.30f, 0.31f, 0.33f};
  glm::vec3 floorColorB{0.36f, 0.37f, 0.39f};
};

}  // namespace mocast::render
