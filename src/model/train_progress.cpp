// The training progress bar (see train_progress.h).
#include "model/train_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace mocast::model {

std::string clockText(double seconds) {
  int s = int(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%d:%02d", s / 60, s % 60);
  return buf;
}

ProgressBar::ProgressBar(int epoch, int epochs, int total, double previousEpochSeconds)
    : epoch_(epoch),
      epochs_(epochs),
      total_(total),
      previousEpochSeconds_(previousEpochSeconds),
      tty_(isatty(2)),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(int done, double loss) {
  auto now = std::chrono::steady_clock::now();
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double sinceLast = std::chrono::duration<double>(now - last_).count();
  bool finalUpdate = done == total_;
  if (!finalUpdate && sinceLast < (tty_ ? 0.25 : 30.0)) return;
  last_ = now;
  double rate = done / std::max(elapsed, 1e-9);
  double epochEta = (total_ - done) / std::max(rate, 1e-9);
  double perEpoch =
      previousEpochSeconds_ > 0 ? previousEpochSeconds_ : total_ / std::max(rate, 1e-9);
  double totalEta = epochEta + perEpoch * (epochs_ - epoch_ - 1);
  const int width = 24;
  int filled = total_ ? int(double(done) / total_ * width) : width;
  std::string bar(size_t(filled), '#');
  bar += std::string(size_t(width - filled), '.');
  std::fprintf(stderr,
               "%sepoch %d/%d [%s] %d/%d batches  loss %.2f mm  %.1f batch/s  ETA %s (all %s)%s",
               tty_ ? "\r" : "", epoch_ + 1, epochs_, bar.c_str(), done, total_, loss, rate,
               clockText(epochEta).c_str(), clockText(totalEta).c_str(), tty_ ? "\033[K" : "\n");
  if (finalUpdate && tty_) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace mocast::model
