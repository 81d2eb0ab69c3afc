#include "hooke/core/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace hooke {

namespace {

// An atomic rather than a volatile sig_atomic_t: the handler may run on another thread (Open MPI
// starts progress threads) than the step loop that reads it. Lock-free atomics are as safe in a
// handler as sig_atomic_t.
std::atomic<int> received{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void recordSignal(int signal) { received.store(signal, std::memory_order_relaxed); }

}  // namespace

void installInterruptHandlers() {
  struct sigaction action = {};
  action.sa_handler = recordSignal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a system call the signal interrupts (MPI, file output) carries on.
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  for (const int signal : {SIGINT, SIGTERM}) sigaction(signal, &action, nullptr);
}

int interruptSignal() { return received.load(std::memory_order_relaxed); }

std::string signalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "signal " + std::to_string(signal);
  }
}

}  // namespace hooke
