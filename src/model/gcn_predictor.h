// The GCN side of the Predictor interface: building a net from a checkpoint's meta, moving
// weights between a net and a state dict (with every check a user needs explained), and a
// Predictor that runs DCT → net → IDCT for whole batches of windows.
#pragma once

#include <memory>
#include <string>

#include <torch/types.h>

#include "model/checkpoint_meta.h"
#include "model/gcn_modules.h"
#include "model/predictor.h"
#include "model/state_dict.h"

namespace mocast::model {

// Copies a state dict into `net`, checking that every name exists with the right shape and that
// no value is NaN or infinite. `path` names the file in errors.
Status applyStateDict(GcnNet& net, const StateDict& weights, const std::string& path);

// The net's parameters and buffers as a PyTorch-readable zip (torch::pickle_save of a dict).
std::string stateDictBytes(GcnNet& net, bool half);

// Writes meta.json + weights.pt as one atomic folder.
Status saveCheckpoint(const std::string& dir, GcnNet& net, CheckpointMeta meta, bool half,
                      const std::map<std::string, std::string>& extraFiles = {});

// DCT and IDCT matrices for a window (float32 tensors).
struct DctBasis {
  torch::Tensor forward;  // [T, dct_n]: padded [.., T] @ forward → coefficients
  torch::Tensor inverse;  // [dct_n, T]: coefficients @ inverse → trajectory
  static DctBasis make(int seqLen, int dctN);
};

// Padded window [B, T, nodes] → coefficients in node-major [N, B, dct_n].
torch::Tensor toCoefficients(const torch::Tensor& paddedWindows, const DctBasis& dct);
// Coefficients [N, B, dct_n] → trajectories [B, T, N].
torch::Tensor toTrajectories(const torch::Tensor& coefficients, const DctBasis& dct);
// Observed [B, inputN, N] → padded [B, inputN + outputN, N]: the last frame repeated, or the last
// step carried on (ObservedPadding).
torch::Tensor padObserved(const torch::Tensor& observed, int outputN, ObservedPadding padding);

class GcnPredictor final : public Predictor {
 public:
  // Puts the net in eval mode and prepares it for info.precision (resolved into info()).
  GcnPredictor(std::shared_ptr<GcnNet> net, PredictorInfo info);
  void setPrecision(Precision precision);
  const PredictorInfo& info() const override { return info_; }
  void predictNodes(const float* observed, int batch, float* future) override;
  GcnNet& net() { return *net_; }

 private:
  std::shared_ptr<GcnNet> net_;
  PredictorInfo info_;
  DctBasis dct_;
};

// `precision` Auto is resolved for this CPU (precision.h).
Result<std::unique_ptr<GcnPredictor>> loadGcnPredictor(const std::string& checkpointDir,
                                                       Precision precision = Precision::Float32);

}  // namespace mocast::model
