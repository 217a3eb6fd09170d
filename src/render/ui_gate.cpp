// The gate around ImGui's and glad's process globals (see ui_gate.h).
#include "render/ui_gate.h"

namespace mocast::render {

void UiGate::lock() {
  std::unique_lock<std::mutex> l(mutex_);
  if (depth_ > 0 && owner_ == std::this_thread::get_id()) {
    ++depth_;
    return;
  }
  const unsigned long ticket = next_++;
  turn_.wait(l, [&] { return serving_ == ticket; });
  owner_ = std::this_thread::get_id();
  depth_ = 1;
}

void UiGate::unlock() {
  std::lock_guard<std::mutex> l(mutex_);
  if (--depth_ > 0) return;
  owner_ = std::thread::id();
  ++serving_;
  turn_.notify_all();
}

UiGate& uiGate() {
  static UiGate gate;
  return gate;
}

}  // namespace mocast::render
