// siMLPe's weights as its authors' PyTorch module holds them (docs/models.md §12.2): the tensor
// names in both spellings (the released file's `motion_transformer.transformer.N.…` and today's
// `motion_mlp.mlps.N.…`), their shapes, and reading them from a state dict with every check a
// user needs explained. No LibTorch.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "base/result.h"
#include "model/model_spec.h"
#include "model/state_dict.h"

namespace mocast::model {

// float32 values, row-major, in PyTorch's shapes (F features, T observed frames, per block).
struct SimlpeWeights {
  int features = 66, frames = 50, blocks = 48;
  std::vector<float> fcInWeight, fcInBias;          // motion_fc_in: [F, F], [F]
  std::vector<float> fcOutWeight, fcOutBias;        // motion_fc_out: [F, F], [F]
  std::vector<float> temporalWeight, temporalBias;  // fc0.fc of each block: [T, T], [T]
  std::vector<float> alpha, beta;                   // norm0 of each block: [1, F, 1]

  static SimlpeWeights zeros(const ModelSpec& spec);
};

// One tensor of the state dict: its name in today's spelling, its shape and where it lives.
struct SimlpeTensor {
  std::string name;
  std::vector<std::int64_t> shape;
  float* values;
};
// Every tensor of `w`: motion_fc_in, the blocks in order, motion_fc_out.
std::vector<SimlpeTensor> simlpeTensors(SimlpeWeights& w);

// The released file's block names (`motion_transformer.transformer.N.…`) in today's spelling
// (`motion_mlp.mlps.N.…`); other names unchanged.
std::string canonicalSimlpeName(const std::string& name);

// The weights of a state dict in either spelling, for a network of `spec`'s shape: every tensor
// present once with its shape, finite, and nothing else. `path` names the file in errors.
Result<SimlpeWeights> simlpeWeightsFromStateDict(const StateDict& dict, const ModelSpec& spec,
                                                 const std::string& path);

}  // namespace mocast::model
