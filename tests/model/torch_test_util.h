// LibTorch helpers for test_model_torch: the PyTorch reference fixtures (generated once per
// process by tests/reference/gcn_reference.py), tensors from the files PyTorch saved, model
// specs from the fixtures' spec.json, and real CMU training windows.
#pragma once

#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <torch/torch.h>
#include <nlohmann/json.hpp>

#include "model/dataset.h"
#include "model/gcn_modules.h"
#include "model/gcn_predictor.h"
#include "model_test_util.h"
#include "motion/joint_set.h"

namespace mocast::testing {

// OUTDIR of `gcn_reference.py fixtures OUTDIR` (counts.json, cases/, checkpoints/), made once.
inline const std::string& gcnFixtures() {
  static const std::string dir = [] {
    std::string d = scratchDir("gcn-reference");
    ProcessResult r =
        runProcess(std::string(kPython) + " " + shellQuote(referenceScript("gcn_reference.py")) +
                   " fixtures " + shellQuote(d));
    if (r.status != 0) ADD_FAILURE() << "gcn_reference.py fixtures failed:\n" << r.err;
    return d;
  }();
  return dir;
}

inline torch::Tensor toTensor(const model::TensorData& t) {
  std::vector<double> values = t.values;
  return torch::from_blob(values.data(), {std::int64_t(values.size())}, torch::kFloat64)
      .clone()
      .view(t.shape)
      .to(torch::kFloat32);
}

inline torch::Tensor tensorNamed(const std::map<std::string, model::TensorData>& m,
                                 const std::string& name) {
  auto it = m.find(name);
  if (it == m.end()) {
    ADD_FAILURE() << "no tensor '" << name << "'";
    return torch::zeros({1});
  }
  return toTensor(it->second);
}

inline double maxAbs(const torch::Tensor& t) {
  return t.abs().max().item<double>();
}
// One float32 unit in the last place at the magnitude `scale` (2^-23 relative).
inline double float32Ulp(double scale) {
  return std::ldexp(1.0, std::ilogb(std::max(scale, 1e-30)) - 23);
}
inline double maxAbsDiff(const torch::Tensor& a, const torch::Tensor& b) {
  return maxAbs(a.to(torch::kFloat64) - b.to(torch::kFloat64));
}

// ModelSpec from the fields of a fixture's spec.json (or a counts.json entry).
inline model::ModelSpec specFromJson(const nlohmann::json& j) {
  model::ModelSpec s;
  s.arch = j.at("arch") == "dense" ? model::Arch::Dense : model::Arch::Ltd;
  s.nodeCount = j.at("node_n");
  s.dctN = j.at("dct_n");
  s.hidden = j.at("hidden");
  s.numStage = j.at("num_stage");
  s.dropout = j.at("dropout");
  s.inputN = j.value("input_n", 10);
  s.outputN = j.value("output_n", s.dctN == 15 ? 10 : 25);
  s.jointSet = j.value("joint_set", s.nodeCount == 75 ? "cmu-25" : "h36m-22");
  if (s.arch == model::Arch::Dense) {
    s.firstLayer = j.at("first_layer") == "keep" ? model::DenseFirstLayer::Keep
                                                 : model::DenseFirstLayer::Bottleneck;
    s.growth = j.at("growth");
    s.leakySlope = j.at("leaky_slope");
  }
  return s;
}

inline long long numelOfParameters(torch::nn::Module& net) {
  long long n = 0;
  for (const auto& p : net.parameters()) n += p.numel();
  return n;
}

// [B, N, F] (PyTorch's layout) ↔ [N, B, F] (mocast's node-major layout).
inline torch::Tensor nodeMajor(const torch::Tensor& bnf) {
  return bnf.permute({1, 0, 2}).contiguous();
}
inline torch::Tensor batchMajor(const torch::Tensor& nbf) {
  return nbf.permute({1, 0, 2}).contiguous();
}

inline model::PredictorInfo predictorInfo(const model::ModelSpec& spec, const std::string& name) {
  model::PredictorInfo info;
  info.name = name;
  info.spec = spec;
  info.jointSet = *motion::findJointSet(spec.jointSet);
  return info;
}

// `count` real windows of `seqLen` frames ([count, seqLen, 75] node coordinates, mm) from the
// CMU training files, at start frames drawn with `seed`.
inline torch::Tensor cmuTrainWindows(int count, int seqLen, unsigned seed) {
  static const std::vector<motion::Positions> sequences = [] {
    std::vector<motion::Positions> out;
    model::FileListing files = model::listCmu(sharedData() + "/cmu", "train");
    for (const auto& f : files.files) {
      auto p = model::loadDatasetSequence(f.path);
      if (!p)
        ADD_FAILURE() << p.error().format();
      else
        out.push_back(std::move(*p));
    }
    return out;
  }();
  const motion::JointSet& set = motion::cmu25();
  const int n = set.nodeCount();
  torch::Tensor out = torch::empty({count, seqLen, n});
  std::mt19937 rng(seed);
  auto acc = out.accessor<float, 3>();
  for (int b = 0; b < count; ++b) {
    const motion::Positions& seq = sequences[rng() % sequences.size()];
    int start = int(rng() % unsigned(seq.frames - seqLen));
    for (int t = 0; t < seqLen; ++t)
      for (size_t k = 0; k < set.used.size(); ++k)
        for (int a = 0; a < 3; ++a) acc[b][t][3 * int(k) + a] = seq.at(start + t, set.used[k])[a];
  }
  return out;
}

// LTD's training loss (docs/models.md §4.2) of `net` on windows [B, T, N]: mean L2 over batch ×
// frames × joints of IDCT(net(DCT(padded observation))) against the true window.
inline torch::Tensor ltdLoss(model::GcnNet& net, const model::ModelSpec& spec,
                             const model::DctBasis& dct, const torch::Tensor& windows) {
  auto observed = windows.slice(1, 0, spec.inputN);
  auto out = net.forward(
      model::toCoefficients(model::padObserved(observed, spec.outputN, spec.padding), dct));
  auto traj = model::toTrajectories(out, dct);
  return (traj - windows).reshape({windows.size(0), windows.size(1), -1, 3}).norm(2, 3).mean();
}

}  // namespace mocast::testing
