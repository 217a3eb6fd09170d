// Shipped joint maps (see joint_maps.h).
#include "app/joint_maps.h"

#include "app/resources.h"

namespace mocast::app {

Result<std::vector<motion::JointMap>> shippedJointMaps() {
  static const Result<std::vector<motion::JointMap>> maps =
      motion::loadJointMaps(resourcePath("configs/jointmaps"));
  return maps;
}

Result<motion::MapBinding> bindClip(const motion::Clip& clip, const motion::JointSet& set,
                                    std::string_view forced) {
  auto maps = shippedJointMaps();
  if (!maps) return maps.error();
  return motion::chooseJointMap(*maps, clip.skeleton, set, forced, clip.path);
}

}  // namespace mocast::app
