// siMLPe's tensors and their checks (see simlpe_weights.h).
#include "model/simlpe_weights.h"

#include <cmath>
#include <map>

namespace mocast::model {

namespace {

constexpr const char* kOldPrefix = "motion_transformer.transformer.";
constexpr const char* kNewPrefix = "motion_mlp.mlps.";

std::string shapeText(const std::vector<std::int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

}  // namespace

SimlpeWeights SimlpeWeights::zeros(const ModelSpec& spec) {
  SimlpeWeights w;
  w.features = spec.nodeCount, w.frames = spec.inputN, w.blocks = spec.numStage;
  const size_t f = size_t(w.features), t = size_t(w.frames), b = size_t(w.blocks);
  w.fcInWeight.assign(f * f, 0.0f), w.fcInBias.assign(f, 0.0f);
  w.fcOutWeight.assign(f * f, 0.0f), w.fcOutBias.assign(f, 0.0f);
  w.temporalWeight.assign(b * t * t, 0.0f), w.temporalBias.assign(b * t, 0.0f);
  w.alpha.assign(b * f, 0.0f), w.beta.assign(b * f, 0.0f);
  return w;
}

std::vector<SimlpeTensor> simlpeTensors(SimlpeWeights& w) {
  const std::int64_t f = w.features, t = w.frames;
  std::vector<SimlpeTensor> out{{"motion_fc_in.weight", {f, f}, w.fcInWeight.data()},
                                {"motion_fc_in.bias", {f}, w.fcInBias.data()}};
  for (int b = 0; b < w.blocks; ++b) {
    const std::string block = kNewPrefix + std::to_string(b) + ".";
    out.push_back({block + "fc0.fc.weight", {t, t}, &w.temporalWeight[size_t(b * t * t)]});
    out.push_back({block + "fc0.fc.bias", {t}, &w.temporalBias[size_t(b * t)]});
    out.push_back({block + "norm0.alpha", {1, f, 1}, &w.alpha[size_t(b * f)]});
    out.push_back({block + "norm0.beta", {1, f, 1}, &w.beta[size_t(b * f)]});
  }
  out.push_back({"motion_fc_out.weight", {f, f}, w.fcOutWeight.data()});
  out.push_back({"motion_fc_out.bias", {f}, w.fcOutBias.data()});
  return out;
}

std::string canonicalSimlpeName(const std::string& name) {
  const std::string old = kOldPrefix;
  return name.rfind(old, 0) == 0 ? kNewPrefix + name.substr(old.size()) : name;
}

Result<SimlpeWeights> simlpeWeightsFromStateDict(const StateDict& dict, const ModelSpec& spec,
                                                 const std::string& path) {
  const std::string hint = "the weights are not a siMLPe of " + std::to_string(spec.inputN) +
                           " frames × " + std::to_string(spec.nodeCount) + " features and " +
                           std::to_string(spec.numStage) +
                           " blocks (docs/models.md §12.2); check --arch and --preset";
  std::map<std::string, const TensorData*> byName;
  for (const TensorData& t : dict.tensors) {
    auto [it, fresh] = byName.emplace(canonicalSimlpeName(t.name), &t);
    if (!fresh)
      return makeError(path, 0, 0,
                       "weights hold '" + it->first + "' twice (as '" + it->second->name +
                           "' and '" + t.name + "')",
                       "keep one spelling of the block names");
  }
  SimlpeWeights w = SimlpeWeights::zeros(spec);
  for (SimlpeTensor& want : simlpeTensors(w)) {
    auto it = byName.find(want.name);
    if (it == byName.end())
      return makeError(path, 0, 0,
                       "weights lack '" + want.name + "' (" + std::to_string(dict.tensors.size()) +
                           " tensors in the file, layout " + dict.layout + ")",
                       hint);
    const TensorData& t = *it->second;
    if (t.shape != want.shape)
      return makeError(path, 0, 0,
                       "'" + t.name + "' has shape " + shapeText(t.shape) + ", expected " +
                           shapeText(want.shape),
                       hint);
    for (size_t i = 0; i < t.values.size(); ++i) {
      if (!std::isfinite(t.values[i]))
        return makeError(path, 0, 0, "'" + t.name + "' holds NaN or infinite values",
                         "the training run diverged; use an earlier checkpoint");
      want.values[i] = float(t.values[i]);
    }
    byName.erase(it);
  }
  if (!byName.empty())
    return makeError(path, 0, 0,
                     "weights hold " + std::to_string(byName.size()) +
                         " tensors siMLPe does not have, e.g. '" + byName.begin()->second->name +
                         "'",
                     hint);
  return w;
}

}  // namespace mocast::model
