// Skeleton helpers: lookups and joint construction.
#include "motion/skeleton.h"

namespace mocast::motion {

int Skeleton::find(std::string_view name) const {
  for (int i = 0; i < jointCount(); ++i)
    if (joints[i].name == name) return i;
  return -1;
}

std::vector<std::string> Skeleton::names() const {
  std::vector<std::string> out;
  out.reserve(joints.size());
  for (const Joint& j : joints) out.push_back(j.name);
  return out;
}

std::vector<int> Skeleton::parents() const {
  std::vector<int> out;
  out.reserve(joints.size());
  for (const Joint& j : joints) out.push_back(j.parent);
  return out;
}

std::vector<int> Skeleton::roots() const {
  std::vector<int> out;
  for (int i = 0; i < jointCount(); ++i)
    if (joints[i].parent < 0) out.push_back(i);
  return out;
}

int Skeleton::addJoint(std::string name, int parent, glm::dvec3 offset,
                       std::vector<Channel> channels, bool endSite) {
  Joint j;
  j.name = std::move(name);
  j.parent = parent;
  j.offset = offset;
  j.firstChannel = channelCount;
  channelCount += static_cast<int>(channels.size());
  j.channels = std::move(channels);
  j.endSite = endSite;
  joints.push_back(std::move(j));
  return jointCount() - 1;
}

}  // namespace mocast::motion
