// File reading and atomic writing (see file_io.h).
#include "base/file_io.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

namespace mocast {

namespace fs = std::filesystem;

Result<std::string> readWholeFile(const std::string& path, size_t maxBytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return makeError(path, 0, 0, std::string("cannot open file: ") + std::strerror(errno),
                     "check the path; relative paths are taken from the current directory");
  if (S_ISDIR(st.st_mode))
    return makeError(path, 0, 0, "is a directory, not a file", "name a file inside it");
  if (!S_ISREG(st.st_mode))
    return makeError(path, 0, 0, "is not a regular file", "name a regular file");
  if (size_t(st.st_size) > maxBytes)
    return makeError(path, 0, 0, "file is too large (" + std::to_string(st.st_size) + " bytes)",
                     "split the clip into smaller files");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f)
    return makeError(path, 0, 0, std::string("cannot open file: ") + std::strerror(errno),
                     "check the file's permissions");
  std::string data;
  data.resize(size_t(st.st_size));
  size_t got = data.empty() ? 0 : std::fread(data.data(), 1, data.size(), f);
  bool bad = std::ferror(f);
  std::fclose(f);
  if (bad || got != data.size())
    return makeError(path, 0, 0, "read error", "the file changed while it was being read");
  return data;
}

std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

Status writeAtomicWith(const std::string& path,
                       const std::function<Status(const std::string& tmpPath)>& produce) {
  fs::path target(path);
  if (target.has_parent_path()) {
    std::error_code ec;
    if (!fs::is_directory(target.parent_path(), ec))
      return makeError(path, 0, 0, "the output folder does not exist",
                       "create " + target.parent_path().string() + " first");
  }
  std::string tmp = temporaryPathFor(path);
  Status s = produce(tmp);
  if (!s.ok()) {
    std::remove(tmp.c_str());
    return s;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    int err = errno;
    std::remove(tmp.c_str());
    return makeError(path, 0, 0, std::string("cannot write: ") + std::strerror(err),
                     "check that the folder is writable");
  }
  return okStatus();
}

Status writeFileAtomic(const std::string& path, std::string_view bytes) {
  return writeAtomicWith(path, [&](const std::string& tmp) -> Status {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f)
      return makeError(path, 0, 0, std::string("cannot write: ") + std::strerror(errno),
                       "check that the folder exists and is writable");
    size_t put = bytes.empty() ? 0 : std::fwrite(bytes.data(), 1, bytes.size(), f);
    bool bad = put != bytes.size() || std::fflush(f) != 0;
    bad = (std::fclose(f) != 0) || bad;
    if (bad) return makeError(path, 0, 0, "write failed", "is the disk full?");
    return okStatus();
  });
}

}  // namespace mocast
