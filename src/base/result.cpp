// Formatting of user-facing errors: the one place that decides what an error line looks like.
#include "base/result.h"

namespace mocast {

Error makeError(std::string file, int line, int col, std::string what, std::string hint) {
  Error e;
  e.file = std::move(file);
  e.line = line;
  e.col = col;
  e.what = std::move(what);
  e.hint = std::move(hint);
  return e;
}

std::string Error::formatForDisplay() const {
  if (kind == ErrorKind::Input) return format();
  return "error: " + what + (hint.empty() ? "" : "\nhint: " + hint);
}

std::string Error::format() const {
  std::string out = file.empty() ? std::string("mocast") : file;
  out += ':' + std::to_string(line) + ':' + std::to_string(col) + ": error: " + what;
  if (!hint.empty()) out += "\nhint: " + hint;
  return out;
}

}  // namespace mocast
