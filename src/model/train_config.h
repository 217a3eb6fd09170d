// Training configuration: every setting has one definition here with its default and its JSON
// key (configs/train/*.json); `mocast train` flags override a few of them. Defaults follow
// LearnTrajDep's schedule (docs/models.md §1.5, §4.3).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/result.h"
#include "model/dataset.h"
#include "model/model_spec.h"

namespace mocast::model {

struct TrainConfig {
  std::string name;  // "name": also the checkpoint's name; contains the arch
  ModelSpec spec;    // "arch", "preset" or "input_n"/"output_n"/"dct_n", "hidden", ...
  Dataset dataset = Dataset::H36m;  // "dataset": "h36m" | "cmu" | "bvh"
  std::string dataDir;              // "data_dir", relative to the config file's folder
  // BVH collections ("dataset": "bvh"): data_dir is a folder of .bvh files sharing a skeleton,
  // "joint_set" a shipped set reached through a joint map or "collection" (the first training
  // file's own joints, spec.nodeCount 0 until the trainer reads it), splits are file names in
  // data_dir.
  std::string jointMap;                      // "joint_map": a map name; "" picks the best one
  std::vector<std::string> trainFiles;       // "train_files"
  std::vector<std::string> validationFiles;  // "validation_files": none = holdout_fraction
  std::vector<std::string> testFiles;        // "test_files"
  double lr = 5e-4;                          // "lr"
  int lrDecayEvery = 2;                      // "lr_decay_every" (epochs)
  double lrGamma = 0.96;                     // "lr_gamma"
  double maxNorm = 1.0;                      // "max_norm": gradient clip
  double weightDecay = 0;                    // "weight_decay": Adam's L2 term (LTD: 0)
  // "weight_average_decay": validate, test and keep an exponential moving average of the
  // weights with this decay per step (weight_average.h); 0 = the weights themselves (LTD).
  double weightAverageDecay = 0;
  // "att_init": "uniform" (LTD: the adjacency from U(±1/sqrt(out)) like the weights) or
  // "identity" (the same plus the identity, so every layer starts close to a per-node map).
  bool attIdentityInit = false;
  int batchSize = 16;                             // "batch_size"
  int epochs = 50;                                // "epochs"
  std::uint64_t seed = 1;                         // "seed"
  int threads = 2;                                // "threads": LibTorch intra-op threads
  std::vector<int> trainSubjects{1, 6, 7, 8, 9};  // "train_subjects" (H3.6M)
  std::vector<int> validationSubjects{11};        // "validation_subjects" (H3.6M)
  int testSubject = 5;                            // "test_subject" (H3.6M)
  double holdoutFraction = 0.1;  // "holdout_fraction": validation from the end of each training
                                 // file when no validation subject is present (CMU: only when
                                 // the config names it, as LTD's CMU schedule validates nothing)
  int maxTrainWindows = 0;       // "max_train_windows": 0 = all windows each epoch
  // "mirror": also train on every training window mirrored left to right (node_mirror.h); the
  // pool doubles, validation and test stay as they are. Off in LearnTrajDep.
  bool mirror = false;
  // "slowed": also train on every training file played slower, at each of these fractions of
  // its speed (resampled between frames, docs/models.md §4.1), so that slow motion is as common
  // as it is in the clips users bring. Validation and test stay as they are. Off in LearnTrajDep.
  std::vector<double> slowed;
  // "frame_step": every k-th frame of the H3.6M or CMU files (LTD: 2; CMU 5 is 24 Hz).
  int frameStep = motion::kDatasetFrameStep;
  int validationStride = 1;  // "validation_stride": take every k-th validation window
  bool halfWeights = false;  // "half_weights": store the final weights as float16
  // "init_weights": a checkpoint folder (relative to the config file's folder) of the same
  // architecture and shape whose weights start the training instead of random ones: a
  // fine-tune. "" = random.
  std::string initWeights;
  nlohmann::json source;  // the config as read
};

// Reads a config file; relative data_dir is resolved against the file's folder.
Result<TrainConfig> readTrainConfig(const std::string& path);
// `text`: the file `j` was parsed from, where there is one, so that a refused key is reported at
// its line.
Result<TrainConfig> trainConfigFromJson(const nlohmann::json& j, const std::string& path,
                                        const std::string& baseDir, std::string_view text = {});

}  // namespace mocast::model
