// The procedural demo walk (see synthetic_walk.h). Rotations are built as column-vector matrices
// and stored as LearnTrajDep exp-maps, r = -log(M), because the dataset's Rodrigues matrices act
// on row vectors (fk.cpp).
#include "motion/synthetic_walk.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <random>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "base/file_io.h"
#include "motion/clip_finish.h"
#include "motion/dataset_skeletons.h"

namespace mocast::motion {

namespace {

glm::dmat3 rotX(double deg) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(deg), glm::dvec3(1, 0, 0)));
}
glm::dmat3 rotY(double deg) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(deg), glm::dvec3(0, 1, 0)));
}
glm::dmat3 rotZ(double deg) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(deg), glm::dvec3(0, 0, 1)));
}

// Axis-angle vector of a rotation matrix (column convention).
glm::dvec3 logMap(const glm::dmat3& m) {
  double c = std::clamp((m[0][0] + m[1][1] + m[2][2] - 1.0) * 0.5, -1.0, 1.0);
  double theta = std::acos(c);
  if (theta < 1e-9) return glm::dvec3(0.0);
  // m[col][row]: axis from the skew part (R - R^T) / (2 sin θ)
  glm::dvec3 axis(m[1][2] - m[2][1], m[2][0] - m[0][2], m[0][1] - m[1][0]);
  return axis * (theta / (2.0 * std::sin(theta)));
}

void put(Clip& clip, int frame, int joint, const glm::dmat3& m) {
  const Joint& j = clip.skeleton.joints[size_t(joint)];
  glm::dvec3 r = -logMap(m);
  int first = j.firstChannel + (j.parent < 0 ? 3 : 0);
  float* row = clip.row(frame);
  row[first] = float(r.x), row[first + 1] = float(r.y), row[first + 2] = float(r.z);
}

}  // namespace

Clip syntheticWalk(const WalkSettings& s) {
  Clip clip;
  clip.path = "mocast-demo-walk.txt";
  clip.format = Format::Cmu;
  clip.skeleton = cmuSkeleton();
  clip.fps = s.fps;
  clip.frameTime = 1.0 / s.fps;
  clip.datasetStep = 2;
  clip.datasetFps = 25.0;
  clip.frameCount = int(s.seconds * s.fps);
  clip.values.assign(size_t(clip.frameCount) * clip.skeleton.channelCount, 0.0f);
  std::mt19937 rng(s.seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  // A slowly varying stride amplitude so that cycles differ a little (a model cannot just copy).
  double amp = 1.0, ampTarget = 1.0;
  for (int f = 0; f < clip.frameCount; ++f) {
    double t = f / s.fps;
    double phase = 2.0 * M_PI * t / s.stridePeriod;
    if (f % int(s.fps * s.stridePeriod) == 0) ampTarget = 1.0 + 0.15 * jitter(rng);
    amp += (ampTarget - amp) * 0.01;
    auto hip = [&](double p) { return -amp * (22.0 * std::sin(p) + 4.0); };  // flexion is negative
    auto knee = [&](double p) {
      return amp * (8.0 + 50.0 * std::pow(std::max(0.0, std::sin(p - 1.1)), 1.5));
    };
    auto ankle = [&](double p) { return 8.0 * std::sin(p + 0.7); };
    float* row = clip.row(f);
    row[0] = 0.0f;
    row[1] = float(17.0 + 0.25 * std::cos(2.0 * phase));  // root height bob (raw CMU units)
    row[2] = float(s.speedMmPerS * t / 70.0);             // travel along +z (raw CMU units)
    put(clip, f, 0, rotY(4.0 * std::sin(phase)) * rotZ(2.5 * std::sin(phase)));
    put(clip, f, 2, rotX(hip(phase)));
    put(clip, f, 3, rotX(knee(phase)));
    put(clip, f, 4, rotX(ankle(phase)));
    put(clip, f, 8, rotX(hip(phase + M_PI)));
    put(clip, f, 9, rotX(knee(phase + M_PI)));
    put(clip, f, 10, rotX(ankle(phase + M_PI)));
    put(clip, f, 14, rotX(3.0 + 1.5 * std::sin(2.0 * phase)) * rotY(-5.0 * std::sin(phase)));
    put(clip, f, 17, rotX(-2.0) * rotY(3.0 * std::sin(phase)));
    put(clip, f, 21, rotX(amp * 16.0 * std::sin(phase + M_PI)) * rotZ(-78.0));
    put(clip, f, 22, rotY(-(12.0 + 8.0 * std::sin(phase + M_PI + 0.4))));
    put(clip, f, 30, rotX(amp * 16.0 * std::sin(phase)) * rotZ(78.0));
    put(clip, f, 31, rotY(12.0 + 8.0 * std::sin(phase + 0.4)));
  }
  LoadOptions none;
  finishClip(clip, none);
  clip.units.units = Units::Millimetre;
  clip.units.reason = "the CMU skeleton (offsets x 70) is read as mm, as LearnTrajDep does";
  return clip;
}

std::string formatExpmap(const Clip& clip) {
  std::string out;
  out.reserve(size_t(clip.frameCount) * clip.skeleton.channelCount * 10);
  char buf[32];
  for (int f = 0; f < clip.frameCount; ++f) {
    const float* row = clip.row(f);
    for (int c = 0; c < clip.skeleton.channelCount; ++c) {
      if (c) out += ',';
      auto r = std::to_chars(buf, buf + sizeof buf, row[c]);
      out.append(buf, r.ptr);
    }
    out += '\n';
  }
  return out;
}

Status saveExpmap(const Clip& clip, const std::string& path) {
  return writeFileAtomic(path, formatExpmap(clip));
}

}  // namespace mocast::motion
