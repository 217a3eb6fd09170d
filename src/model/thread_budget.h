// How many cores the work started from one thread may use. The viewer forecasts each model on
// a thread of its own: on two cores, one core per model beats the models taking turns on both
// (at these matrix sizes a team of two threads spends about a quarter of its time waiting).
#pragma once

namespace mocast::model {

// Sets the OpenMP team size of the parallel work this thread starts (ATen's loops, oneDNN's
// primitives) to `threads`, leaving other threads and the process-wide default as they are.
void useThreadsOnThisThread(int threads);

}  // namespace mocast::model
