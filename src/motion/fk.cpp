// Forward kinematics (see fk.h).
#include "motion/fk.h"

#include <cfloat>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace mocast::motion {

namespace {

glm::dmat3 axisRotation(int axis, double degrees) {
  double a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
  glm::dmat3 m(1.0);  // glm is column-major: m[col][row]
  int i = (axis + 1) % 3, j = (axis + 2) % 3;
  m[i][i] = c;
  m[j][i] = -s;
  m[i][j] = s;
  m[j][j] = c;
  return m;
}

// LTD's expmap2rotmat (Rodrigues with eps 1e-7) gives R for row vectors (x' = x R); the column-
// vector matrix is its transpose.
glm::dmat3 expmapRotation(double rx, double ry, double rz) {
  double theta = std::sqrt(rx * rx + ry * ry + rz * rz);
  double inv = 1.0 / (theta + 1e-7);
  double x = rx * inv, y = ry * inv, z = rz * inv;
  // K = [[0,-z,y],[z,0,-x],[-y,x,0]] (row-major, as in the reference)
  double K[3][3] = {{0, -z, y}, {z, 0, -x}, {-y, x, 0}};
  double K2[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      K2[r][c] = K[r][0] * K[0][c] + K[r][1] * K[1][c] + K[r][2] * K[2][c];
  double s = std::sin(theta), omc = 1.0 - std::cos(theta);
  glm::dmat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double R = (r == c ? 1.0 : 0.0) + s * K[r][c] + omc * K2[r][c];
      m[r][c] = R;  // transpose: column r, row c  =  R[r][c]
    }
  return m;
}

// A double as float, with values past float's range (offsets near 3e38 add up) as ±infinity
// rather than undefined behaviour.
float saturatedFloat(double v) {
  if (v > FLT_MAX) return INFINITY;
  if (v < -FLT_MAX) return -INFINITY;
  return float(v);
}

}  // namespace

glm::dmat3 localRotation(const Joint& joint, const float* row) {
  glm::dmat3 m(1.0);
  double expmap[3] = {0, 0, 0};
  bool hasExpmap = false;
  for (size_t k = 0; k < joint.channels.size(); ++k) {
    Channel c = joint.channels[k];
    double v = row[joint.firstChannel + int(k)];
    if (isEuler(c))
      m = m * axisRotation(channelAxis(c), v);
    else if (isExpmap(c))
      expmap[channelAxis(c)] = v, hasExpmap = true;
  }
  if (hasExpmap) m = m * expmapRotation(expmap[0], expmap[1], expmap[2]);
  return m;
}

void poseFrame(const Skeleton& skeleton, const float* row, bool zeroRoot,
               NonRootPositions nonRootPositions, glm::dvec3* positions, glm::dmat3* rotations) {
  const int n = skeleton.jointCount();
  thread_local std::vector<glm::dmat3> globals;
  globals.resize(n);
  for (int i = 0; i < n; ++i) {
    const Joint& j = skeleton.joints[i];
    bool isRoot = j.parent < 0;
    glm::dvec3 offset = j.offset;
    glm::dmat3 local(1.0);
    if (!(isRoot && zeroRoot)) {
      for (size_t k = 0; k < j.channels.size(); ++k) {
        Channel c = j.channels[k];
        if (!isPosition(c)) continue;
        double v = row[j.firstChannel + int(k)];
        if (isRoot) v *= skeleton.rootTranslationScale;
        int axis = channelAxis(c);
        if (isRoot || nonRootPositions == NonRootPositions::Replace)
          offset[axis] = v;
        else
          offset[axis] += v;
      }
      local = localRotation(j, row);
    } else {
      offset = glm::dvec3(0.0);
    }
    if (isRoot) {
      globals[i] = local;
      positions[i] = offset;
    } else {
      globals[i] = globals[j.parent] * local;
      positions[i] = positions[j.parent] + globals[j.parent] * offset;
    }
  }
  if (rotations)
    for (int i = 0; i < n; ++i) rotations[i] = globals[i];
}

int framesAtRate(const Clip& clip, bool datasetRate) {
  int step = datasetRate ? std::max(1, clip.datasetStep) : 1;
  return (clip.frameCount + step - 1) / step;
}

std::vector<int> selectFrames(const Clip& clip, const FkOptions& options) {
  int count = framesAtRate(clip, options.datasetRate);
  int end = options.frames.end < 0 ? count : std::min(options.frames.end, count);
  int step = std::max(1, options.frames.step);
  std::vector<int> out;
  for (int64_t f = std::max(0, options.frames.start); f < end; f += step) out.push_back(int(f));
  return out;
}

Positions forwardKinematics(const Clip& clip, const FkOptions& options) {
  const Skeleton& s = clip.skeleton;
  std::vector<int> frames = selectFrames(clip, options);
  int step = options.datasetRate ? std::max(1, clip.datasetStep) : 1;
  Positions out;
  out.resize(int(frames.size()), s.jointCount());
  out.fps = options.datasetRate ? clip.datasetFps : clip.fps;
  double scale = options.toMillimetres ? clip.units.mmPerUnit() : 1.0;
  bool swapZ = options.yUp && clip.up == UpAxis::Z;
  std::vector<glm::dvec3> p(s.jointCount());
  for (size_t k = 0; k < frames.size(); ++k) {
    out.frameIndex[k] = frames[k];
    poseFrame(s, clip.row(frames[k] * step), options.zeroRoot, options.nonRootPositions, p.data());
    for (int j = 0; j < s.jointCount(); ++j) {
      glm::dvec3 q = p[j] * scale;
      if (swapZ) q = glm::dvec3(q.x, q.z, -q.y);  // Z-up → Y-up, keeping a right-handed frame
      float* o = out.at(int(k), j);
      o[0] = saturatedFloat(q.x), o[1] = saturatedFloat(q.y), o[2] = saturatedFloat(q.z);
    }
  }
  return out;
}

}  // namespace mocast::motion
