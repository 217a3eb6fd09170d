// siMLPe as a Predictor (docs/models.md §12): positions in mm in and out, metres inside, and the
// window rolled until output_n frames are predicted, so callers still see one window in and the
// whole horizon out. Also its checkpoints: loading, and writing mocast's own weights.pt.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/checkpoint_meta.h"
#include "model/predictor.h"
#include "model/simlpe_net.h"

namespace mocast::model {

class SimlpePredictor final : public Predictor {
 public:
  SimlpePredictor(std::shared_ptr<const SimlpeNet> net, PredictorInfo info);
  const PredictorInfo& info() const override { return info_; }
  // Windows are independent: they are shared out over the calling thread's OpenMP team.
  void predictNodes(const float* observed, int batch, float* future) override;
  const SimlpeNet& net() const { return *net_; }

 private:
  struct Worker {
    SimlpeNet::Scratch scratch;
    std::vector<float> frames;  // input_n observed + the predicted frames, metres
  };
  // One window: inputN × nodes mm → outputN × nodes mm (docs/models.md §12.3).
  void predictOne(const float* observed, float* future, Worker& worker) const;

  std::shared_ptr<const SimlpeNet> net_;
  PredictorInfo info_;
  std::vector<Worker> workers_;  // one per thread of a call; kept between calls
};

// The predictor of a checkpoint folder whose meta.json says "arch": "simlpe". siMLPe computes in
// float32 whatever `precision` asks (info().precision says so).
Result<std::unique_ptr<SimlpePredictor>> loadSimlpePredictor(const std::string& checkpointDir,
                                                             const CheckpointMeta& meta);

// The weights as a PyTorch-readable zip (torch::pickle_save of a name → tensor dict, today's
// names), float16 where `half`.
std::string simlpeStateDictBytes(SimlpeWeights weights, bool half);

// Writes meta.json + weights.pt as one atomic folder.
Status saveSimlpeCheckpoint(const std::string& dir, const SimlpeWeights& weights,
                            CheckpointMeta meta, bool half);

}  // namespace mocast::model
