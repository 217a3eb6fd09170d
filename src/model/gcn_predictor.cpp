// Checkpoint weights and the GCN predictor (see gcn_predictor.h).
#include "model/gcn_predictor.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <torch/serialize.h>
#include <torch/torch.h>

#include "model/dct.h"

namespace mocast::model {

namespace {
std::string shapeText(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}
}  // namespace

Status applyStateDict(GcnNet& net, const StateDict& weights, const std::string& path) {
  const char* hint = "the weights do not belong to this architecture; check --arch and --preset";
  std::set<std::string> used;
  torch::NoGradGuard guard;
  auto copyInto = [&](const std::string& name, torch::Tensor& target, bool optional) -> Status {
    const TensorData* t = weights.find(name);
    if (!t) {
      if (optional) return okStatus();
      return makeError(path, 0, 0,
                       "weights lack '" + name + "' (" + std::to_string(weights.tensors.size()) +
                           " tensors in the file, layout " + weights.layout + ")",
                       hint);
    }
    used.insert(name);
    std::vector<int64_t> want(target.sizes().begin(), target.sizes().end());
    if (t->shape != want)
      return makeError(
          path, 0, 0,
          "'" + name + "' has shape " + shapeText(t->shape) + ", expected " + shapeText(want),
          hint);
    for (double v : t->values)
      if (!std::isfinite(v))
        return makeError(path, 0, 0, "'" + name + "' holds NaN or infinite values",
                         "the training run diverged; use an earlier checkpoint");
    std::vector<double> values = t->values;
    auto src = torch::from_blob(values.data(), {int64_t(values.size())}, torch::kFloat64);
    target.copy_(src.view(target.sizes()).to(target.dtype()));
    return okStatus();
  };
  for (auto& p : net.named_parameters()) MOCAST_TRY(copyInto(p.key(), p.value(), false));
  for (auto& b : net.named_buffers()) {
    bool optional =
        b.key().size() > 20 && b.key().rfind("num_batches_tracked") == b.key().size() - 19;
    MOCAST_TRY(copyInto(b.key(), b.value(), optional));
  }
  std::vector<std::string> extra;
  for (const TensorData& t : weights.tensors)
    if (!used.count(t.name)) extra.push_back(t.name);
  if (!extra.empty())
    return makeError(path, 0, 0,
                     "weights hold " + std::to_string(extra.size()) +
                         " tensors this architecture does not have, e.g. '" + extra[0] + "'",
                     hint);
  return okStatus();
}

// Float16 reaches only 65504. BatchNorm's running variance of DCT coefficients in mm can pass
// that (the CMU LTD run's bn1 reached 3e5), so a tensor beyond the range stays float32; loading
// reads either dtype.
std::string stateDictBytes(GcnNet& net, bool half) {
  constexpr double kFloat16Max = 65504.0;
  c10::Dict<std::string, at::Tensor> dict;
  auto put = [&](const std::string& name, const torch::Tensor& t) {
    torch::Tensor v = t.detach().contiguous().clone();
    if (half && v.is_floating_point() && v.numel() > 0 &&
        v.abs().max().item<double>() <= kFloat16Max)
      v = v.to(torch::kFloat16);
    dict.insert(name, v);
  };
  for (const auto& p : net.named_parameters()) put(p.key(), p.value());
  for (const auto& b : net.named_buffers()) put(b.key(), b.value());
  std::vector<char> bytes = torch::pickle_save(c10::IValue(dict));
  return std::string(bytes.begin(), bytes.end());
}

Status saveCheckpoint(const std::string& dir, GcnNet& net, CheckpointMeta meta, bool half,
                      const std::map<std::string, std::string>& extraFiles) {
  meta.weightsDtype = half ? "float16" : "float32";
  meta.parameters = parameterCount(meta.spec);
  std::map<std::string, std::string> files = extraFiles;
  files[meta.weightsFile] = stateDictBytes(net, half);
  files["meta.json"] = metaToJson(meta).dump(2) + "\n";
  return writeCheckpointFolder(dir, files);
}

DctBasis DctBasis::make(int seqLen, int dctN) {
  std::vector<double> d = dctMatrix(seqLen);
  auto full = torch::from_blob(d.data(), {seqLen, seqLen}, torch::kFloat64).clone();
  DctBasis b;
  auto rows = full.slice(0, 0, dctN);                     // [dct, T]
  b.forward = rows.t().contiguous().to(torch::kFloat32);  // [T, dct]
  b.inverse = rows.contiguous().to(torch::kFloat32);      // IDCT = D^T, so [dct, T]
  return b;
}

torch::Tensor padObserved(const torch::Tensor& observed, int outputN, ObservedPadding padding) {
  int64_t inN = observed.size(1);
  auto last = observed.select(1, inN - 1)
                  .unsqueeze(1)
                  .expand({observed.size(0), outputN, observed.size(2)});
  if (padding == ObservedPadding::LastFrame || inN < 2) return torch::cat({observed, last}, 1);
  // Frame inN - 1 + k is the last frame plus paddingSteps(k) last steps, k = 1..outputN.
  auto step = (observed.select(1, inN - 1) - observed.select(1, inN - 2)).unsqueeze(1);
  std::vector<float> steps;
  for (int k = 1; k <= outputN; ++k) steps.push_back(float(paddingSteps(padding, k)));
  auto k = torch::tensor(steps, observed.options()).view({1, outputN, 1});
  return torch::cat({observed, last + k * step}, 1);
}

torch::Tensor toCoefficients(const torch::Tensor& padded, const DctBasis& dct) {
  // [B, T, N] → [N, B, T] @ [T, dct] → [N, B, dct]
  return torch::matmul(padded.permute({2, 0, 1}), dct.forward).contiguous();
}

torch::Tensor toTrajectories(const torch::Tensor& coefficients, const DctBasis& dct) {
  // [N, B, dct] @ [dct, T] → [N, B, T] → [B, T, N]
  return torch::matmul(coefficients, dct.inverse).permute({1, 2, 0});
}

GcnPredictor::GcnPredictor(std::shared_ptr<GcnNet> net, PredictorInfo info)
    : net_(std::move(net)),
      info_(std::move(info)),
      dct_(DctBasis::make(info_.spec.seqLen(), info_.spec.dctN)) {
  net_->eval();
  setPrecision(info_.precision);
}

void GcnPredictor::setPrecision(Precision precision) {
  net_->prepareForInference(precision);
  info_.precision = net_->inferencePrecision();
}

// Windows per forward. A layer's activations for 32 windows stay near the cores; 256 windows ran
// slower per window than 32 on one thread (bench model, the rolling rows).
constexpr int kWindowsPerForward = 32;

void GcnPredictor::predictNodes(const float* observed, int batch, float* future) {
  torch::NoGradGuard guard;
  const int inN = info_.spec.inputN, outN = info_.spec.outputN, n = info_.spec.nodeCount;
  for (int first = 0; first < batch; first += kWindowsPerForward) {
    const int count = std::min(kWindowsPerForward, batch - first);
    auto obs = torch::from_blob(const_cast<float*>(observed) + size_t(first) * inN * n,
                                {count, inN, n}, torch::kFloat32);
    auto traj = toTrajectories(
        net_->forward(toCoefficients(padObserved(obs, outN, info_.spec.padding), dct_)), dct_);
    auto out = traj.slice(1, inN, inN + outN).contiguous();
    std::memcpy(future + size_t(first) * outN * n, out.data_ptr<float>(),
                sizeof(float) * size_t(count) * outN * n);
  }
}

Result<std::unique_ptr<GcnPredictor>> loadGcnPredictor(const std::string& checkpointDir,
                                                       Precision precision) {
  MOCAST_ASSIGN_OR_RETURN(auto meta, readMeta(checkpointDir));
  std::string dir = resolveCheckpointFolder(checkpointDir);
  std::string weightsPath = dir + "/" + meta.weightsFile;
  MOCAST_ASSIGN_OR_RETURN(auto weights, readStateDict(weightsPath));
  auto net = makeNet(meta.spec);
  MOCAST_TRY(applyStateDict(*net, weights, weightsPath));
  PredictorInfo info = infoFromMeta(meta, checkpointDir);
  info.precision = precision;  // resolved by the predictor
  return std::make_unique<GcnPredictor>(net, std::move(info));
}

}  // namespace mocast::model
