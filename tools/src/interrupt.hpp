#pragma once
// Ctrl-C (SIGINT) and SIGTERM stop a search cleanly: the handler only sets a
// lock-free flag, which the planners see through a TerminationCondition; the
// command then writes the status (cancelled) and exits.

#include <atomic>
#include <memory>

namespace cecbs::tools {

// Installs the handlers (once) and returns the flag they set.
std::shared_ptr<const std::atomic<bool>> install_interrupt_flag();

}  // namespace cecbs::tools
