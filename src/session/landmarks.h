// The few joints that a viewer names by their role: the hips (which way the figure faces, for the
// camera presets), and the head, wrists and ankles (the onion skin's trails). Found once per clip
// from the skeleton's structure (motion/humanoid.h), so BVH clips of any naming get them too.
#pragma once

#include <string>
#include <vector>

#include "motion/clip.h"

namespace mocast::app {

struct Landmarks {
  int hips[2] = {-1, -1};  // [0] left, [1] right; -1 where the skeleton is no humanoid
  int head = -1;           // the top of the head where there is a joint there, else the head
  int wrists[2] = {-1, -1};
  int ankles[2] = {-1, -1};
  bool found() const { return hips[0] >= 0 && hips[1] >= 0; }
  // The joints that leave trails: head, wrists and ankles, those that exist.
  std::vector<int> trailJoints() const;
};

Landmarks findLandmarks(const motion::Clip& clip);

// The name a panel shows for joint `j`: an end site (a leaf named H3.6M's "Site", CMU's or BVH's
// "…_End") is named after its parent, "RightToeBase end".
std::string displayJointName(const motion::Skeleton& skeleton, int j);

}  // namespace mocast::app
