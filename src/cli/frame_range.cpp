// Frame range parsing (see frame_range.h).
#include "cli/frame_range.h"

#include <charconv>
#include <vector>

#include "cli/command_table.h"

namespace mocast::app {

Result<motion::FrameRange> parseFrameRange(const std::string& text, const std::string& flag) {
  std::vector<std::string> parts{""};
  for (char c : text) {
    if (c == ':')
      parts.emplace_back();
    else
      parts.back() += c;
  }
  auto bad = [&] {
    return usageError(flag + " '" + text + "' is not START:END:STEP",
                      "e.g. " + flag + " 0:100:2 (END is exclusive; parts may be left out)");
  };
  if (parts.size() > 3) return bad();
  int values[3] = {0, -1, 1};
  for (size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].empty()) continue;
    const char* b = parts[i].data();
    const char* e = b + parts[i].size();
    auto [p, ec] = std::from_chars(b, e, values[i]);
    if (ec != std::errc() || p != e || values[i] < 0) return bad();
  }
  if (values[2] < 1)
    return usageError(flag + " STEP must be at least 1", "e.g. " + flag + " 0:100:2");
  return motion::FrameRange{values[0], values[1], values[2]};
}

}  // namespace mocast::app
