// Joint maps: parsing, dataset joint names, binding to a source skeleton and auto-detection (see
// joint_map.h).
#include "motion/joint_map.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "base/file_io.h"
#include "base/json_text.h"
#include "motion/dataset_skeletons.h"

namespace mocast::motion {

namespace {

// Below this a dataset bone counts as zero length (H3.6M's Spine is 0.1 mm from the hips).
constexpr double kZeroBoneMm = 1.0;

// Line and column of the first occurrence of `"key"` in `text`, for error messages.
Result<std::vector<std::string>> nameList(const nlohmann::json& v, const std::string& path,
                                          const std::string& text, const std::string& key) {
  std::vector<std::string> out;
  if (v.is_string())
    out.push_back(v.get<std::string>());
  else if (v.is_array())
    for (const auto& e : v)
      if (e.is_string()) out.push_back(e.get<std::string>());
  if (out.empty() || out.size() != (v.is_array() ? v.size() : 1)) {
    const TextPlace at = placeOfKey(text, key);
    return makeError(path, at.line, at.col,
                     "target '" + key + "' needs a joint name or a list of names",
                     "e.g. \"" + key + "\": [\"LeftUpLeg\", \"lhip\"]");
  }
  return out;
}

int findSource(const Skeleton& s, const std::vector<std::string>& aliases) {
  for (const std::string& a : aliases) {
    std::string want = normalizeJointName(a);
    for (int i = 0; i < s.jointCount(); ++i)
      if (normalizeJointName(s.joints[i].name) == want) return i;
  }
  return -1;
}

}  // namespace

std::string normalizeJointName(std::string_view name) {
  std::string out;
  for (char c : name)
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

const Skeleton& datasetSkeleton(const JointSet& set) {
  static const Skeleton h36m = h36mSkeleton(), cmu = cmuSkeleton();
  if (set.own) return *set.own;
  return set.skeleton == Format::Cmu ? cmu : h36m;
}

std::string datasetJointName(const JointSet& set, int joint) {
  const Skeleton& s = datasetSkeleton(set);
  const Joint& j = s.joints[size_t(joint)];
  if (j.name == "Site" && j.parent >= 0) return s.joints[size_t(j.parent)].name + "_Site";
  return j.name;
}

int findDatasetJoint(const JointSet& set, std::string_view name) {
  for (int j = 0; j < set.skeletonJoints; ++j)
    if (datasetJointName(set, j) == name) return j;
  return -1;
}

bool zeroLengthJoint(const JointSet& set, int joint) {
  return glm::length(datasetSkeleton(set).joints[size_t(joint)].offset) < kZeroBoneMm;
}

std::vector<int> requiredTargets(const JointSet& set) {
  const Skeleton& s = datasetSkeleton(set);
  std::vector<bool> need(size_t(set.skeletonJoints), false);
  for (int u : set.used)
    for (int j = u; j >= 0; j = s.joints[size_t(j)].parent)
      if (s.joints[size_t(j)].parent < 0 || !zeroLengthJoint(set, j)) need[size_t(j)] = true;
  std::vector<int> out;
  for (int j = 0; j < set.skeletonJoints; ++j)
    if (need[size_t(j)]) out.push_back(j);
  return out;
}

Result<JointMap> parseJointMap(const std::string& path) {
  MOCAST_ASSIGN_OR_RETURN(auto text, readWholeFile(path, size_t(1) << 20));
  MOCAST_ASSIGN_OR_RETURN(auto doc, parseJsonText(path, text, "this joint map",
                                                  "see configs/jointmaps/*.json for the layout"));
  JointMap m;
  m.path = path;
  m.name = std::filesystem::path(path).stem().string();
  if (!doc.is_object() || !doc.contains("joint_set") || !doc["joint_set"].is_string() ||
      !doc.contains("targets") || !doc["targets"].is_object())
    return makeError(path, 1, 1, "a joint map needs \"joint_set\" and an object \"targets\"",
                     "see configs/jointmaps/cgspeed-h36m-22.json");
  m.jointSet = doc["joint_set"].get<std::string>();
  m.skeleton = doc.value("skeleton", "");
  auto set = findJointSet(m.jointSet);
  if (!set) {
    const TextPlace at = placeOfKey(text, "joint_set");
    return makeError(path, at.line, at.col, "unknown joint set '" + m.jointSet + "'",
                     "use one of h36m-22, cmu-25");
  }
  for (const auto& [key, value] : doc["targets"].items()) {
    MapTarget t;
    t.targetName = key;
    t.datasetJoint = findDatasetJoint(*set, key);
    if (t.datasetJoint < 0) {
      const TextPlace at = placeOfKey(text, key);
      return makeError(path, at.line, at.col, "'" + key + "' is not a joint of " + m.jointSet,
                       "targets are dataset joint names, e.g. LeftUpLeg, Head_Site");
    }
    if (value.is_object()) {
      if (!value.contains("from") || !value.contains("to") || !value.contains("t") ||
          !value["t"].is_number()) {
        const TextPlace at = placeOfKey(text, key);
        return makeError(path, at.line, at.col,
                         "target '" + key + "' along a bone needs from, to and t",
                         "e.g. {\"from\": \"Foot_L\", \"to\": \"Toes_L\", \"t\": 1.5}");
      }
      MOCAST_ASSIGN_OR_RETURN(auto from, nameList(value["from"], path, text, key));
      MOCAST_ASSIGN_OR_RETURN(auto to, nameList(value["to"], path, text, key));
      t.from = std::move(from), t.to = std::move(to), t.t = value["t"].get<double>();
    } else {
      MOCAST_ASSIGN_OR_RETURN(auto names, nameList(value, path, text, key));
      t.names = std::move(names);
    }
    m.targets.push_back(std::move(t));
  }
  return m;
}

Result<std::vector<JointMap>> loadJointMaps(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  if (ec || files.empty())
    return makeError(dir, 0, 0, "no joint maps found in this folder",
                     "joint maps live in configs/jointmaps; set MOCAST_HOME to the mocast folder");
  std::sort(files.begin(), files.end());
  std::vector<JointMap> maps;
  for (const std::string& f : files) {
    MOCAST_ASSIGN_OR_RETURN(auto m, parseJointMap(f));
    maps.push_back(std::move(m));
  }
  return maps;
}

MapBinding bindJointMap(const JointMap& map, const Skeleton& source) {
  MapBinding b;
  b.map = map;
  b.set = *findJointSet(map.jointSet);
  b.place.assign(size_t(b.set.skeletonJoints), {});
  b.datasetOf.assign(size_t(source.jointCount()), -1);
  for (const MapTarget& t : map.targets) {
    MapBinding::Place& p = b.place[size_t(t.datasetJoint)];
    if (!t.names.empty()) {
      p.joint = findSource(source, t.names);
      // A source joint named by several targets (H3.6M's Neck and its shoulder twins) stands
      // for a used one, so that its prediction is the model's own.
      int& of = p.joint >= 0 ? b.datasetOf[size_t(p.joint)] : p.joint;
      if (p.joint >= 0 && (of < 0 || (!b.set.isUsed(of) && b.set.isUsed(t.datasetJoint))))
        of = t.datasetJoint;
    } else {
      p.from = findSource(source, t.from), p.to = findSource(source, t.to), p.t = t.t;
    }
  }
  std::vector<int> required = requiredTargets(b.set);
  b.required = int(required.size());
  for (int j : required) {
    if (b.place[size_t(j)].resolved())
      ++b.covered;
    else
      b.missing.push_back(datasetJointName(b.set, j));
  }
  for (int i = 0; i < source.jointCount(); ++i)
    if (b.datasetOf[size_t(i)] < 0 && !source.joints[size_t(i)].endSite)
      b.unmapped.push_back(source.joints[size_t(i)].name);
  return b;
}

std::string MapBinding::summary() const {
  return map.name + ": " + std::to_string(covered) + " of " + std::to_string(required) +
         " model joints, " + std::to_string(unmapped.size()) + " source joints unmapped";
}

Result<MapBinding> chooseJointMap(const std::vector<JointMap>& maps, const Skeleton& source,
                                  const JointSet& set, std::string_view forced,
                                  const std::string& clipPath) {
  std::vector<MapBinding> candidates;
  std::string names;
  for (const JointMap& m : maps) {
    if (m.jointSet != set.name) continue;
    names += (names.empty() ? "" : ", ") + m.name;
    if (forced.empty() || m.name == forced) candidates.push_back(bindJointMap(m, source));
  }
  if (candidates.empty())
    return makeError(clipPath, 0, 0,
                     forced.empty() ? "no joint map targets " + set.name
                                    : "no joint map '" + std::string(forced) + "' for " + set.name,
                     "maps for " + set.name + ": " + (names.empty() ? "none" : names));
  // Most required joints first, then most targets placed, then fewest source joints left over.
  auto better = [](const MapBinding& a, const MapBinding& b) {
    if (a.covered != b.covered) return a.covered > b.covered;
    return a.unmapped.size() < b.unmapped.size();
  };
  std::stable_sort(candidates.begin(), candidates.end(), better);
  MapBinding& best = candidates.front();
  if (!best.complete()) {
    std::string missing;
    for (const std::string& m : best.missing) missing += (missing.empty() ? "" : ", ") + m;
    return makeError(clipPath, 0, 0,
                     "no joint map covers this skeleton for " + set.name + ": the closest, " +
                         best.map.name + ", finds " + std::to_string(best.covered) + " of " +
                         std::to_string(best.required) + " joints the model needs; missing " +
                         missing,
                     "write a map in configs/jointmaps naming this skeleton's joints for those "
                     "targets, or pick one with --map NAME");
  }
  return std::move(best);
}

}  // namespace mocast::motion
