// A state dict as plain data (name → tensor values and shape), and a reader for PyTorch's zip
// checkpoint format (`torch.save` ≥ 1.6 and LibTorch's `pickle_save`). The reader is mocast's
// own small pickle machine over libzip: it accepts an OrderedDict, a dict holding `state_dict`
// (LTD's layout) and unknown objects such as numpy scalars, and never asserts on bad input.
// No LibTorch here, so it can be tested and fuzzed on its own.
#pragma once

#include <cstdint>
#include <string>

#include <string_view>
#include <vector>
#include "base/enum_names.h"

#include "base/result.h"

namespace mocast::model {

enum class DType { Float32, Float16, Float64, BFloat16, Int64, Int32, Int16, Int8, UInt8, Bool };
inline constexpr EnumNames<DType, 10> kDTypeNames{{"float32", "float16", "float64", "bfloat16",
                                                   "int64", "int32", "int16", "int8", "uint8",
                                                   "bool"}};
static_assert(kDTypeNames.size() == std::size_t(DType::Bool) + 1, "a name per DType");
inline std::string_view dtypeName(DType d) {
  return kDTypeNames[d];
}

struct TensorData {
  std::string name;
  DType storedAs = DType::Float32;  // dtype in the file
  std::vector<std::int64_t> shape;
  std::vector<double> values;  // contiguous, row-major, converted to double

  std::int64_t numel() const;
};

struct StateDict {
  std::vector<TensorData> tensors;  // in file order
  std::string layout;               // "dict", "OrderedDict", or "checkpoint[state_dict]"
  const TensorData* find(std::string_view name) const;
};

enum class CheckpointFileKind { Zip, LegacyPickle, Unknown };
// Sniffs the first bytes: a zip archive, a pre-1.6 `torch.save` pickle, or something else.
CheckpointFileKind sniffCheckpointFile(std::string_view bytes);

Result<StateDict> readStateDict(const std::string& path);
Result<StateDict> readStateDictBytes(std::string_view bytes, const std::string& pathForMessages);

}  // namespace mocast::model
