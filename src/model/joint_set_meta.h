// meta.json's "joints": a collection's own joint set (joint_set "collection") written in full —
// names, parents, rest offsets in mm, used joints and twins — so that a checkpoint trained on a
// BVH collection loads, predicts and is checked against a clip without its training folder.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "base/result.h"
#include "motion/joint_set.h"

namespace mocast::model {

nlohmann::json ownJointsToJson(const motion::JointSet& set);
// Checks every field (one root first, parents before children, unique names, used and twins
// naming joints of the set); errors point at `path` (meta.json) and name the key.
Result<motion::JointSet> ownJointsFromJson(const nlohmann::json& j, const std::string& path);

}  // namespace mocast::model
