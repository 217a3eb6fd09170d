// dlopen of the model plugin (see model_plugin.h).
#include "session/model_plugin.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <mutex>

namespace mocast::app {

std::string executableDir() {
  char buf[4096];
  ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  std::string path(buf, size_t(n));
  size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

namespace {
std::mutex pluginMutex;
model::ModelApi* loadedApi = nullptr;
}  // namespace

model::ModelApi* loadedModelApi() {
  std::lock_guard<std::mutex> lock(pluginMutex);
  return loadedApi;
}

Result<model::ModelApi*> modelApi() {
  static std::string failure;
  std::lock_guard<std::mutex> lock(pluginMutex);
  if (loadedApi) return loadedApi;
  const char* env = std::getenv("MOCAST_MODEL_PLUGIN");
  std::string path = env ? env : executableDir() + "/libmocast_model.so";
  if (failure.empty()) {
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      failure = ::dlerror();
    } else if (auto entry = reinterpret_cast<model::ModelApi* (*)()>(
                   ::dlsym(handle, "mocast_model_api_v1"))) {
      loadedApi = entry();
      return loadedApi;
    } else {
      failure = "the library has no mocast_model_api_v1";
    }
  }
  return makeError(
      path, 0, 0, "cannot load the model plugin: " + failure,
      "build it with scripts/setup (it needs libtorch-dev), or set MOCAST_MODEL_PLUGIN");
}

}  // namespace mocast::app
