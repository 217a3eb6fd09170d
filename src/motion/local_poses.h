// A clip as per-frame local joint transforms (a rotation quaternion and an offset per joint), so
// that it can be sampled at any time: rotations are slerped, offsets (root translation, BVH
// position channels) interpolated linearly. Used to bring a clip to a model's frame rate and back.
#pragma once

#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "motion/clip.h"
#include "motion/load_options.h"

namespace mocast::motion {

struct LocalPoses {
  int frames = 0, joints = 0;
  double fps = 0.0;
  std::vector<glm::dquat> rotation;  // frames × joints, local, column-vector convention
  std::vector<glm::dvec3> offset;    // frames × joints, file units (position channels applied)

  double duration() const { return fps > 0 && frames > 0 ? (frames - 1) / fps : 0.0; }
};

LocalPoses localPoses(const Clip& clip, NonRootPositions nonRootPositions);

// The pose at `seconds` (clamped to the clip), slerping between the two nearest frames.
void samplePose(const LocalPoses& poses, double seconds, glm::dquat* rotation, glm::dvec3* offset);

// The poses sampled every 1/fps seconds from time 0 up to the last frame.
LocalPoses resamplePoses(const LocalPoses& poses, double fps);

// World positions (and optionally rotations) of one pose, in file units.
void poseWorld(const Skeleton& skeleton, const glm::dquat* rotation, const glm::dvec3* offset,
               glm::dvec3* positions, glm::dquat* globals = nullptr);

}  // namespace mocast::motion
