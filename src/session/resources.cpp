// Resource lookup (see resources.h).
#include "session/resources.h"

#include <cstdlib>
#include <filesystem>

#include "session/model_plugin.h"

namespace mocast::app {

namespace fs = std::filesystem;

std::string resourceRoot() {
  static const std::string root = [] {
    std::error_code ec;
    if (const char* home = std::getenv("MOCAST_HOME");
        home && fs::is_directory(fs::path(home) / "configs", ec))
      return std::string(home);
    fs::path dir = executableDir();
    for (int up = 0; up < 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
      if (fs::is_directory(dir / "configs", ec) && fs::is_directory(dir / "assets", ec))
        return dir.string();
      if (fs::is_directory(dir / "share/mocast/configs", ec))
        return (dir / "share/mocast").string();
    }
    return std::string();
  }();
  return root;
}

std::string resourcePath(const std::string& relative) {
  std::string root = resourceRoot();
  return root.empty() ? relative : root + "/" + relative;
}

}  // namespace mocast::app
