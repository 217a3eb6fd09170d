// SHA-256 (FIPS 180-4) of a byte string, as lowercase hex: the fingerprint that meta.json records
// for imported weights, so a checkpoint names exactly the file it came from (docs/models.md §11.3).
#pragma once

#include <string>
#include <string_view>

namespace mocast {

std::string sha256Hex(std::string_view bytes);

}  // namespace mocast
