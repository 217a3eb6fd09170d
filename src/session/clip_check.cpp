// The background clip score (see clip_check.h). One worker thread at a time takes the latest
// request; a request that arrives meanwhile waits for it and the older result is dropped, so the
// panel never shows the score of a model set that is gone.
#include "session/clip_check.h"

#include "base/heap_policy.h"
#include "session/model_plugin.h"

namespace mocast::app {

ClipCheck::~ClipCheck() {
  clear();
  if (worker_.joinable()) worker_.join();
}

void ClipCheck::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  clearLocked();
}

void ClipCheck::clearLocked() {
  ++generation_;
  result_.reset();
  error_.clear();
  pending_.reset();
}

void ClipCheck::start(const std::string& clip, std::vector<SharedModel> models,
                      const ClipBenchmarkOptions& options) {
  std::lock_guard<std::mutex> lock(mutex_);
  clearLocked();
  if (models.empty()) return;
  pending_ = Request{clip, std::move(models), options};
  if (running_) return;                    // the worker takes it next
  if (worker_.joinable()) worker_.join();  // finished: running_ was cleared under the lock
  running_ = true;
  worker_ = std::thread(&ClipCheck::work, this);
}

void ClipCheck::work() {
  // One core: the viewer's forecasts have the others.
  if (auto api = modelApi()) (*api)->useThreadsOnThisThread(1);
  for (;;) {
    Request request;
    int generation = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!pending_) {
        running_ = false;
        return;
      }
      request = std::move(*pending_);
      pending_.reset();
      generation = generation_;
    }
    auto score = scoreClip(request.clip, request.models, request.options);
    request.models.clear();  // a model the viewer removed meanwhile goes now
    // The scoring's sessions are gone; their pages stay in this thread's malloc arena unless
    // handed back.
    if (model::ModelApi* api = loadedModelApi()) api->releaseCachedMemory();
    returnFreedMemory();
    std::lock_guard<std::mutex> lock(mutex_);
    if (generation != generation_) continue;
    if (score)
      result_ = std::move(*score);
    else
      error_ = score.error().format();
  }
}

bool ClipCheck::running() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_;
}

std::optional<ClipScore> ClipCheck::result() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return result_;
}

std::string ClipCheck::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

}  // namespace mocast::app
