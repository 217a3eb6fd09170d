// One export on a worker thread, for the viewer: runExport on a session of its own (a snapshot),
// with progress the UI thread can read every frame and a cancel flag it can set. The worker
// publishes its result as its very last act, after its OSMesa renderer is gone.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "export/job.h"

namespace mocast::app {

class ExportWorker {
 public:
  ExportWorker() = default;
  ~ExportWorker();  // cancels and waits: never call it while holding the UI gate
  ExportWorker(const ExportWorker&) = delete;
  ExportWorker& operator=(const ExportWorker&) = delete;

  // Starts `request` on `session`, which the worker owns from now on. False if one is running.
  bool start(std::unique_ptr<Session> session, ExportRequest request);
  void cancel() { cancel_ = true; }
  bool cancelRequested() const { return cancel_; }
  bool busy() const { return worker_.joinable(); }  // started and its result not taken yet
  int done() const { return done_; }
  int total() const { return total_; }
  const ExportRequest& request() const { return request_; }
  // The result once the worker has finished (then the runner is idle again), else nothing.
  std::optional<Result<ExportResult>> takeResult();
  void stop();  // cancel, wait, drop the result

 private:
  std::thread worker_;
  ExportRequest request_;
  std::atomic<bool> cancel_{false};
  std::atomic<int> done_{0}, total_{0};
  std::mutex resultMutex_;
  std::optional<Result<ExportResult>> result_;
};

}  // namespace mocast::app
