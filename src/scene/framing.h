// Framing: the camera fitted to what a viewport shows over the whole window (the ground truth's
// observed and future frames and every visible forecast's horizon), with a margin, and the camera
// presets (front, side, top, three-quarter) relative to the way the figure faces. The viewer,
// `mocast render` and the exports all frame through here (docs/viewer.md §1.8).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "base/enum_names.h"
#include "render/camera.h"
#include "render/overlay.h"
#include "render/scene.h"
#include "session/session.h"

namespace mocast::app {

enum class CameraPreset { Front, Side, Top, ThreeQuarter };
inline constexpr EnumNames<CameraPreset, 4> kCameraPresetNames{
    {"front", "side", "top", "three-quarter"}};
static_assert(kCameraPresetNames.size() == std::size_t(CameraPreset::ThreeQuarter) + 1,
              "a name per CameraPreset");

// The share of a viewport's width and height left free on each side of the figures.
inline constexpr float kFrameMargin = 0.06f;
// How far a drawn joint reaches around its centre (mm), as framing counts it.
inline constexpr float kJointRadius = 40.0f;

// Every drawn joint of the window: the ground truth over the observed and predicted frames, and
// each visible track's forecast over its horizon (those computed so far).
std::vector<glm::vec3> windowPoints(Session& session);

// Fits the camera to `points` for the first viewport (viewWidth × height pixels, at the image's
// top-left corner) clear of the caption's band at the bottom, and of the legend in the top-left
// corner: always side by side, and in overlay when a fitted point would lie under it.
void fitClearOfOverlays(const std::vector<glm::vec3>& points, const render::Legend& legend,
                        bool sideBySide, int viewWidth, int height, render::OrbitCamera& camera);

// Fits the camera (keeping its yaw and pitch) to windowPoints for a viewport of this aspect.
void frameCamera(Session& session, render::OrbitCamera& camera, float aspect = 4.0f / 3.0f);

// The yaw (degrees) that looks at the figure's front at the prediction start: from its hips, or
// 0 when the skeleton has none that were found.
float frontYaw(const Session& session);

// The least share of its viewport's width or height that lies between any drawn joint of a view
// and the viewport's edge, over every view (negative: a joint outside). Tests check framing by it.
float sceneMargin(const render::Scene& scene);

// Turns the camera to a preset; the caller frames it again.
void applyCameraPreset(const Session& session, CameraPreset preset, render::OrbitCamera& camera);

}  // namespace mocast::app
