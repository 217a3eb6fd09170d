// The open clip scored the way `mocast eval --clips` scores it, on a thread of its own, whenever
// the clip or its models change: each model's error over the clip beside both baselines, and its
// fit. It runs the viewer's own models (shared with its session, not loaded again). The viewer's
// model panel reads it to flag a model that loses to a baseline and to show the fit's warnings
// (docs/viewer.md §3.7).
#pragma once

#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "session/clip_benchmark.h"

namespace mocast::app {

class ClipCheck {
 public:
  ClipCheck() = default;
  ClipCheck(const ClipCheck&) = delete;
  ClipCheck& operator=(const ClipCheck&) = delete;
  ~ClipCheck();

  // Scores `models` on `clip` in the background; a request made while one runs replaces it, and
  // the result of the older one is dropped. No models: as clear().
  void start(const std::string& clip, std::vector<SharedModel> models,
             const ClipBenchmarkOptions& options);
  // Drops the result and any request not yet taken; a score running now is dropped when done.
  void clear();
  bool running() const;
  // The last finished score of the current request; none while it runs or if it failed.
  std::optional<ClipScore> result() const;
  std::string error() const;  // why the last request failed ("" when it did not)

 private:
  struct Request {
    std::string clip;
    std::vector<SharedModel> models;
    ClipBenchmarkOptions options;
  };
  void work();
  void clearLocked();  // clear() under mutex_

  mutable std::mutex mutex_;
  std::optional<Request> pending_;
  std::optional<ClipScore> result_;
  std::string error_;
  int generation_ = 0;  // of the latest request
  bool running_ = false;
  std::thread worker_;
};

}  // namespace mocast::app
