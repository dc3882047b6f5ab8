#include "signals.hpp"

#include <csignal>
#include <cstdlib>
#include <cstring>

namespace formation {
namespace {

// Lock-free atomics and volatile sig_atomic_t are the only objects a handler may touch.
std::atomic<bool> g_stop_requested{false};
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "the handler needs a lock-free flag");

extern "C" void on_stop_signal(int signo) {
  g_signal = signo;
  g_stop_requested.store(true, std::memory_order_relaxed);
}

}  // namespace

const std::atomic<bool>& install_stop_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return g_stop_requested;
}

int received_stop_signal() { return static_cast<int>(g_signal); }

void raise_injected_write_signal() {
  const char* which = std::getenv("FORMATION_FAULT_SIGNAL_DURING_WRITE");
  if (which == nullptr) return;
  if (std::strcmp(which, "INT") == 0) std::raise(SIGINT);
  if (std::strcmp(which, "TERM") == 0) std::raise(SIGTERM);
}

}  // namespace formation
