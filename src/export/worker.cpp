// The viewer's background export (see worker.h).
#include "export/worker.h"

#include <exception>

namespace mocast::app {

ExportWorker::~ExportWorker() {
  stop();
}

bool ExportWorker::start(std::unique_ptr<Session> session, ExportRequest request) {
  if (busy()) return false;
  request_ = request;
  cancel_ = false;
  done_ = 0;
  total_ = 0;
  result_.reset();
  worker_ = std::thread([this, s = std::move(session), r = std::move(request)]() mutable {
    // An exception here would end the process: the viewer gets it as an error instead.
    Result<ExportResult> result = makeError(r.out, 0, 0, "the export stopped unexpectedly", "");
    try {
      result = runExport(*s, r, [this](int done, int total) {
        done_ = done;
        total_ = total;
        return !cancel_;
      });
    } catch (const std::exception& e) {
      result = makeError(r.out, 0, 0, std::string("the export failed: ") + e.what(),
                         "check the output path and the free disk space");
    }
    s.reset();  // the predictors' last users may be here; let go before reporting
    std::lock_guard<std::mutex> lock(resultMutex_);
    result_ = std::move(result);
  });
  return true;
}

std::optional<Result<ExportResult>> ExportWorker::takeResult() {
  if (!busy()) return std::nullopt;
  {
    std::lock_guard<std::mutex> lock(resultMutex_);
    if (!result_) return std::nullopt;
  }
  worker_.join();  // it has nothing left to do but return
  std::optional<Result<ExportResult>> out;
  out.swap(result_);
  return out;
}

void ExportWorker::stop() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
  result_.reset();
}

}  // namespace mocast::app
