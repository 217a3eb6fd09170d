// Scene building (see scene_builder.h).
#include "scene/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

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
  // Steps <= 0 are the observed frames of the window (0 the last one): the ground truth alone.
  step = std::clamp(step, 1 - session.inputN(), session.outputN());
  const int frame = std::min(session.predictionStart() + step - 1, session.frameCount() - 1);
  const float* truthFrame = session.truth().frame(frame);

  render::OrbitCamera camera = settings.camera;
  std::vector<std::shared_ptr<const Forecast>> forecasts;  // keeps the horizons' frames alive
  std::vector<render::Figure> models;
  std::vector<HorizonFrames> horizons;
  for (size_t t = 0; t < session.tracks().size(); ++t) {
    const Track& track = session.tracks()[t];
    if (!track.visible) continue;
    auto forecast = session.forecast(t, session.windowStart());
    if (!forecast) continue;
    HorizonFrames h{{}, track.color, false};
    for (int k = 0; k < forecast->predicted.frames; ++k)
      h.steps.push_back(forecast->predicted.frame(k));
    horizons.push_back(std::move(h));
    forecasts.push_back(forecast);
    if (step <= 0 || step > forecast->predicted.frames) {
      models.emplace_back();  // keeps its viewport side by side; nothing drawn
      continue;
    }
    render::Figure f = figureFrom(session, forecast->predicted.frame(step - 1), track.color);
    if (settings.heat) {
      f.jointColors.resize(f.joints.size());
      for (size_t j = 0; j < f.joints.size(); ++j) {
        const float* p = forecast->predicted.at(step - 1, int(j));
        const float* q = truthFrame + 3 * j;
        float e = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                            (p[2] - q[2]) * (p[2] - q[2]));
        f.jointColors[j] = glm::vec4(pal.heat.at(e), 1.0f);
      }
      f.rimColor = track.color;
    }
    models.push_back(std::move(f));
  }
  render::Figure truth = figureFrom(session, truthFrame, pal.groundTruth);
  truth.boneRadius *= 0.8f;
  truth.jointRadius *= 0.8f;
  HorizonFrames truthHorizon{{}, pal.groundTruth, true};
  for (int k = 0; k < session.outputN(); ++k)
    truthHorizon.steps.push_back(
        session.truth().frame(std::min(session.predictionStart() + k, session.frameCount() - 1)));

  const bool overlay = settings.layout == Layout::Overlay || models.size() <= 1;
  const int views = overlay ? 1 : int(models.size());
  const float aspect = float(width) / float(views) / float(std::max(height, 1));
  if (camera.followRoot) {
    fitClearOfOverlays(windowPoints(session), buildLegend(session, settings), !overlay,
                       width / views, height, camera);
    camera.distance *= camera.fitScale;
  } else if (!overlay && aspect < 1.0f) {
    camera.distance /= std::max(aspect, 0.3f);  // narrow viewports see less across: step back
  }
  scene.floorCenter = glm::vec3(camera.target.x, 0.0f, camera.target.z);
  auto fill = [&](render::View& view, const std::vector<size_t>& modelIndices) {
    if (settings.onion) {
      if (settings.showGroundTruth)
        addOnionFigures(session, truthHorizon, step, settings.trails, view.figures);
      for (size_t m : modelIndices)
        addOnionFigures(session, horizons[m], step, settings.trails, view.figures);
    }
    if (settings.showGroundTruth) view.figures.push_back(truth);
    for (size_t m : modelIndices)
      if (!models[m].joints.empty()) view.figures.push_back(models[m]);
  };
  if (overlay) {
    render::View view{{0, 0, width, height}, camera, {}};
    std::vector<size_t> all(models.size());
    for (size_t m = 0; m < all.size(); ++m) all[m] = m;
    fill(view, all);
    scene.views.push_back(std::move(view));
    return scene;
  }
  for (int i = 0; i < views; ++i) {
    int x0 = width * i / views, x1 = width * (i + 1) / views;
    render::View view{{x0, 0, x1 - x0, height}, camera, {}};
    fill(view, {size_t(i)});
    scene.views.push_back(std::move(view));
  }
  return scene;
}

render::Legend buildLegend(const Session& session, const ViewSettings& settings) {
  const Palette& pal = palette();
  render::Legend legend;
  if (settings.showGroundTruth) legend.entries.push_back({"ground truth", pal.groundTruth});
  for (const Track& t : session.tracks())
    if (t.visible) legend.entries.push_back({t.name, t.color});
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
