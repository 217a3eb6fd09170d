// Clip loading by format (see load.h).
#include "motion/load.h"

#include <algorithm>
#include <cctype>

#include "base/file_io.h"
#include "motion/bvh_reader.h"
#include "motion/expmap_reader.h"

namespace mocast::motion {

namespace {
std::string lowerExtension(const std::string& path) {
  size_t dot = path.find_last_of('.');
  size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}
}  // namespace

Result<Clip> loadClip(const std::string& path, const LoadOptions& options) {
  MOCAST_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  std::string ext = lowerExtension(path);
  if (ext == "bvh") return parseBvh(path, text, options);
  if (ext == "txt" || ext == "csv") return parseExpmap(path, text, std::nullopt, options);
  // Unknown extension: sniff the content.
  std::string_view head(text.data(), std::min<size_t>(text.size(), 64));
  size_t first = head.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  if (first != std::string_view::npos && head.size() - first >= 9) {
    std::string word(head.substr(first, 9));
    std::transform(word.begin(), word.end(), word.begin(),
                   [](unsigned char c) { return std::toupper(c); });
    if (word == "HIERARCHY") return parseBvh(path, text, options);
  }
  if (first != std::string_view::npos &&
      (std::isdigit(static_cast<unsigned char>(head[first])) || head[first] == '-'))
    return parseExpmap(path, text, std::nullopt, options);
  return makeError(path, 1, 1, "unknown clip format",
                   "mocast reads BVH (.bvh), H3.6M and CMU exp-map text (.txt)");
}

}  // namespace mocast::motion
