// Scene building (see scene_builder.h).
#include "scene/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "model/averaged_predictor.h"
#include "motion/metrics.h"
#include "scene/framing.h"
#include "scene/onion.h"
#include "scene/palette.h"

namespace mocast::app {

namespace {

render::Figure figureFrom(const Session& session, const float* frame, const glm::vec4& color) {
  render::Figure f;
  int joints = session.truth().joints;
  f.joints.resize(size_t(joints));
  for (int j = 0; j < joints; ++j)
    f.joints[size_t(j)] = glm::vec3(frame[3 * j], frame[3 * j + 1], frame[3 * j + 2]);
  f.parents = session.parents();
  f.hidden = session.hiddenJoints();
  f.color = color;
  return f;
}

// Joint colours by distance to the ground truth, the track's colour as the rim.
void tintByError(render::Figure& f, const Forecast& forecast, int step, const float* truthFrame,
                 const glm::vec4& rim) {
  const Palette& pal = palette();
  f.jointColors.resize(f.joints.size());
  for (size_t j = 0; j < f.joints.size(); ++j) {
    const float* p = forecast.predicted.at(step - 1, int(j));
    const float* q = truthFrame + 3 * j;
    float e = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                        (p[2] - q[2]) * (p[2] - q[2]));
    f.jointColors[j] = glm::vec4(pal.heat.at(e), 1.0f);
  }
  f.rimColor = rim;
}

// One scene, built in named steps: the visible models' figures and horizons, the ground truth,
// the camera, then one view (overlay) or one per model (side by side).
class SceneBuilder {
 public:
  SceneBuilder(Session& session, const ViewSettings& settings, int step, int width, int height)
      : session_(session), settings_(settings), width_(width), height_(height) {
    // Steps <= 0 are the observed frames of the window (0 the last one): the ground truth alone.
    step_ = std::clamp(step, 1 - session.inputN(), session.outputN());
    const int frame = std::min(session.predictionStart() + step_ - 1, session.frameCount() - 1);
    truthFrame_ = session.truth().frame(frame);
  }

  render::Scene build(render::Scene scene) {
    collectModels();
    collectTruth();
    placeCamera();
    scene.floorCenter = glm::vec3(camera_.target.x, 0.0f, camera_.target.z);
    if (overlay_) {
      render::View view{{0, 0, width_, height_}, camera_, {}};
      std::vector<size_t> all(models_.size());
      for (size_t m = 0; m < all.size(); ++m) all[m] = m;
      fill(view, all);
      scene.views.push_back(std::move(view));
      return scene;
    }
    for (int i = 0; i < views_; ++i) {
      int x0 = width_ * i / views_, x1 = width_ * (i + 1) / views_;
      render::View view{{x0, 0, x1 - x0, height_}, camera_, {}};
      fill(view, {size_t(i)});
      scene.views.push_back(std::move(view));
    }
    return scene;
  }

 private:
  // Each visible track's figure at this step (an empty one where it shows nothing, to keep its
  // viewport side by side) and its whole horizon for the onion skin.
  void collectModels() {
    for (size_t t = 0; t < session_.tracks().size(); ++t) {
      const Track& track = session_.tracks()[t];
      if (!track.visible) continue;
      auto forecast = session_.forecast(t, session_.windowStart());
      if (!forecast) continue;
      HorizonFrames h{{}, track.color, false};
      for (int k = 0; k < forecast->predicted.frames; ++k)
        h.steps.push_back(forecast->predicted.frame(k));
      horizons_.push_back(std::move(h));
      forecasts_.push_back(forecast);
      if (step_ <= 0 || step_ > forecast->predicted.frames) {
        models_.emplace_back();
        continue;
      }
      render::Figure f = figureFrom(session_, forecast->predicted.frame(step_ - 1), track.color);
      if (settings_.heat) tintByError(f, *forecast, step_, truthFrame_, track.color);
      models_.push_back(std::move(f));
    }
  }

  void collectTruth() {
    const Palette& pal = palette();
    truth_ = figureFrom(session_, truthFrame_, pal.groundTruth);
    truth_.boneRadius *= 0.8f;
    truth_.jointRadius *= 0.8f;
    truthHorizon_ = HorizonFrames{{}, pal.groundTruth, true};
    for (int k = 0; k < session_.outputN(); ++k)
      truthHorizon_.steps.push_back(session_.truth().frame(
          std::min(session_.predictionStart() + k, session_.frameCount() - 1)));
  }

  // Framing the figures clear of the overlays when following the root; narrow side-by-side
  // viewports step back, as they see less across.
  void placeCamera() {
    overlay_ = settings_.layout == Layout::Overlay || models_.size() <= 1;
    views_ = overlay_ ? 1 : int(models_.size());
    const float aspect = float(width_) / float(views_) / float(std::max(height_, 1));
    camera_ = settings_.camera;
    if (camera_.followRoot) {
      fitClearOfOverlays(windowPoints(session_), buildLegend(session_, settings_), !overlay_,
                         width_ / views_, height_, camera_);
      camera_.distance *= camera_.fitScale;
    } else if (!overlay_ && aspect < 1.0f) {
      camera_.distance /= std::max(aspect, 0.3f);
    }
  }

  void fill(render::View& view, const std::vector<size_t>& modelIndices) const {
    if (settings_.onion) {
      if (settings_.showGroundTruth)
        addOnionFigures(session_, truthHorizon_, step_, settings_.trails, view.figures);
      for (size_t m : modelIndices)
        addOnionFigures(session_, horizons_[m], step_, settings_.trails, view.figures);
    }
    if (settings_.showGroundTruth) view.figures.push_back(truth_);
    for (size_t m : modelIndices)
      if (!models_[m].joints.empty()) view.figures.push_back(models_[m]);
  }

  Session& session_;
  const ViewSettings& settings_;
  const int width_, height_;
  int step_ = 0;
  const float* truthFrame_ = nullptr;
  std::vector<std::shared_ptr<const Forecast>> forecasts_;  // keeps the horizons' frames alive
  std::vector<render::Figure> models_;
  std::vector<HorizonFrames> horizons_;
  render::Figure truth_;
  HorizonFrames truthHorizon_;
  render::OrbitCamera camera_;
  bool overlay_ = true;
  int views_ = 1;
};

}  // namespace

render::Scene buildScene(Session& session, const ViewSettings& settings, int step, int width,
                         int height) {
  const Palette& pal = palette();
  render::Scene scene;
  scene.background = pal.background;
  scene.showFloor = settings.showFloor;
  scene.floorY = session.floorHeight() - 20.0f;
  scene.floorColorA = pal.floorA;
  scene.floorColorB = pal.floorB;
  if (!session.hasClip()) {
    scene.views.push_back({{0, 0, width, height}, settings.camera, {}});
    return scene;
  }
  return SceneBuilder(session, settings, step, width, height).build(std::move(scene));
}

render::Legend buildLegend(const Session& session, const ViewSettings& settings) {
  const Palette& pal = palette();
  render::Legend legend;
  if (settings.showGroundTruth) legend.entries.push_back({"ground truth", pal.groundTruth});
  for (const Track& t : session.tracks())
    if (t.visible)  // an average's full name is in the panels (docs/viewer.md §3.9)
      legend.entries.push_back({model::shortAverageName(t.name), t.color});
  legend.showHeat = settings.heat;
  legend.heat = pal.heat;
  return legend;
}

std::string captionText(const Session& session, int step) {
  if (!session.hasClip()) return "no clip";
  std::string file = std::filesystem::path(session.clip().path).filename().string();
  char buf[256];
  double ms = step * session.labelledFrameMs();
  if (step <= 0) {  // an observed frame (exports of the whole window)
    std::snprintf(buf, sizeof buf, "%s  start %d  observed %.0f ms", file.c_str(),
                  session.predictionStart(), (step - 1) * session.labelledFrameMs());
    return buf;
  }
  if (std::fabs(session.realFrameMs() - session.labelledFrameMs()) > 0.5)
    std::snprintf(buf, sizeof buf, "%s  start %d  +%.0f ms (%d/%d; %.0f ms real)", file.c_str(),
                  session.predictionStart(), ms, step, session.outputN(),
                  step * session.realFrameMs());
  else
    std::snprintf(buf, sizeof buf, "%s  start %d  +%.0f ms (%d/%d)", file.c_str(),
                  session.predictionStart(), ms, step, session.outputN());
  return buf;
}

}  // namespace mocast::app
