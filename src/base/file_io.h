// Reading whole files and writing files atomically. Every file mocast writes goes to a temporary
// name beside the target and is renamed into place, so a failure never leaves partial output.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "base/result.h"

namespace mocast {

// Reads a whole regular file into memory. Refuses directories and files over `maxBytes`.
Result<std::string> readWholeFile(const std::string& path, size_t maxBytes = size_t(4) << 30);

// Writes `bytes` to `path` through `path.tmp-XXXX` + rename.
Status writeFileAtomic(const std::string& path, std::string_view bytes);

// Lets `produce` write into a temporary file whose path it is given, then renames it to `path`.
// If `produce` fails, the temporary file is removed and nothing appears at `path`.
Status writeAtomicWith(const std::string& path,
                       const std::function<Status(const std::string& tmpPath)>& produce);

// A temporary path beside `path` (same directory, so rename is atomic).
std::string temporaryPathFor(const std::string& path);

}  // namespace mocast
