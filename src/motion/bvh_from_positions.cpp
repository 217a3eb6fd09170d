// Position-to-rotation fitting (see bvh_from_positions.h). Targets are aimed at from the fitted
// parent's position, not the predicted one, so errors do not add up down a chain.
#include "motion/bvh_from_positions.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "motion/bvh_writer.h"
#include "motion/fk.h"

namespace mocast::motion {

namespace {

// The rotation taking direction a to direction b by the shortest arc.
glm::dmat3 arc(glm::dvec3 a, glm::dvec3 b) {
  a = glm::normalize(a), b = glm::normalize(b);
  double d = glm::dot(a, b);
  if (d < -0.999999999) {
    glm::dvec3 axis = glm::cross(glm::dvec3(1, 0, 0), a);
    if (glm::length(axis) < 1e-9) axis = glm::cross(glm::dvec3(0, 1, 0), a);
    return glm::mat3_cast(glm::angleAxis(M_PI, glm::normalize(axis)));
  }
  glm::dvec3 c = glm::cross(a, b);
  return glm::mat3_cast(glm::normalize(glm::dquat(1.0 + d, c.x, c.y, c.z)));
}

// Largest eigenvector of a symmetric 4×4 matrix (cyclic Jacobi).
glm::dvec4 largestEigenvector(double a[4][4]) {
  double v[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0;
    for (int p = 0; p < 4; ++p)
      for (int q = p + 1; q < 4; ++q) off += a[p][q] * a[p][q];
    if (off < 1e-24) break;
    for (int p = 0; p < 4; ++p)
      for (int q = p + 1; q < 4; ++q) {
        if (std::fabs(a[p][q]) < 1e-300) continue;
        double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        double t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 4; ++k) {  // A ← A J
          double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq, a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {  // A ← Jᵀ A
          double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk, a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {
          double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq, v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  int best = 0;
  for (int i = 1; i < 4; ++i)
    if (a[i][i] > a[best][best]) best = i;
  return glm::dvec4(v[0][best], v[1][best], v[2][best], v[3][best]);
}

// The rotation R minimising Σ |R u_i − v_i|² (Horn 1987), u and v already of equal length.
glm::dmat3 bestRotation(const std::vector<glm::dvec3>& u, const std::vector<glm::dvec3>& v) {
  double S[3][3] = {};
  for (size_t i = 0; i < u.size(); ++i)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) S[a][b] += u[i][a] * v[i][b];
  double n[4][4] = {
      {S[0][0] + S[1][1] + S[2][2], S[1][2] - S[2][1], S[2][0] - S[0][2], S[0][1] - S[1][0]},
      {S[1][2] - S[2][1], S[0][0] - S[1][1] - S[2][2], S[0][1] + S[1][0], S[2][0] + S[0][2]},
      {S[2][0] - S[0][2], S[0][1] + S[1][0], -S[0][0] + S[1][1] - S[2][2], S[1][2] + S[2][1]},
      {S[0][1] - S[1][0], S[2][0] + S[0][2], S[1][2] + S[2][1], -S[0][0] - S[1][1] + S[2][2]}};
  glm::dvec4 q = largestEigenvector(n);
  return glm::mat3_cast(glm::normalize(glm::dquat(q[0], q[1], q[2], q[3])));
}

// The output clip: the source's hierarchy in millimetres and Y up, ZXY rotations on every joint
// but end sites, and a position on the root.
Clip outputClip(const Clip& source, const Positions& positions) {
  const Skeleton& src = source.skeleton;
  const double scale = source.units.mmPerUnit();
  const bool swapZ = source.up == UpAxis::Z;
  Clip out;
  out.path = source.path;
  out.format = Format::Bvh;
  out.fps = out.datasetFps = positions.fps;
  out.frameTime = 1.0 / positions.fps;
  out.frameCount = positions.frames;
  out.units.units = Units::Millimetre;
  out.units.reason = "written by mocast export in millimetres";
  out.up = UpAxis::Y;
  std::vector<int> childCount(static_cast<size_t>(src.jointCount()), 0);
  for (const Joint& j : src.joints)
    if (j.parent >= 0) ++childCount[size_t(j.parent)];
  for (const Joint& j : src.joints) {
    glm::dvec3 o = j.offset * scale;
    if (swapZ) o = glm::dvec3(o.x, o.z, -o.y);  // as forwardKinematics does for yUp
    std::vector<Channel> ch;
    bool endSite = j.endSite && childCount[size_t(&j - src.joints.data())] == 0;
    if (j.parent < 0) ch = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    if (!endSite) ch.insert(ch.end(), {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
    out.skeleton.addJoint(j.name, j.parent, o, ch, endSite);
  }
  out.values.assign(size_t(out.frameCount) * out.skeleton.channelCount, 0.0f);
  return out;
}

// Frame by frame, root to leaves: each joint's world rotation turns its bones towards its
// children's target positions; then what the written channels reproduce is measured.
class RotationFitter {
 public:
  RotationFitter(const Positions& positions, PositionFit& fit)
      : positions_(positions),
        fit_(fit),
        s_(fit.clip.skeleton),
        joints_(s_.jointCount()),
        children_(size_t(joints_)),
        fitted_(size_t(joints_)),
        world_(size_t(joints_)) {
    for (int j = 0; j < joints_; ++j)
      if (s_.joints[size_t(j)].parent >= 0)
        children_[size_t(s_.joints[size_t(j)].parent)].push_back(j);
  }

  void fitAll() {
    for (int f = 0; f < positions_.frames; ++f) {
      float* row = fit_.clip.row(f);
      for (int j = 0; j < joints_; ++j) fitJoint(f, j, row);
      measure(f, row);
    }
    fit_.meanBoneDeviationMm = bones_ ? boneSum_ / double(bones_) : 0;
    fit_.meanPositionErrorMm = points_ ? positionSum_ / double(points_) : 0;
  }

 private:
  glm::dvec3 target(int f, int j) const {
    const float* q = positions_.at(f, j);
    return glm::dvec3(q[0], q[1], q[2]);
  }

  void fitJoint(int f, int j, float* row) {
    const Joint& joint = s_.joints[size_t(j)];
    const glm::dmat3 base = joint.parent >= 0 ? world_[size_t(joint.parent)] : glm::dmat3(1.0);
    fitted_[size_t(j)] =
        joint.parent >= 0 ? fitted_[size_t(joint.parent)] + base * joint.offset : target(f, j);
    std::vector<glm::dvec3> u, v;
    for (int c : children_[size_t(j)]) {
      double len = glm::length(s_.joints[size_t(c)].offset);
      if (len < 1e-6) continue;  // a zero-length bone says nothing about the rotation
      glm::dvec3 d = target(f, c) - fitted_[size_t(j)];
      double dev = std::fabs(glm::length(target(f, c) - target(f, j)) - len);
      fit_.maxBoneDeviationMm = std::max(fit_.maxBoneDeviationMm, dev);
      boneSum_ += dev, ++bones_;
      if (glm::length(d) < 1e-9) continue;
      u.push_back(base * s_.joints[size_t(c)].offset);
      v.push_back(glm::normalize(d) * len);
    }
    glm::dmat3 w = base;
    if (u.size() == 1)
      w = arc(u[0], v[0]) * base;
    else if (u.size() > 1)
      w = bestRotation(u, v) * base;
    world_[size_t(j)] = w;
    if (joint.endSite) return;
    glm::dvec3 e = eulerZXY(glm::transpose(base) * w);
    int k = joint.firstChannel;
    if (joint.parent < 0)
      for (int a = 0; a < 3; ++a) row[k++] = float(fitted_[size_t(j)][a]);
    for (int a = 0; a < 3; ++a) row[k++] = float(e[a]);
  }

  // What the written (float) channels reproduce, as a reader will see them.
  void measure(int f, const float* row) {
    std::vector<glm::dvec3> back(static_cast<size_t>(joints_));
    poseFrame(s_, row, false, NonRootPositions::Replace, back.data());
    for (int j = 0; j < joints_; ++j) {
      double err = glm::length(back[size_t(j)] - target(f, j));
      fit_.maxPositionErrorMm = std::max(fit_.maxPositionErrorMm, err);
      positionSum_ += err, ++points_;
    }
  }

  const Positions& positions_;
  PositionFit& fit_;
  const Skeleton& s_;
  const int joints_;
  std::vector<std::vector<int>> children_;
  std::vector<glm::dvec3> fitted_;
  std::vector<glm::dmat3> world_;
  double boneSum_ = 0, positionSum_ = 0;
  long bones_ = 0, points_ = 0;
};

}  // namespace

Result<PositionFit> fitRotations(const Clip& source, const Positions& positions) {
  const int joints = source.skeleton.jointCount();
  if (positions.joints != joints)
    return makeError(source.path, 0, 0,
                     "positions have " + std::to_string(positions.joints) +
                         " joints, the skeleton " + std::to_string(joints),
                     "fit positions of this clip's skeleton");
  PositionFit fit;
  fit.clip = outputClip(source, positions);
  RotationFitter(positions, fit).fitAll();
  return fit;
}

}  // namespace mocast::motion
