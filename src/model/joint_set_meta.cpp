// A collection's own joint set in meta.json (see joint_set_meta.h).
#include "model/joint_set_meta.h"

#include <cmath>
#include <map>
#include <set>

#include "motion/own_joints.h"

namespace mocast::model {

nlohmann::json ownJointsToJson(const motion::JointSet& set) {
  const motion::Skeleton& s = *set.own;
  nlohmann::json offsets = nlohmann::json::array(), used = nlohmann::json::array(),
                 twins = nlohmann::json::array();
  auto round = [](double v) { return std::round(v * 1e4) / 1e4; };
  for (const motion::Joint& j : s.joints)
    offsets.push_back({round(j.offset.x), round(j.offset.y), round(j.offset.z)});
  for (int u : set.used) used.push_back(s.joints[size_t(u)].name);
  for (auto [ignored, twin] : set.twins)
    twins.push_back({s.joints[size_t(ignored)].name, s.joints[size_t(twin)].name});
  return {{"comment",
           "the BVH collection's own joints: joint 0 is the root whose translation and rotation "
           "are removed; clips are matched to these joints by name"},
          {"root", s.joints.front().name},
          {"names", s.names()},
          {"parents", s.parents()},
          {"offsets_mm", offsets},
          {"used", used},
          {"twins", twins}};
}

Result<motion::JointSet> ownJointsFromJson(const nlohmann::json& j, const std::string& path) {
  auto bad = [&](const std::string& key, const std::string& what) {
    return makeError(path, 0, 0, "meta.json: 'joints." + key + "' " + what,
                     "joint_set \"collection\" needs the joints block mocast train writes; "
                     "re-create the checkpoint");
  };
  if (!j.is_object())
    return makeError(path, 0, 0,
                     "meta.json: joint_set is \"collection\" but 'joints' is missing or not an "
                     "object",
                     "mocast train records a collection's own joints there; re-create the "
                     "checkpoint");
  std::vector<std::string> names, used;
  std::vector<int> parents;
  std::vector<std::vector<double>> offsets;
  std::vector<std::vector<std::string>> twins;
  try {
    names = j.at("names").get<std::vector<std::string>>();
    parents = j.at("parents").get<std::vector<int>>();
    offsets = j.at("offsets_mm").get<std::vector<std::vector<double>>>();
    used = j.at("used").get<std::vector<std::string>>();
    twins = j.value("twins", std::vector<std::vector<std::string>>{});
  } catch (const nlohmann::json::exception& e) {
    return bad("names/parents/offsets_mm/used/twins",
               std::string("are missing or of the wrong type (") + e.what() + ")");
  }
  const size_t n = names.size();
  if (n < 2 || n > 4096) return bad("names", "must list 2 to 4096 joints");
  if (parents.size() != n || offsets.size() != n)
    return bad("parents",
               "and 'joints.offsets_mm' must have one entry per name (" + std::to_string(n) + ")");
  std::map<std::string, int> index;
  for (size_t i = 0; i < n; ++i)
    if (names[i].empty() || !index.emplace(names[i], int(i)).second)
      return bad("names", "has an empty or repeated name ('" + names[i] + "')");
  if (parents[0] != -1) return bad("parents", "must start with -1 (joint 0 is the root)");
  for (size_t i = 1; i < n; ++i)
    if (parents[i] < 0 || parents[i] >= int(i))
      return bad("parents",
                 "entry " + std::to_string(i) + " (" + names[i] + ") must name an earlier joint");
  std::vector<glm::dvec3> offsetsMm;
  for (size_t i = 0; i < n; ++i) {
    if (offsets[i].size() != 3 || !std::isfinite(offsets[i][0] + offsets[i][1] + offsets[i][2]))
      return bad("offsets_mm", "entry " + std::to_string(i) + " must be three finite numbers");
    offsetsMm.emplace_back(offsets[i][0], offsets[i][1], offsets[i][2]);
  }
  auto find = [&](const std::string& key, const std::string& name, int& out) -> Status {
    auto it = index.find(name);
    if (it == index.end()) return bad(key, "names '" + name + "', which is not in joints.names");
    out = it->second;
    return okStatus();
  };
  std::vector<int> usedIdx;
  std::set<int> seen;
  for (const std::string& u : used) {
    int k = 0;
    MOCAST_TRY(find("used", u, k));
    if (!seen.insert(k).second) return bad("used", "names '" + u + "' twice");
    usedIdx.push_back(k);
  }
  if (usedIdx.empty()) return bad("used", "must name at least one joint");
  std::vector<std::pair<int, int>> twinIdx;
  for (const auto& t : twins) {
    if (t.size() != 2) return bad("twins", "entries must be [joint, the joint it copies]");
    int a = 0, b = 0;
    MOCAST_TRY(find("twins", t[0], a));
    MOCAST_TRY(find("twins", t[1], b));
    if (seen.count(a) || !seen.count(b))
      return bad("twins", "entry ['" + t[0] + "', '" + t[1] +
                              "'] must copy a used joint into one that is not used");
    twinIdx.push_back({a, b});
  }
  return motion::makeOwnJointSet(names, parents, offsetsMm, std::move(usedIdx), std::move(twinIdx));
}

}  // namespace mocast::model
