// Usage errors and the CLI's error line (see user_error.h).
#include "base/user_error.h"

#include <cstdio>

namespace mocast {

Error usageError(std::string what, std::string hint) {
  Error e = makeError("command-line", 1, 0, std::move(what), std::move(hint));
  e.kind = ErrorKind::Usage;
  return e;
}

int reportError(const Error& error) {
  std::fprintf(stderr, "%s\n", error.format().c_str());
  return 2;
}

}  // namespace mocast
