// A joint map made from a skeleton's structure instead of a file: the humanoid's parts
// (humanoid.h) stand for a shipped joint set's joints by their role, and a joint the source
// lacks is synthesized, between two of its joints (a neck between the spine's top and the head),
// beyond a bone (a toe tip) or at a fixed point in a joint's frame (a toe ahead of the ankle).
// Shipped maps win where one covers a skeleton; this binds the rest (docs/viewer.md §3.6).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "base/result.h"
#include "motion/clip.h"
#include "motion/humanoid.h"
#include "motion/joint_map.h"
#include "motion/units.h"

namespace mocast::motion {

// `--map structure` asks for it by name; bindings made this way are called structure-SET.
inline constexpr std::string_view kStructureMapName = "structure";

// `source` (seen in `pose`, up axis `up`; `sidePoses` as findHumanoid's) bound to `set` by
// structure; an error names the missing part when it is no humanoid.
Result<MapBinding> bindByStructure(const Skeleton& source, const SkeletonPose& pose, UpAxis up,
                                   const JointSet& set, const std::string& clipPath,
                                   const std::vector<SkeletonPose>& sidePoses = {});

// The binding a clip gets: the map named `forced` ("structure" for the structure binding), or
// the best complete shipped map, or, when none covers the skeleton, the structure binding (found
// in the clip's first frame).
Result<MapBinding> bindClipSkeleton(const std::vector<JointMap>& maps, const Clip& clip,
                                    const JointSet& set, std::string_view forced);

// The dataset joints a binding synthesized, by name ("" when none).
std::string synthesizedNames(const MapBinding& binding);

}  // namespace mocast::motion
