// The joint hierarchy of a clip: names, parents, rest offsets and, per joint, which animation
// channels it owns and in what order. BVH files give Euler channels in any order per joint; the
// H3.6M and CMU exp-map files give three exp-map values per joint plus a root translation.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "base/enum_names.h"

namespace mocast::motion {

enum class Channel : std::uint8_t {
  Xposition,
  Yposition,
  Zposition,
  Xrotation,  // Euler angle in degrees (BVH)
  Yrotation,
  Zrotation,
  ExpmapX,  // exponential-map rotation vector component in radians (H3.6M, CMU)
  ExpmapY,
  ExpmapZ,
};

// BVH's channel keywords; the exp-map channels have names of that form for info and errors.
inline constexpr EnumNames<Channel, 9> kChannelNames{{"Xposition", "Yposition", "Zposition",
                                                      "Xrotation", "Yrotation", "Zrotation",
                                                      "Xexpmap", "Yexpmap", "Zexpmap"}};
static_assert(kChannelNames.size() == std::size_t(Channel::ExpmapZ) + 1, "a name per Channel");
inline std::string_view channelName(Channel c) {
  return kChannelNames[c];
}
inline bool isPosition(Channel c) {
  return c <= Channel::Zposition;
}
inline bool isEuler(Channel c) {
  return c >= Channel::Xrotation && c <= Channel::Zrotation;
}
inline bool isExpmap(Channel c) {
  return c >= Channel::ExpmapX;
}
inline int channelAxis(Channel c) {
  return static_cast<int>(c) % 3;
}

struct Joint {
  std::string name;               // raw name from the file (End Sites: "<Parent>_End")
  int parent = -1;                // index into Skeleton::joints, -1 for a root
  glm::dvec3 offset{0.0};         // rest offset from the parent, in file units
  std::vector<Channel> channels;  // in file order
  int firstChannel = 0;           // column of channels[0] in a frame row
  bool endSite = false;           // a BVH "End Site": a leaf with no channels
};

struct Skeleton {
  std::vector<Joint> joints;  // parents always come before their children
  int channelCount = 0;       // values per frame row
  // Root position channels are multiplied by this before use. The CMU exp-map data keeps its
  // translation in raw units while its offsets are scaled ×70 (LearnTrajDep's code).
  double rootTranslationScale = 1.0;

  int jointCount() const { return static_cast<int>(joints.size()); }
  int find(std::string_view name) const;  // -1 when absent
  std::vector<std::string> names() const;
  std::vector<int> parents() const;
  std::vector<int> roots() const;

  // Appends a joint and lays its channels out after the existing ones.
  int addJoint(std::string name, int parent, glm::dvec3 offset, std::vector<Channel> channels,
               bool endSite = false);
};

}  // namespace mocast::motion
