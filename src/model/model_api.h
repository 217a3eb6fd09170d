// The door between the LibTorch-free program and the mocast_model plugin (libmocast_model.so).
// The app loads the plugin with dlopen only when a command needs a GCN, so `mocast info`, the
// viewer's first frame and every test that needs no LibTorch skip its start-up.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "base/result.h"
#include "model/predictor.h"

namespace mocast::model {

struct TrainRequest {
  std::string configPath;
  std::string outDir;        // default runs/<name>
  int epochs = 0;            // > 0 overrides the config
  int threads = 0;           // > 0 overrides the config
  std::string resumeDir;     // continue from this checkpoint folder
  std::string commandLine;   // recorded in meta.json
  bool json = false;         // one JSON line per epoch on stdout
  std::string jointMapsDir;  // the joint maps a BVH-collection config's map is found among
};

struct TrainOutcome {
  std::string outDir;        // the checkpoint folder
  int epochsDone = 0;        // complete epochs in it
  bool interrupted = false;  // stopped by SIGINT/SIGTERM before the last epoch
};

struct ImportRequest {
  std::string arch;    // "ltd" | "dense" | "simlpe"
  std::string preset;  // a name of kPresets; "" for the arch's own (defaultPreset)
  std::string file;
  // A JSON object recorded as meta.json's "source" (repository, commit, file, licence, training
  // data); its "sha256", when given, must be the file's.
  std::string provenanceFile;
  std::string outDir;
  std::string name;  // default: <arch>-<preset>-imported
  bool half = false;
  std::string commandLine;
};

class ModelApi {
 public:
  virtual ~ModelApi() = default;
  virtual Result<std::unique_ptr<Predictor>> loadPredictor(const std::string& checkpointDir,
                                                           Precision precision) = 0;
  // Prints progress on stderr (and JSON lines on stdout when asked).
  virtual Result<TrainOutcome> train(const TrainRequest& request) = 0;
  virtual Status importPytorch(const ImportRequest& request) = 0;
  // Copies a checkpoint's meta.json and weights (optionally as float16) to `outDir`.
  virtual Status packCheckpoint(const std::string& inDir, const std::string& outDir, bool half) = 0;
  virtual void setThreads(int threads) = 0;
  // The cores the predictions made from the calling thread may use (model/thread_budget.h).
  virtual void useThreadsOnThisThread(int threads) = 0;
  // Frees the blocks LibTorch tensors left for reuse (model/tensor_cache.h); returns the bytes.
  virtual std::size_t releaseCachedMemory() = 0;
};

}  // namespace mocast::model

// The plugin's one exported symbol.
extern "C" mocast::model::ModelApi* mocast_model_api_v1();
