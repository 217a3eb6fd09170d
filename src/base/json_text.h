// JSON that people write or keep (training configs, joint maps, viewer scripts, meta.json): a
// syntax error is reported at its line and column, and a value refused later at the line of its
// key, so that every refusal reads FILE:LINE:COL like the motion readers'.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "base/result.h"

namespace mocast {

struct TextPlace {
  int line = 0;  // 1-based; 0: not found
  int col = 0;
};

// The place of the 0-based byte `offset` in `text`.
TextPlace placeOfByte(std::string_view text, size_t offset);

// Where `"key"` first appears as an object key (followed by ':'); {0, 0} when it does not.
TextPlace placeOfKey(std::string_view text, std::string_view key);

// `text` parsed; a syntax error is `PATH:LINE:COL: error: WHAT is not valid JSON (...)` + hint.
Result<nlohmann::json> parseJsonText(const std::string& path, std::string_view text,
                                     const std::string& what, const std::string& hint);

}  // namespace mocast
