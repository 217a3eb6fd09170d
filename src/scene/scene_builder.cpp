// Scene building (see scene_builder.h).
#include "scene/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "motion/metrics.h"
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

void frameCamera(const Session& session, render::OrbitCamera& camera) {
  const motion::Positions& p = session.truth();
  if (p.xyz.empty() || p.joints == 0) return;
  // The camera follows the root, so frame the largest single pose rather than the whole path.
  glm::vec3 largest(0.0f), firstLo(0.0f), firstHi(0.0f);
  const int stride = std::max(1, p.frames / 200);
  for (int f = 0; f < p.frames; f += stride) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (int j = 0; j < p.joints; ++j)
      if (session.hiddenJoints().empty() || !session.hiddenJoints()[size_t(j)])
        for (int a = 0; a < 3; ++a)
          lo[a] = std::min(lo[a], p.at(f, j)[a]), hi[a] = std::max(hi[a], p.at(f, j)[a]);
    largest = glm::max(largest, hi - lo);
    if (f == 0) firstLo = lo, firstHi = hi;
  }
  glm::vec3 center = (firstLo + firstHi) * 0.5f;
  center.y = (firstLo.y + firstHi.y) * 0.5f;
  camera.frame(center - largest * 0.5f, center + largest * 0.5f);
}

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
  if (camera.followRoot) {
    const float* root = truthFrame + 3 * session.followJoint();
    camera.target.x = root[0];
    camera.target.z = root[2];
  }
  scene.floorCenter = glm::vec3(camera.target.x, 0.0f, camera.target.z);

  std::vector<render::Figure> models;
  std::vector<size_t> modelTracks;
  for (size_t t = 0; t < session.tracks().size(); ++t) {
    const Track& track = session.tracks()[t];
    if (!track.visible) continue;
    if (step <= 0) continue;
    auto forecast = session.forecast(t, session.windowStart());
    if (!forecast || step > forecast->predicted.frames) continue;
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
    }
    models.push_back(std::move(f));
    modelTracks.push_back(t);
  }
  render::Figure truth = figureFrom(session, truthFrame, pal.groundTruth);
  truth.boneRadius *= 0.8f;
  truth.jointRadius *= 0.8f;

  if (settings.layout == Layout::Overlay || models.size() <= 1) {
    render::View view{{0, 0, width, height}, camera, {}};
    if (settings.showGroundTruth) view.figures.push_back(truth);
    for (auto& m : models) view.figures.push_back(m);
    scene.views.push_back(std::move(view));
    return scene;
  }
  const int n = int(models.size());
  // Narrow viewports see less across: step back so the figure still fits.
  const float aspect = float(width) / float(n) / float(std::max(height, 1));
  if (aspect < 1.0f) camera.distance /= std::max(aspect, 0.3f);
  for (int i = 0; i < n; ++i) {
    int x0 = width * i / n, x1 = width * (i + 1) / n;
    render::View view{{x0, 0, x1 - x0, height}, camera, {}};
    if (settings.showGroundTruth) view.figures.push_back(truth);
    view.figures.push_back(models[size_t(i)]);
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
