// Joint maps (configs/jointmaps/*.json): which joints of a source skeleton (a BVH file's) stand
// for the joints of a model's dataset skeleton, so that a clip of any skeleton can be fed to a
// model of a shipped joint set. Names match case- and punctuation-insensitively, with aliases; a
// target can also sit at a fraction along a source bone where no single joint exists.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "base/result.h"
#include "motion/joint_set.h"
#include "motion/skeleton.h"

namespace mocast::motion {

// One target of a map: a dataset joint and where it is on the source skeleton.
struct MapTarget {
  int datasetJoint = -1;
  std::string targetName;             // as written in the file (datasetJointName)
  std::vector<std::string> names;     // aliases of the one source joint; empty when `along` is used
  std::vector<std::string> from, to;  // along: from + t × (to − from), each a list of aliases
  double t = 0.0;
};

struct JointMap {
  std::string name;  // file stem, e.g. "cgspeed-h36m-22"
  std::string path;
  std::string skeleton;  // which source skeleton it is written for (one line)
  std::string jointSet;  // "h36m-22" or "cmu-25"
  std::vector<MapTarget> targets;
};

// Lower case, letters and digits only: "Left_Up-Leg" and "leftupleg" are the same name.
std::string normalizeJointName(std::string_view name);

// The skeleton a joint set indexes (the dataset's, or a collection's own), and its joints' unique
// names ("Site" joints of H3.6M are called "<Parent>_Site").
const Skeleton& datasetSkeleton(const JointSet& set);
std::string datasetJointName(const JointSet& set, int joint);
int findDatasetJoint(const JointSet& set, std::string_view name);  // -1 when absent

// Dataset joints a map must place for the model: the root (the pelvis whose pose is removed) and
// every joint of non-zero length on the way from the root to a used joint. Zero-length joints
// sit on their parent.
std::vector<int> requiredTargets(const JointSet& set);
bool zeroLengthJoint(const JointSet& set, int joint);

Result<JointMap> parseJointMap(const std::string& path);
// Every *.json in `dir`, sorted by name.
Result<std::vector<JointMap>> loadJointMaps(const std::string& dir);

// A map resolved against one source skeleton.
struct MapBinding {
  JointMap map;
  JointSet set;
  struct Place {
    int joint = -1;          // a single source joint, or
    int from = -1, to = -1;  // a point along a source bone (t beyond 1 extends it), or
    double t = 0.0;
    int frame = -1;          // a fixed point in a source joint's frame: its rest offset from it
    glm::dvec3 offset{0.0};  // (file units, rest axes)
    bool resolved() const { return joint >= 0 || (from >= 0 && to >= 0) || frame >= 0; }
  };
  std::vector<Place> place;  // per dataset joint (skeletonJoints entries)
  // Per dataset joint: placed where the source has no joint of its own (between, beyond or
  // beside its joints), by a structure binding (structure_map.h). Empty for a shipped map.
  std::vector<bool> synthesized;
  std::vector<int> datasetOf;         // per source joint: the dataset joint it stands for, or -1
  std::vector<std::string> missing;   // required targets that did not resolve (target names)
  std::vector<std::string> unmapped;  // source joints (not end sites) that stand for no target
  int covered = 0;                    // required targets resolved
  int required = 0;

  bool complete() const { return missing.empty(); }
  std::string summary()
      const;  // "cgspeed-h36m-22: 23 of 23 model joints, 12 source joints unmapped"
};

MapBinding bindJointMap(const JointMap& map, const Skeleton& source);

// The map for `source` and `set`: the one named `forced` (map name) or, when empty, the complete
// map covering the most required joints. `clipPath` names the clip in errors; an error names the
// joints the model needs that the best map could not find.
Result<MapBinding> chooseJointMap(const std::vector<JointMap>& maps, const Skeleton& source,
                                  const JointSet& set, std::string_view forced,
                                  const std::string& clipPath);

}  // namespace mocast::motion
