#include "interrupt.hpp"

#include <csignal>

namespace cecbs::tools {

namespace {
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_signal(int) {
  g_interrupted.store(true);
}
}  // namespace

std::shared_ptr<const std::atomic<bool>> install_interrupt_flag() {
  static const bool installed = [] {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    return true;
  }();
  (void)installed;
  // Aliasing constructor: a shared_ptr to the static flag that owns nothing.
  return std::shared_ptr<const std::atomic<bool>>(std::shared_ptr<void>(), &g_interrupted);
}

}  // namespace cecbs::tools
