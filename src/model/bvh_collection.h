// A folder of BVH files that share a skeleton, used as a dataset: each file is seen through a
// joint map (or, for a collection's own joint set, by joint name) the way prediction sees a clip
// (motion::MappedMotion, docs/data.md §5) and sampled at the joint set's training rate, so
// training, eval and the viewer feed models the same poses.
#pragma once

#include <string>
#include <vector>

#include "model/dataset.h"
#include "model/protocol.h"
#include "motion/joint_map.h"

namespace mocast::model {

// The *.bvh file names in `folder`, sorted; an error when it is not a folder or holds none.
Result<std::vector<std::string>> listBvhFolder(const std::string& folder);

// The joint set "collection" of a collection: `file`'s (in `folder`) own joints.
Result<motion::JointSet> collectionJointSet(const std::string& folder, const std::string& file);

// `files` (names in `folder`) as dataset sequences of `set`'s skeleton (all skeletonJoints, mm,
// root removed). Every file must have the first one's hierarchy; the map is `map` or, when
// empty, the best one for the first file; an own set (set.own) binds by name and ignores maps.
// `mapUsed` gets the map's name (motion::kByNameBinding for an own set).
Result<LoadedSplit> loadBvhSplit(const std::string& folder, const std::vector<std::string>& files,
                                 const motion::JointSet& set,
                                 const std::vector<motion::JointMap>& maps, const std::string& map,
                                 std::string* mapUsed = nullptr);

// The test windows of a BVH collection: 8 per file, drawn as for CMU (docs/models.md §7), one
// "action" per file (its stem).
Result<TestSet> buildBvhTestSet(const std::string& folder, const std::vector<std::string>& files,
                                const motion::JointSet& set,
                                const std::vector<motion::JointMap>& maps, const std::string& map,
                                int inputN);

}  // namespace mocast::model
