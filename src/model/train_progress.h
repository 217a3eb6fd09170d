// The training progress bar on stderr: the epoch, its batches, the running loss, the rate and
// the time left for the epoch and the run. Redrawn in place on a terminal, a line every 30 s in
// a log.
#pragma once

#include <chrono>
#include <string>

namespace mocast::model {

// "1:02:03" or "2:03".
std::string clockText(double seconds);

class ProgressBar {
 public:
  // `previousEpochSeconds`: the last epoch's time, for the run's ETA (0: estimate from this one).
  ProgressBar(int epoch, int epochs, int batches, double previousEpochSeconds);
  void update(int batchesDone, double meanLossMm);

 private:
  int epoch_, epochs_, total_;
  double previousEpochSeconds_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_{};
};

}  // namespace mocast::model
