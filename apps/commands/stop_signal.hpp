// The one SIGINT/SIGTERM handler of every command. It sets a stop flag, which long-running commands
// poll to stop cleanly (serve, terminal, train) and which the plan pipeline's stages check at each
// progress report (throw_if_interrupted: Interrupted, exit status 130, nothing committed). With the
// grace period armed (plan, draw), a stop not taken up within two seconds, or a second signal, ends
// the process at once with status 130.
#pragma once

#include <atomic>

namespace aisketch {

// Installs the handler (once; SIGPIPE ignored, for the sockets of serve and terminal) and returns the
// flag it sets.
std::atomic<bool>& stop_requested_on_signal();

// Installs the handler with the grace period armed; idempotent.
void install_interrupt_handlers();

// Throws Interrupted when a stop was asked for (and disarms the grace period: the stop is taken up).
void throw_if_interrupted();

}  // namespace aisketch
