#pragma once
// SIGINT and SIGTERM ask a run to stop cleanly. The handlers only record the signal (all that is
// safe in a handler); Simulation::run looks at it before each step, every rank agrees on it, and
// the run writes a checkpoint and its outputs, then throws Interrupted (core/error.hpp).

#include <string>

namespace hooke {

/// Installs the handlers for SIGINT and SIGTERM. Each acts once: a second signal of the same kind
/// takes the default action and ends the process at once, for a user who will not wait.
void installInterruptHandlers();

/// The last SIGINT or SIGTERM received since installInterruptHandlers; 0 if none.
int interruptSignal();

/// "SIGINT", "SIGTERM", or "signal N".
std::string signalName(int signal);

}  // namespace hooke
