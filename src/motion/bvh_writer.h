// BVH writer: the hierarchy depth-first with each joint's channels in the order they were read,
// values in the shortest form that reads back to the same float. Written atomically.
#pragma once

#include <string>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "motion/clip.h"

namespace mocast::motion {

// BVH text of a clip whose joints carry only position and Euler channels. Exp-map clips must be
// converted first (toEulerClip).
Result<std::string> formatBvh(const Clip& clip);

Status saveBvh(const Clip& clip, const std::string& path);

// The same motion with every exp-map rotation re-expressed as ZXY Euler channels in degrees.
Clip toEulerClip(const Clip& clip);

// Euler angles in degrees (Z, X, Y) with rotation = Rz Rx Ry, the order toEulerClip writes.
glm::dvec3 eulerZXY(const glm::dmat3& rotation);

}  // namespace mocast::motion
