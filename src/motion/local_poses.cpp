// Local poses and their sampling (see local_poses.h).
#include "motion/local_poses.h"

#include <algorithm>
#include <cmath>

#include "motion/fk.h"

namespace mocast::motion {

LocalPoses localPoses(const Clip& clip, NonRootPositions nonRootPositions) {
  const Skeleton& s = clip.skeleton;
  LocalPoses p;
  p.frames = clip.frameCount, p.joints = s.jointCount(), p.fps = clip.fps;
  p.rotation.resize(size_t(p.frames) * p.joints);
  p.offset.resize(size_t(p.frames) * p.joints);
  for (int f = 0; f < p.frames; ++f) {
    const float* row = clip.row(f);
    for (int i = 0; i < p.joints; ++i) {
      const Joint& j = s.joints[size_t(i)];
      glm::dvec3 offset = j.offset;
      for (size_t k = 0; k < j.channels.size(); ++k) {
        if (!isPosition(j.channels[k])) continue;
        double v = row[j.firstChannel + int(k)];
        int axis = channelAxis(j.channels[k]);
        if (j.parent < 0 || nonRootPositions == NonRootPositions::Replace)
          offset[axis] = v;
        else
          offset[axis] += v;
      }
      size_t at = size_t(f) * p.joints + size_t(i);
      p.offset[at] = offset;
      p.rotation[at] = glm::normalize(glm::quat_cast(localRotation(j, row)));
    }
  }
  return p;
}

void samplePose(const LocalPoses& poses, double seconds, glm::dquat* rotation, glm::dvec3* offset) {
  const int n = poses.joints;
  if (poses.frames == 0) return;
  double x = std::clamp(seconds * poses.fps, 0.0, double(poses.frames - 1));
  int a = int(std::floor(x));
  int b = std::min(a + 1, poses.frames - 1);
  double w = x - a;
  for (int i = 0; i < n; ++i) {
    glm::dquat qa = poses.rotation[size_t(a) * n + i], qb = poses.rotation[size_t(b) * n + i];
    // q and −q are the same rotation: take the short way round.
    if (glm::dot(qa, qb) < 0.0) qb = -qb;
    rotation[i] = w == 0.0 ? qa : glm::normalize(glm::slerp(qa, qb, w));
    offset[i] = glm::mix(poses.offset[size_t(a) * n + i], poses.offset[size_t(b) * n + i], w);
  }
}

LocalPoses resamplePoses(const LocalPoses& poses, double fps) {
  LocalPoses out;
  out.joints = poses.joints, out.fps = fps;
  // A small tolerance so that 120 → 25 Hz keeps the frame at exactly the last shared time.
  out.frames = poses.frames == 0 ? 0 : int(std::floor(poses.duration() * fps + 1e-6)) + 1;
  out.rotation.resize(size_t(out.frames) * out.joints);
  out.offset.resize(size_t(out.frames) * out.joints);
  for (int f = 0; f < out.frames; ++f)
    samplePose(poses, f / fps, &out.rotation[size_t(f) * out.joints],
               &out.offset[size_t(f) * out.joints]);
  return out;
}

void poseWorld(const Skeleton& skeleton, const glm::dquat* rotation, const glm::dvec3* offset,
               glm::dvec3* positions, glm::dquat* globals) {
  const int n = skeleton.jointCount();
  thread_local std::vector<glm::dquat> g;
  g.resize(size_t(n));
  for (int i = 0; i < n; ++i) {
    int parent = skeleton.joints[size_t(i)].parent;
    if (parent < 0) {
      g[size_t(i)] = rotation[i];
      positions[i] = offset[i];
    } else {
      g[size_t(i)] = g[size_t(parent)] * rotation[i];
      positions[i] = positions[parent] + g[size_t(parent)] * offset[i];
    }
  }
  if (globals) std::copy(g.begin(), g.end(), globals);
}

}  // namespace mocast::motion
