// Dear ImGui's current context and glad's GL function pointers are process globals. The viewer's
// thread and an export's worker thread both use them, so each holds this gate while it does: the
// viewer for a whole frame, the worker while it loads GL and draws its legend. The gate is FIFO
// (neither side starves the other) and re-entrant on one thread.
#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>

namespace mocast::render {

class UiGate {
 public:
  void lock();
  void unlock();

 private:
  std::mutex mutex_;
  std::condition_variable turn_;
  unsigned long next_ = 0, serving_ = 0;  // tickets: FIFO order
  std::thread::id owner_;
  int depth_ = 0;
};

UiGate& uiGate();  // the one gate of the process

}  // namespace mocast::render
