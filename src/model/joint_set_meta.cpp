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

namespace {

// A collection's "joints" block read and checked in steps: the fields, the tree, the offsets,
// the used joints and the twins, each refusal naming its key.
class OwnJointsReader {
 public:
  explicit OwnJointsReader(const std::string& path) : path_(path) {}

  Result<motion::JointSet> read(const nlohmann::json& j) {
    if (!j.is_object())
      return makeError(path_, 0, 0,
                       "meta.json: joint_set is \"collection\" but 'joints' is missing or not an "
                       "object",
                       "mocast train records a collection's own joints there; re-create the "
                       "checkpoint");
    MOCAST_TRY(readFields(j));
    MOCAST_TRY(checkTree());
    MOCAST_ASSIGN_OR_RETURN(auto offsetsMm, readOffsets());
    MOCAST_ASSIGN_OR_RETURN(auto usedIdx, readUsed());
    MOCAST_ASSIGN_OR_RETURN(auto twinIdx, readTwins());
    return motion::makeOwnJointSet(names_, parents_, offsetsMm, std::move(usedIdx),
                                   std::move(twinIdx));
  }

 private:
  Error bad(const std::string& key, const std::string& what) const {
    return makeError(path_, 0, 0, "meta.json: 'joints." + key + "' " + what,
                     "joint_set \"collection\" needs the joints block mocast train writes; "
                     "re-create the checkpoint");
  }

  Status readFields(const nlohmann::json& j) {
    try {
      names_ = j.at("names").get<std::vector<std::string>>();
      parents_ = j.at("parents").get<std::vector<int>>();
      offsets_ = j.at("offsets_mm").get<std::vector<std::vector<double>>>();
      used_ = j.at("used").get<std::vector<std::string>>();
      twins_ = j.value("twins", std::vector<std::vector<std::string>>{});
    } catch (const nlohmann::json::exception& e) {
      return bad("names/parents/offsets_mm/used/twins",
                 std::string("are missing or of the wrong type (") + e.what() + ")");
    }
    return okStatus();
  }

  // Unique names, one parent and offset each, every parent before its child.
  Status checkTree() {
    const size_t n = names_.size();
    if (n < 2 || n > 4096) return bad("names", "must list 2 to 4096 joints");
    if (parents_.size() != n || offsets_.size() != n)
      return bad("parents", "and 'joints.offsets_mm' must have one entry per name (" +
                                std::to_string(n) + ")");
    for (size_t i = 0; i < n; ++i)
      if (names_[i].empty() || !index_.emplace(names_[i], int(i)).second)
        return bad("names", "has an empty or repeated name ('" + names_[i] + "')");
    if (parents_[0] != -1) return bad("parents", "must start with -1 (joint 0 is the root)");
    for (size_t i = 1; i < n; ++i)
      if (parents_[i] < 0 || parents_[i] >= int(i))
        return bad("parents", "entry " + std::to_string(i) + " (" + names_[i] +
                                  ") must name an earlier joint");
    return okStatus();
  }

  Result<std::vector<glm::dvec3>> readOffsets() const {
    std::vector<glm::dvec3> offsetsMm;
    for (size_t i = 0; i < offsets_.size(); ++i) {
      const std::vector<double>& o = offsets_[i];
      if (o.size() != 3 || !std::isfinite(o[0] + o[1] + o[2]))
        return bad("offsets_mm", "entry " + std::to_string(i) + " must be three finite numbers");
      offsetsMm.emplace_back(o[0], o[1], o[2]);
    }
    return offsetsMm;
  }

  Status find(const std::string& key, const std::string& name, int& out) const {
    auto it = index_.find(name);
    if (it == index_.end()) return bad(key, "names '" + name + "', which is not in joints.names");
    out = it->second;
    return okStatus();
  }

  Result<std::vector<int>> readUsed() {
    std::vector<int> usedIdx;
    for (const std::string& u : used_) {
      int k = 0;
      MOCAST_TRY(find("used", u, k));
      if (!usedSeen_.insert(k).second) return bad("used", "names '" + u + "' twice");
      usedIdx.push_back(k);
    }
    if (usedIdx.empty()) return bad("used", "must name at least one joint");
    return usedIdx;
  }

  // Each twin copies a used joint into one that is not used.
  Result<std::vector<std::pair<int, int>>> readTwins() const {
    std::vector<std::pair<int, int>> twinIdx;
    for (const auto& t : twins_) {
      if (t.size() != 2) return bad("twins", "entries must be [joint, the joint it copies]");
      int a = 0, b = 0;
      MOCAST_TRY(find("twins", t[0], a));
      MOCAST_TRY(find("twins", t[1], b));
      if (usedSeen_.count(a) || !usedSeen_.count(b))
        return bad("twins", "entry ['" + t[0] + "', '" + t[1] +
                                "'] must copy a used joint into one that is not used");
      twinIdx.push_back({a, b});
    }
    return twinIdx;
  }

  const std::string& path_;
  std::vector<std::string> names_, used_;
  std::vector<int> parents_;
  std::vector<std::vector<double>> offsets_;
  std::vector<std::vector<std::string>> twins_;
  std::map<std::string, int> index_;
  std::set<int> usedSeen_;
};

}  // namespace

Result<motion::JointSet> ownJointsFromJson(const nlohmann::json& j, const std::string& path) {
  return OwnJointsReader(path).read(j);
}

}  // namespace mocast::model
