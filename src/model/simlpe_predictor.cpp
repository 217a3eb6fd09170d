// The siMLPe predictor and its checkpoints (see simlpe_predictor.h).
#include "model/simlpe_predictor.h"

#include <algorithm>
#include <cstring>

#include <ATen/Parallel.h>
#include <torch/serialize.h>
#include <torch/torch.h>

namespace mocast::model {

namespace {
constexpr float kMetresPerMm = 0.001f;
}  // namespace

SimlpePredictor::SimlpePredictor(std::shared_ptr<const SimlpeNet> net, PredictorInfo info)
    : net_(std::move(net)), info_(std::move(info)) {
  info_.precision = Precision::Float32;
}

void SimlpePredictor::predictOne(const float* observed, float* future, Worker& w) const {
  const int inN = info_.spec.inputN, outN = info_.spec.outputN, n = info_.spec.nodeCount;
  const int stepN = net_->stepN();
  w.frames.resize(size_t(inN + outN) * n);
  for (size_t i = 0; i < size_t(inN) * n; ++i) w.frames[i] = observed[i] * kMetresPerMm;
  // Each call sees the 50 frames before the ones it predicts: observed ones first, then its own
  // earlier predictions (docs/models.md §12.3).
  for (int done = 0; done < outN; done += stepN) {
    const int rows = std::min(stepN, outN - done);
    net_->step(&w.frames[size_t(done) * n], &w.frames[size_t(inN + done) * n], rows, w.scratch);
  }
  for (size_t i = 0; i < size_t(outN) * n; ++i)
    future[i] = w.frames[size_t(inN) * n + i] / kMetresPerMm;
}

void SimlpePredictor::predictNodes(const float* observed, int batch, float* future) {
  const int inN = info_.spec.inputN, outN = info_.spec.outputN, n = info_.spec.nodeCount;
  const int teams = std::max(1, std::min(batch, at::get_num_threads()));
  while (int(workers_.size()) < teams) workers_.push_back({net_->makeScratch(), {}});
  at::parallel_for(0, teams, 1, [&](int64_t first, int64_t last) {
    for (int64_t team = first; team < last; ++team) {
      Worker& w = workers_[size_t(team)];
      for (int b = int(team * batch / teams); b < int((team + 1) * batch / teams); ++b)
        predictOne(observed + size_t(b) * inN * n, future + size_t(b) * outN * n, w);
    }
  });
}

Result<std::unique_ptr<SimlpePredictor>> loadSimlpePredictor(const std::string& checkpointDir,
                                                             const CheckpointMeta& meta) {
  std::string dir = resolveCheckpointFolder(checkpointDir);
  std::string weightsPath = dir + "/" + meta.weightsFile;
  MOCAST_ASSIGN_OR_RETURN(auto dict, readStateDict(weightsPath));
  MOCAST_ASSIGN_OR_RETURN(auto weights, simlpeWeightsFromStateDict(dict, meta.spec, weightsPath));
  PredictorInfo info = infoFromMeta(meta, checkpointDir);
  auto net = std::make_shared<const SimlpeNet>(weights, meta.spec.stepN);
  return std::make_unique<SimlpePredictor>(std::move(net), std::move(info));
}

std::string simlpeStateDictBytes(SimlpeWeights weights, bool half) {
  c10::Dict<std::string, at::Tensor> dict;
  for (const SimlpeTensor& t : simlpeTensors(weights)) {
    torch::Tensor v = torch::from_blob(t.values, t.shape, torch::kFloat32).clone();
    dict.insert(t.name, half ? v.to(torch::kFloat16) : v);
  }
  std::vector<char> bytes = torch::pickle_save(c10::IValue(dict));
  return std::string(bytes.begin(), bytes.end());
}

Status saveSimlpeCheckpoint(const std::string& dir, const SimlpeWeights& weights,
                            CheckpointMeta meta, bool half) {
  meta.weightsDtype = half ? "float16" : "float32";
  meta.parameters = parameterCount(meta.spec);
  std::map<std::string, std::string> files;
  files[meta.weightsFile] = simlpeStateDictBytes(weights, half);
  files["meta.json"] = metaToJson(meta).dump(2) + "\n";
  return writeCheckpointFolder(dir, files);
}

}  // namespace mocast::model
