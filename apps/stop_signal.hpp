// SIGINT/SIGTERM as a flag that long-running commands (serve, terminal) poll to stop cleanly.
#pragma once

#include <atomic>

namespace aisketch {
// Installs the handlers (once) and returns the flag they set.
std::atomic<bool>& stop_requested_on_signal();
}
