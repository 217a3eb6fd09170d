// Readers for the exp-map text datasets: Human3.6M (99 values per row, 50 Hz) and CMU-Mocap in
// the ConvSeq2Seq layout (117 values per row, about 120 Hz). Rows are comma-separated floats.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "motion/clip.h"
#include "motion/load_options.h"

namespace mocast::motion {

// `format` picks the dataset; without it the first row's value count decides (99 or 117).
Result<Clip> parseExpmap(std::string_view path, std::string_view text,
                         std::optional<Format> format = std::nullopt,
                         const LoadOptions& options = {});

Result<Clip> loadExpmap(const std::string& path, std::optional<Format> format = std::nullopt,
                        const LoadOptions& options = {});

}  // namespace mocast::motion
