// How many cores the work started from one thread may use (its OpenMP team size). The viewer
// forecasts each model on a thread of its own with its share of the cores; the packed graph
// convolutions make small products' primitives single-threaded.
#pragma once

namespace mocast::model {

// Sets the OpenMP team size of the parallel work this thread starts (ATen's loops, oneDNN's
// primitives) to `threads`, leaving other threads and the process-wide default as they are.
void useThreadsOnThisThread(int threads);

// Makes the parallel work this thread starts single-threaded while it lives (when `active`),
// then gives the thread its team size back.
class SingleThreadScope {
 public:
  explicit SingleThreadScope(bool active);
  ~SingleThreadScope();
  SingleThreadScope(const SingleThreadScope&) = delete;
  SingleThreadScope& operator=(const SingleThreadScope&) = delete;

 private:
  int saved_;  // 0: inactive
};

}  // namespace mocast::model
