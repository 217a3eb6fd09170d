// A checkpoint is a folder: `weights.pt` (a name → tensor dict that PyTorch's torch.load reads)
// and `meta.json` (what the model is, what it was trained on and how well it did). This file
// reads, writes and checks meta.json; it needs no LibTorch.
#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "base/result.h"
#include "model/model_spec.h"
#include "motion/joint_set.h"

namespace mocast::model {

inline constexpr const char* kCheckpointMagic = "mocast-checkpoint";
inline constexpr int kCheckpointVersion = 1;

struct CheckpointMeta {
  std::string name;  // e.g. "ltd-cmu-3d-10-25"; contains the architecture
  ModelSpec spec;
  // The set spec.jointSet names, resolved on reading. Written out only for a collection's own set
  // ("joints", joint_set_meta.h), which must be filled in; a shipped set is known by its name.
  motion::JointSet jointSet;
  std::string dataset = "h36m";   // "h36m", "cmu" or "bvh"
  std::string skeleton = "h36m";  // the skeleton the joint set indexes ("bvh": its own)
  int skeletonJoints = 32;
  std::string units = "mm";
  double fps = 25.0;
  int frameStep = motion::kDatasetFrameStep;  // every frameStep-th frame of the dataset files
  std::string fpsConvention =
      "every second frame of the 50 Hz files, labelled 40 ms apart (LearnTrajDep)";
  long long parameters = 0;
  std::string weightsFile = "weights.pt";
  std::string weightsDtype = "float32";
  // Where imported weights came from (repository, commit, file, sha256, licence, training data);
  // written only when not empty.
  nlohmann::json source = nlohmann::json::object();
  nlohmann::json training = nlohmann::json::object();    // command, epochs, wall time, errors, git
  nlohmann::json evaluation = nlohmann::json::object();  // the eval table at the end of training
};

nlohmann::json metaToJson(const CheckpointMeta& meta);
// Checks magic, version and every field; errors point at meta.json.
Result<CheckpointMeta> metaFromJson(const nlohmann::json& j, const std::string& path);
Result<CheckpointMeta> readMeta(const std::string& checkpointDir);

// Writes `files` (name → bytes) as the folder `dir`, atomically: a sibling temporary folder is
// filled and then swapped in, so an interrupted write leaves the previous checkpoint intact.
Status writeCheckpointFolder(const std::string& dir,
                             const std::map<std::string, std::string>& files);

// Where a checkpoint folder really is: `dir`, or the previous copy kept by an interrupted swap.
std::string resolveCheckpointFolder(const std::string& dir);

}  // namespace mocast::model
