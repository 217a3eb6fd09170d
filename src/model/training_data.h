// What `mocast train` learns from: the training sequences as node vectors, the windows over them
// (training and validation), and batches copied out of them. H3.6M subjects, CMU's train folder
// or the files of a BVH collection (docs/models.md §4.1).
#pragma once

#include <string>
#include <vector>

#include "base/result.h"
#include "model/train_config.h"
#include "motion/joint_map.h"
#include "motion/joint_set.h"

namespace mocast::model {

// One sequence as frames × nodeCount floats (the used joints' x, y, z in mm).
struct NodeSequence {
  std::vector<float> nodes;
  int frames = 0;
};

// A window: seqLen frames of one sequence from `start`.
struct Window {
  int sequence, start;
};

struct TrainData {
  // Training files first, then validation files, then the training files mirrored ("mirror"),
  // then the training parts of all those played slower ("slowed", one speed after another).
  std::vector<NodeSequence> sequences;
  std::vector<Window> train, validation;
  std::string validationKind;  // "subjects S11", "the last 10% of each training file", ...
  int trainFiles = 0, validationFiles = 0;
  std::vector<std::string> notes;  // e.g. a listed subject that is not in the data folder
  std::string mapUsed;             // BVH collections: the joint map every file went through
};

// Every file a BVH collection's splits name is in its folder.
Status checkBvhSplits(const TrainConfig& config);

// The sequences and windows `config` names, seen as `set`'s nodes; BVH collections go through
// `maps` (config.jointMap, or the best one for the first file).
Result<TrainData> loadTrainData(const TrainConfig& config,
                                const std::vector<motion::JointMap>& maps,
                                const motion::JointSet& set);

// Copies windows[from, from + batch) into `out` as [batch][seqLen][nodeCount].
void fillBatch(const TrainData& data, const std::vector<Window>& windows, size_t from, int batch,
               int seqLen, int nodeCount, float* out);

}  // namespace mocast::model
