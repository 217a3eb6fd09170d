// Forward kinematics: channel rows → world joint positions. Euler channels compose intrinsically
// in file order; exp-maps use Rodrigues in LearnTrajDep's row-vector convention (docs/data.md §5).
// With the root's translation and rotation zeroed this is exactly LTD's `fkl_torch`.
#pragma once

#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "motion/clip.h"
#include "motion/load_options.h"
#include "motion/positions.h"

namespace mocast::motion {

struct FrameRange {
  int start = 0;
  int end = -1;  // exclusive; -1 = to the end
  int step = 1;
};

struct FkOptions {
  bool zeroRoot = false;      // zero the root's translation and rotation (LTD's columns 0-5)
  bool datasetRate = false;   // take every clip.datasetStep-th frame (H3.6M/CMU 25 Hz)
  FrameRange frames;          // indexed at the chosen rate
  bool toMillimetres = true;  // scale by the clip's units
  bool yUp = false;           // rotate Z-up clips so that +Y is up
  NonRootPositions nonRootPositions = NonRootPositions::Replace;
};

// Local rotation of `joint` for one channel row, as a column-vector matrix.
glm::dmat3 localRotation(const Joint& joint, const float* row);

// World positions (file units) and rotations of every joint for one channel row.
void poseFrame(const Skeleton& skeleton, const float* row, bool zeroRoot,
               NonRootPositions nonRootPositions, glm::dvec3* positions,
               glm::dmat3* rotations = nullptr);

// Frames selected by `options` (after the rate step) → positions.
Positions forwardKinematics(const Clip& clip, const FkOptions& options = {});

// The frame indices (at the chosen rate) that `options` selects.
std::vector<int> selectFrames(const Clip& clip, const FkOptions& options);

// Number of frames at the chosen rate.
int framesAtRate(const Clip& clip, bool datasetRate);

}  // namespace mocast::motion
